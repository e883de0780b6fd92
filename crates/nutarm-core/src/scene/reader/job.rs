//! The `[[job]]` table: the nuts of one joint, the pattern, the passes (percent of each
//! nut's torque) and whether a check pass follows.
//!
//! ```toml
//! [[job]]
//! name = "flange"
//! nuts = ["bolt0", "bolt1"]   # default: every nut, in the file's order
//! pattern = "star"            # star | given | optimize (default star)
//! passes = [30, 60, 100]      # percent of each nut's torque (default 30, 60, 100)
//! check_pass = true           # a pass at 100 % round the circle (default false)
//! ```

use toml::de::DeTable;

use super::Reader;
use crate::error::Result;
use crate::scene::Nut;
use crate::scene::{JobSpec, Pattern};

pub(super) const JOB_KEYS: &[&str] = &["name", "nuts", "pattern", "passes", "check_pass"];

impl Reader<'_> {
    /// One job; its nuts must be among `nuts` (the file's), each once.
    pub(super) fn job(&self, t: &DeTable<'_>, nuts: &[Nut]) -> Result<JobSpec> {
        let name = self.name(t, "job")?;
        self.known_keys(t, JOB_KEYS, &format!("[[job]] \"{name}\""))?;
        let e = self.entry(t, "job", &name);
        let mut names = Vec::new();
        if let Some(v) = e.get("nuts") {
            let items = v
                .as_array()
                .ok_or_else(|| e.fail("nuts", "nuts must be a list of nut names"))?;
            for item in items.iter() {
                let Some(n) = item.get_ref().as_str() else {
                    return Err(e.fail("nuts", "nuts must be a list of nut names (strings)"));
                };
                if !nuts.iter().any(|k| k.name == n) {
                    let known: Vec<&str> = nuts.iter().map(|k| k.name.as_str()).collect();
                    let message = format!(
                        "nut \"{n}\" is not in the file; its nuts are [{}]",
                        known.join(", ")
                    );
                    return Err(e.fail("nuts", message));
                }
                if names.iter().any(|k| k == n) {
                    return Err(e.fail("nuts", format!("nut \"{n}\" is named twice")));
                }
                names.push(n.to_string());
            }
        }
        let pattern = match e.text("pattern")? {
            None => Pattern::Star,
            Some(w) => Pattern::parse(w).map_err(|_| {
                e.fail(
                    "pattern",
                    format!("pattern = \"{w}\": give {}", Pattern::CHOICES),
                )
            })?,
        };
        let passes = match e.get("passes") {
            None => JobSpec::PASSES.to_vec(),
            Some(v) => {
                let items = v.as_array().ok_or_else(|| {
                    e.fail(
                        "passes",
                        "passes must be a list of percentages, e.g. [30, 60, 100]",
                    )
                })?;
                let mut out = Vec::new();
                for item in items.iter() {
                    out.push(e.number_of("passes", item.get_ref())? / 100.0);
                }
                JobSpec::check_passes(&out).map_err(|(i, _)| {
                    let message = match out.get(i) {
                        None => "a job needs at least one pass".to_string(),
                        Some(p) => {
                            format!("pass {i} is {} %: give a percentage in (0, 100]", p * 100.0)
                        }
                    };
                    e.fail("passes", message)
                })?;
                out
            }
        };
        let check_pass = match e.get("check_pass") {
            None => false,
            Some(v) => v
                .as_bool()
                .ok_or_else(|| e.fail("check_pass", "check_pass must be true or false"))?,
        };
        Ok(JobSpec {
            name,
            nuts: names,
            pattern,
            passes,
            check_pass,
        })
    }
}
