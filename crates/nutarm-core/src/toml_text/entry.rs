//! One table of a TOML document being read: typed values by key, each error naming
//! the key, the table and the line.

use toml::de::{DeTable, DeValue};

use super::{number, TomlText};
use crate::error::{Error, Result};

/// One table being read.
pub(crate) struct Entry<'a, 't, 'i> {
    pub(crate) toml: &'a TomlText<'t>,
    pub(crate) t: &'a DeTable<'i>,
    /// How errors name the table: `[[obstacle]] "pipe"`, `[[joint]] 2`, `[units]`.
    pub(crate) label: String,
    /// The line errors about the table as a whole (a missing key) point at.
    pub(crate) line: usize,
}

impl<'a, 'i> Entry<'a, '_, 'i> {
    /// An error about `key`, on its line (the table's if it is absent).
    pub(crate) fn fail(&self, key: &str, message: impl Into<String>) -> Error {
        let line = match self.t.get_key_value(key) {
            Some((k, _)) => self.toml.line(k.span().start),
            None => self.line,
        };
        self.toml
            .fail(line, &format!("{key} in {}", self.label), message)
    }

    /// An error about the table as a whole, on its line.
    pub(crate) fn fail_table(&self, message: impl Into<String>) -> Error {
        self.toml.fail(self.line, &self.label, message)
    }

    pub(crate) fn missing(&self, key: &str) -> Error {
        self.toml.fail(
            self.line,
            &format!("{key} in {}", self.label),
            format!("{key} is required"),
        )
    }

    pub(crate) fn get(&self, key: &str) -> Option<&'a DeValue<'i>> {
        self.t.get(key).map(|v| v.get_ref())
    }

    /// A finite number; `key` names it in errors.
    pub(crate) fn number_of(&self, key: &str, v: &DeValue<'_>) -> Result<f64> {
        let x = self.raw(key, v)?;
        if !x.is_finite() {
            return Err(self.fail(key, format!("{key} = {x}: values must be finite")));
        }
        Ok(x)
    }

    /// A number or ±inf (a bound that leaves a side open), not NaN.
    pub(crate) fn bound_of(&self, key: &str, v: &DeValue<'_>) -> Result<f64> {
        let x = self.raw(key, v)?;
        if x.is_nan() {
            return Err(self.fail(
                key,
                format!("{key} = NaN: values must be finite (or ±inf for an open bound)"),
            ));
        }
        Ok(x)
    }

    fn raw(&self, key: &str, v: &DeValue<'_>) -> Result<f64> {
        number(v)
            .ok_or_else(|| self.fail(key, format!("{key} must be a number, not {}", v.type_str())))
    }

    pub(crate) fn bound(&self, key: &str) -> Result<Option<f64>> {
        self.get(key).map(|v| self.bound_of(key, v)).transpose()
    }

    pub(crate) fn number(&self, key: &str) -> Result<Option<f64>> {
        self.get(key).map(|v| self.number_of(key, v)).transpose()
    }

    pub(crate) fn required_number(&self, key: &str) -> Result<f64> {
        self.number(key)?.ok_or_else(|| self.missing(key))
    }

    /// An array of exactly `N` finite numbers.
    pub(crate) fn numbers<const N: usize>(&self, key: &str) -> Result<Option<[f64; N]>> {
        self.array(key, Self::number_of)
    }

    /// An array of exactly `N` numbers or ±inf.
    pub(crate) fn bounds<const N: usize>(&self, key: &str) -> Result<Option<[f64; N]>> {
        self.array(key, Self::bound_of)
    }

    fn array<const N: usize>(
        &self,
        key: &str,
        each: fn(&Self, &str, &DeValue<'_>) -> Result<f64>,
    ) -> Result<Option<[f64; N]>> {
        let Some(v) = self.get(key) else {
            return Ok(None);
        };
        let Some(items) = v.as_array() else {
            return Err(self.fail(
                key,
                format!(
                    "{key} is not a list of {N} numbers: it is a {}",
                    v.type_str()
                ),
            ));
        };
        if items.len() != N {
            return Err(self.fail(
                key,
                format!(
                    "{key} is not a list of {N} numbers: it has {} values, it needs {N}",
                    items.len()
                ),
            ));
        }
        let mut out = [0.0; N];
        for (slot, item) in out.iter_mut().zip(items.iter()) {
            *slot = each(self, key, item.get_ref())?;
        }
        Ok(Some(out))
    }

    pub(crate) fn required_numbers<const N: usize>(&self, key: &str) -> Result<[f64; N]> {
        self.numbers(key)?.ok_or_else(|| self.missing(key))
    }

    pub(crate) fn triple(&self, key: &str) -> Result<Option<[f64; 3]>> {
        self.numbers(key)
    }

    pub(crate) fn required_triple(&self, key: &str) -> Result<[f64; 3]> {
        self.required_numbers(key)
    }

    /// A string value.
    pub(crate) fn text(&self, key: &str) -> Result<Option<&'a str>> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => v.as_str().map(Some).ok_or_else(|| {
                self.fail(key, format!("{key} must be a string, not {}", v.type_str()))
            }),
        }
    }
}
