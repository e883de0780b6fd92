//! A link's own elasticity: a straight tube between two points of the chain, which
//! bends, twists and stretches under the wrench it carries (`algo::compliance`).

use crate::error::{check_finite, Error, ModelError, Result};
use crate::lie::Vec3;

/// A tube's section and material, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TubeSection {
    /// Outer and inner diameter in m (inner 0: a solid rod).
    pub outer_diameter: f64,
    pub inner_diameter: f64,
    /// Young's modulus E and shear modulus G in Pa (steel: 210e9 and 81e9; aluminium
    /// 6061: 69e9 and 26e9).
    pub youngs_modulus: f64,
    pub shear_modulus: f64,
}

impl TubeSection {
    /// A structural steel tube (E = 210 GPa, G = 81 GPa) of these diameters (m).
    pub fn steel(outer_diameter: f64, inner_diameter: f64) -> TubeSection {
        TubeSection {
            outer_diameter,
            inner_diameter,
            youngs_modulus: 210e9,
            shear_modulus: 81e9,
        }
    }

    /// A solid rod (inner diameter 0) of this outer diameter (m) and moduli (Pa).
    pub fn solid(outer_diameter: f64, youngs_modulus: f64, shear_modulus: f64) -> TubeSection {
        TubeSection {
            outer_diameter,
            inner_diameter: 0.0,
            youngs_modulus,
            shear_modulus,
        }
    }

    /// Area A = π (D² − d²) / 4, m².
    pub fn area(&self) -> f64 {
        let (d, i) = (self.outer_diameter, self.inner_diameter);
        std::f64::consts::PI * (d * d - i * i) / 4.0
    }

    /// Second moment of area about a diameter, I = π (D⁴ − d⁴) / 64, m⁴.
    pub fn second_moment(&self) -> f64 {
        let (d, i) = (self.outer_diameter, self.inner_diameter);
        std::f64::consts::PI * (d.powi(4) - i.powi(4)) / 64.0
    }

    /// Torsion constant of a circular tube, the polar moment J = 2 I, m⁴.
    pub fn torsion_constant(&self) -> f64 {
        2.0 * self.second_moment()
    }
}

/// One end of a beam: a point fixed in a link's frame (link 0: the base).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamEnd {
    pub link: usize,
    pub point: Vec3,
}

/// A straight tube from `root` (the end toward the base, where it is held) to `tip`.
/// The ends may sit on different links (a telescopic boom's exposed length runs from
/// the sleeve's mouth to the slider's end), so its length follows q.
#[derive(Clone, Debug, PartialEq)]
pub struct Beam {
    pub name: String,
    pub root: BeamEnd,
    pub tip: BeamEnd,
    pub section: TubeSection,
}

impl Beam {
    pub(crate) fn validate(&self, links: usize) -> Result<()> {
        let fail = |why: String| {
            Err(Error::Model(ModelError::BadBeam {
                name: self.name.clone(),
                why,
            }))
        };
        for end in [&self.root, &self.tip] {
            check_finite(&format!("beam '{}' end", self.name), &end.point)?;
            if end.link > links {
                return fail(format!(
                    "an end is on link {}, but the arm has links 0..={links}",
                    end.link
                ));
            }
        }
        if self.tip.link < self.root.link {
            return fail("its tip is on a link before its root's".into());
        }
        let s = &self.section;
        let values = [
            s.outer_diameter,
            s.inner_diameter,
            s.youngs_modulus,
            s.shear_modulus,
        ];
        check_finite(&format!("beam '{}' section", self.name), &values)?;
        if !(s.inner_diameter >= 0.0 && s.outer_diameter > s.inner_diameter) {
            return fail(format!(
                "diameters {} (outer) and {} (inner) m: the outer must exceed the inner, \
                 which must not be negative",
                s.outer_diameter, s.inner_diameter
            ));
        }
        if !(s.youngs_modulus > 0.0 && s.shear_modulus > 0.0) {
            return fail(format!(
                "E = {} Pa and G = {} Pa: both moduli must be above zero",
                s.youngs_modulus, s.shear_modulus
            ));
        }
        Ok(())
    }
}
