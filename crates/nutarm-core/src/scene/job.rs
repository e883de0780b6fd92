//! A job as written down (a scene file's `[[job]]`, or the caller's arguments): which
//! nuts, in what pattern, in which passes.

use crate::error::{Error, Result};

/// How the nuts of a pass are ordered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    /// PCC-1's legacy cross pattern round the fitted bolt circle.
    Star,
    /// The order the nuts are given in.
    Given,
    /// The order of least transfer time (`job::fastest_order`).
    Optimize,
}

impl Pattern {
    pub const CHOICES: &'static str = "'star', 'given' or 'optimize'";

    pub fn parse(word: &str) -> Result<Pattern> {
        match word {
            "star" => Ok(Pattern::Star),
            "given" => Ok(Pattern::Given),
            "optimize" => Ok(Pattern::Optimize),
            other => Err(Error::UnknownChoice {
                name: "pattern".into(),
                value: other.into(),
                choices: Pattern::CHOICES,
            }),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Pattern::Star => "star",
            Pattern::Given => "given",
            Pattern::Optimize => "optimize",
        }
    }
}

/// A job: its nuts (by name; empty: every nut of the scene, in the file's order), the
/// pattern, the passes as fractions of each nut's torque (and push), and whether a
/// check pass at full torque follows, round the circle.
#[derive(Clone, Debug, PartialEq)]
pub struct JobSpec {
    pub name: String,
    pub nuts: Vec<String>,
    pub pattern: Pattern,
    pub passes: Vec<f64>,
    pub check_pass: bool,
}

impl JobSpec {
    /// PCC-1's legacy passes: 30 %, 60 % and 100 % of the target torque.
    pub const PASSES: [f64; 3] = [0.3, 0.6, 1.0];

    /// The passes, each in (0, 1]; `Err((index, message))` names the first that is not.
    pub fn check_passes(passes: &[f64]) -> std::result::Result<(), (usize, String)> {
        if passes.is_empty() {
            return Err((0, "a job needs at least one pass".into()));
        }
        for (i, &p) in passes.iter().enumerate() {
            if !(p > 0.0 && p <= 1.0) {
                return Err((
                    i,
                    format!("pass {i} is {p} of the torque: give a fraction in (0, 1]"),
                ));
            }
        }
        Ok(())
    }
}
