//! What every TOML reader of the crate (scene files, model files) shares: the text's
//! line table for the `toml` crate's byte spans, `Parse` errors naming line and
//! element, unknown keys refused with the nearest known key suggested, arrays of
//! tables, and numbers read from their source text (integers of any radix, floats,
//! nan and inf) so that NaN and infinities are caught where they are written.

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use crate::error::{Error, Result};

mod entry;
pub(crate) use entry::Entry;

/// A TOML document's text and where its lines start.
pub(crate) struct TomlText<'t> {
    text: &'t str,
    /// Byte offset of the start of each line; line k + 1 starts at `line_starts[k]`.
    line_starts: Vec<usize>,
}

impl<'t> TomlText<'t> {
    pub(crate) fn new(text: &'t str) -> Self {
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        TomlText { text, line_starts }
    }

    /// The parsed document; malformed text is an error on the parser's line.
    pub(crate) fn parse(&self) -> Result<Spanned<DeTable<'t>>> {
        DeTable::parse(self.text).map_err(|e| {
            let line = e.span().map_or(1, |s| self.line(s.start));
            let message = format!("malformed TOML: {}", e.message().trim());
            self.fail(line, "the TOML", message)
        })
    }

    /// The 1-based line of a byte offset.
    pub(crate) fn line(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&s| s <= offset).max(1)
    }

    pub(crate) fn fail(&self, line: usize, element: &str, message: impl Into<String>) -> Error {
        Error::Parse {
            line,
            element: element.to_string(),
            message: message.into(),
        }
    }

    /// The line of `key` in `table`; 1 if the table has no such key.
    pub(crate) fn key_line(&self, table: &DeTable<'_>, key: &str) -> usize {
        table
            .get_key_value(key)
            .map_or(1, |(k, _)| self.line(k.span().start))
    }

    /// The line of a table: that of its first key (1 for an empty table).
    pub(crate) fn table_line(&self, t: &DeTable<'_>) -> usize {
        t.keys()
            .map(|k| self.line(k.span().start))
            .min()
            .unwrap_or(1)
    }

    /// Fails on the first key of `table` not in `known`, suggesting the nearest.
    pub(crate) fn known_keys(
        &self,
        table: &DeTable<'_>,
        known: &[&str],
        element: &str,
    ) -> Result<()> {
        for key in table.keys() {
            let k = key.get_ref().as_ref();
            if known.contains(&k) {
                continue;
            }
            let hint = nearest(k, known)
                .map(|c| format!(" (did you mean '{c}'?)"))
                .unwrap_or_default();
            let message = format!(
                "unknown key '{k}'{hint}; the known keys here are {}",
                known.join(", ")
            );
            return Err(self.fail(
                self.line(key.span().start),
                &format!("{k} in {element}"),
                message,
            ));
        }
        Ok(())
    }

    /// The tables of the array `[[key]]`, each with its line.
    pub(crate) fn tables<'a, 'i>(
        &self,
        root: &'a DeTable<'i>,
        key: &str,
    ) -> Result<Vec<(&'a DeTable<'i>, usize)>> {
        let Some(v) = root.get(key) else {
            return Ok(Vec::new());
        };
        let Some(items) = v.get_ref().as_array() else {
            let line = self.line(v.span().start);
            return Err(self.fail(
                line,
                key,
                format!("{key} must be an array of tables: write [[{key}]]"),
            ));
        };
        items
            .iter()
            .map(|item| match item.get_ref().as_table() {
                Some(t) => Ok((t, self.line(item.span().start))),
                None => Err(self.fail(
                    self.line(item.span().start),
                    key,
                    format!("each {key} must be a table"),
                )),
            })
            .collect()
    }
}

/// The known key within two edits of `key`, for "did you mean".
pub(crate) fn nearest<'k>(key: &str, known: &[&'k str]) -> Option<&'k str> {
    known
        .iter()
        .map(|c| (edit_distance(key, c), *c))
        .min()
        .filter(|(d, _)| *d <= 2)
        .map(|(_, c)| c)
}

/// The Levenshtein distance.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(here + 1);
            prev = here;
        }
    }
    row[b.len()]
}

/// The number a TOML integer or float is (any radix, `_` separators, nan and inf
/// with a sign); `None` for any other type. Not checked to be finite.
pub(crate) fn number(v: &DeValue<'_>) -> Option<f64> {
    match v {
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
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_count_from_one_at_every_newline() {
        let t = TomlText::new("a = 1\n\nb = 2\n");
        assert_eq!(
            [t.line(0), t.line(5), t.line(6), t.line(7), t.line(99)],
            [1, 1, 2, 3, 4]
        );
    }

    #[test]
    fn the_nearest_key_is_within_two_edits() {
        let known = ["limits", "mass", "convention"];
        assert_eq!(nearest("limit", &known), Some("limits"));
        assert_eq!(nearest("mas", &known), Some("mass"));
        assert_eq!(nearest("convension", &known), Some("convention"));
        assert_eq!(nearest("offset", &known), None);
    }
}
