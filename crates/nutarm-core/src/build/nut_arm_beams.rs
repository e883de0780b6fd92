//! The nut arm's four structural parts as tubes, for its deflection: the column (base
//! to shoulder), the boom's sleeve (shoulder to its mouth, L1 along the boom), the
//! slider's exposed length (the sleeve's mouth to the elbow, q2 long) and the forearm
//! (elbow to the tool point, L3).

use crate::algo::fk_frames;
use crate::algo::ik::rrpr::RrprGeometry;
use crate::error::Result;
use crate::lie::{Se3, Vec3};
use crate::model::{Beam, BeamEnd, Model, TubeSection};

/// The part names, base first, as `nut_arm_beams` gives them.
pub const PARTS: [&str; 4] = ["column", "sleeve", "slider", "forearm"];

/// The nut arm's parts, each with its own section (in the order of `PARTS`). Fails on
/// a chain without the nut arm's shape.
pub fn nut_arm_beams(model: &Model, sections: &[TubeSection; 4]) -> Result<Vec<Beam>> {
    let shape = RrprGeometry::from_model(model)?;
    let (l0, l1, l3) = (shape.l0, shape.l1, shape.l3);
    let mut frames = vec![Se3::IDENTITY; model.dof() + 1];
    fk_frames(model, &vec![0.0; model.dof()], &mut frames)?;
    // Link k's frame at home; link 0 is the base.
    let at = |link: usize, home: Vec3| BeamEnd {
        link,
        point: match link {
            0 => home,
            _ => frames[link - 1].inverse().act_point(home),
        },
    };
    let (base, shoulder) = ([0.0, 0.0, 0.0], [0.0, 0.0, l0]);
    let (mouth, tool) = ([l1, 0.0, l0], [l1 + l3, 0.0, l0]);
    let sleeve = (at(2, shoulder), at(2, mouth));
    let ends = [
        (at(1, base), at(1, shoulder)),
        sleeve,
        // From the sleeve's mouth (its tip) to the slider's end, which is at the mouth at
        // home (q2 = 0) and leaves it as q2 grows.
        (sleeve.1, at(3, mouth)),
        (at(4, mouth), at(4, tool)),
    ];
    let beams = PARTS
        .iter()
        .zip(ends)
        .zip(sections)
        .map(|((name, (root, tip)), section)| Beam {
            name: (*name).into(),
            root,
            tip,
            section: *section,
        })
        .collect();
    Ok(beams)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{nut_arm, NutArmParams};

    /// At home the parts run base → shoulder → mouth (sleeve and slider meet there, the
    /// slider drawn in) → tool, in the base frame.
    #[test]
    fn parts_at_home() {
        let arm = nut_arm(&NutArmParams::default()).unwrap();
        let section = TubeSection {
            outer_diameter: 0.05,
            inner_diameter: 0.0,
            youngs_modulus: 1.0,
            shear_modulus: 1.0,
        };
        let beams = nut_arm_beams(&arm, &[section; 4]).unwrap();
        let mut frames = [Se3::IDENTITY; 5];
        fk_frames(&arm, &[0.0; 4], &mut frames).unwrap();
        let home = |e: &BeamEnd| frames[e.link - 1].act_point(e.point);
        let ends: Vec<[Vec3; 2]> = beams
            .iter()
            .map(|b| [home(&b.root), home(&b.tip)])
            .collect();
        let want = [
            [[0.0, 0.0, 0.0], [0.0, 0.0, 0.5]],
            [[0.0, 0.0, 0.5], [1.1, 0.0, 0.5]],
            [[1.1, 0.0, 0.5], [1.1, 0.0, 0.5]],
            [[1.1, 0.0, 0.5], [1.6, 0.0, 0.5]],
        ];
        for (got, want) in ends.iter().zip(want) {
            for (g, w) in got.iter().zip(want) {
                assert!((0..3).all(|k| (g[k] - w[k]).abs() < 1e-12), "{ends:?}");
            }
        }
    }
}
