//! The screw axes of a chain at home, in the space or the body frame: the columns of
//! its Jacobian at q = 0 (Lynch & Park's S_i and B_i), whatever door built it.

use std::str::FromStr;

use super::{jacobian, Frame};
use crate::error::{Error, Result};
use crate::model::Model;

/// Which frame `screws` expresses the axes in: space S_i, or body B_i = Ad_{M⁻¹} S_i.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScrewFrame {
    Space,
    Body,
}

impl FromStr for ScrewFrame {
    type Err = Error;
    fn from_str(s: &str) -> Result<ScrewFrame> {
        match s {
            "space" => Ok(ScrewFrame::Space),
            "body" => Ok(ScrewFrame::Body),
            other => Err(Error::UnknownChoice {
                name: "frame".into(),
                value: other.into(),
                choices: "\"space\" or \"body\"",
            }),
        }
    }
}

/// The screw axes of any chain at home: the columns of its Jacobian at q = 0.
pub fn screws(model: &Model, frame: ScrewFrame) -> Result<Vec<[f64; 6]>> {
    let n = model.dof();
    let mut j = vec![0.0; 6 * n];
    let frame = match frame {
        ScrewFrame::Space => Frame::Space,
        ScrewFrame::Body => Frame::Body,
    };
    jacobian(model, &vec![0.0; n], frame, &mut j)?;
    Ok((0..n)
        .map(|c| std::array::from_fn(|r| j[r * n + c]))
        .collect())
}
