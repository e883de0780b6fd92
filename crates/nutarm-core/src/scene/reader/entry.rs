//! The scene's own typed values of one table: sizes and poses, in the file's units.

use super::Units;
use crate::error::Result;
use crate::lie::Se3;
use crate::toml_text::Entry;

impl Entry<'_, '_, '_> {
    /// A length, scaled to metres: required to be positive.
    pub(super) fn size(&self, key: &str, units: &Units) -> Result<f64> {
        let x = self.required_number(key)?;
        if x <= 0.0 {
            return Err(self.fail(key, format!("{key} = {x}: it must be positive")));
        }
        Ok(x * units.length)
    }

    pub(super) fn pose(&self, units: &Units) -> Result<Se3> {
        let p = self.triple("position")?.unwrap_or([0.0; 3]);
        let rpy = self.triple("rpy")?.unwrap_or([0.0; 3]);
        Ok(Se3::from_rpy(
            p.map(|c| c * units.length),
            rpy.map(|a| a * units.angle),
        ))
    }
}
