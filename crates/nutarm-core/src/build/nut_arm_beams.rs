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
    let ends = [
        (at(1, base), at(1, shoulder)),
        (at(2, shoulder), at(2, mouth)),
        // At home q2 = 0: the slider's end is at the mouth, and leaves it as q2 grows.
        (at(2, mouth), at(3, mouth)),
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
