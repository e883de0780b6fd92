//! One `[[obstacle]]` or `[[nut]]` table being read: numbers, triples, sizes and
//! poses by key, in the file's units, each error naming its key, table and line.

use toml::de::{DeTable, DeValue};

use super::{Reader, Units};
use crate::error::{Error, Result};
use crate::lie::{Se3, Vec3};

/// One obstacle or nut table being read: errors name its key and the table.
pub(super) struct Entry<'r, 't, 'a, 'i> {
    pub(super) r: &'r Reader<'t>,
    pub(super) t: &'a DeTable<'i>,
    pub(super) table: &'static str,
    pub(super) name: String,
}

impl Entry<'_, '_, '_, '_> {
    pub(super) fn fail(&self, key: &str, message: impl Into<String>) -> Error {
        self.r.fail(
            self.r.key_line(self.t, key),
            &self.r.element(key, self.table, &self.name),
            message,
        )
    }

    pub(super) fn number_of(&self, key: &str, v: &DeValue<'_>) -> Result<f64> {
        let parsed = match v {
            DeValue::Integer(i) => {
                let digits = i.as_str().replace('_', "");
                let (sign, digits) = match digits.strip_prefix('-') {
                    Some(rest) => (-1.0, rest.to_string()),
                    None => (1.0, digits.trim_start_matches('+').to_string()),
                };
                let body = if i.radix() == 10 {
                    digits.as_str()
                } else {
                    &digits[2..]
                };
                i64::from_str_radix(body, i.radix())
                    .ok()
                    .map(|n| sign * n as f64)
            }
            DeValue::Float(f) => {
                let s = f.as_str().replace('_', "");
                s.trim_start_matches('+')
                    .parse::<f64>()
                    .ok()
                    .or(match s.as_str() {
                        "-nan" => Some(f64::NAN),
                        _ => None,
                    })
            }
            _ => None,
        };
        let x = parsed.ok_or_else(|| {
            self.fail(key, format!("{key} must be a number, not {}", v.type_str()))
        })?;
        if !x.is_finite() {
            return Err(self.fail(key, format!("{key} = {x}: values must be finite")));
        }
        Ok(x)
    }

    pub(super) fn number(&self, key: &str) -> Result<Option<f64>> {
        self.t
            .get(key)
            .map(|v| self.number_of(key, v.get_ref()))
            .transpose()
    }

    pub(super) fn required_number(&self, key: &str) -> Result<f64> {
        self.number(key)?.ok_or_else(|| self.missing(key))
    }

    pub(super) fn missing(&self, key: &str) -> Error {
        let element = self.r.element(key, self.table, &self.name);
        self.r.fail(
            self.r.table_line(self.t),
            &element,
            format!("{key} is required"),
        )
    }

    pub(super) fn triple(&self, key: &str) -> Result<Option<Vec3>> {
        let Some(v) = self.t.get(key) else {
            return Ok(None);
        };
        let Some(items) = v.get_ref().as_array() else {
            return Err(self.fail(key, format!("{key} must be an array of 3 numbers")));
        };
        if items.len() != 3 {
            return Err(self.fail(key, format!("{key} has {} values, it needs 3", items.len())));
        }
        let mut out = [0.0; 3];
        for (slot, item) in out.iter_mut().zip(items.iter()) {
            *slot = self.number_of(key, item.get_ref())?;
        }
        Ok(Some(out))
    }

    pub(super) fn required_triple(&self, key: &str) -> Result<Vec3> {
        self.triple(key)?.ok_or_else(|| self.missing(key))
    }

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
