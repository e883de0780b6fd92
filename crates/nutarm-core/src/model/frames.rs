//! Named frames fixed to the links: every link of a URDF chain (those joined by fixed
//! joints too) and, for any chain, `link0` (the base) … `linkN` and `tool`, the names
//! `to_urdf` writes. FK and Jacobians of any of them are in `algo::links`.

use crate::error::{Error, Result};
use crate::lie::Se3;

/// A frame fixed to link `link` (0 is the base) at `offset` in that link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkFrame {
    pub name: String,
    pub link: usize,
    pub offset: Se3,
}

/// `link0` … `link{dof}` at the link origins and `tool` at the tool frame.
pub(crate) fn default_frames(dof: usize, tool: &Se3) -> Vec<LinkFrame> {
    let mut frames: Vec<LinkFrame> = (0..=dof)
        .map(|k| LinkFrame {
            name: format!("link{k}"),
            link: k,
            offset: Se3::IDENTITY,
        })
        .collect();
    frames.push(LinkFrame {
        name: "tool".into(),
        link: dof,
        offset: *tool,
    });
    frames
}

/// The frame called `name`, or an error listing the names there are.
pub(crate) fn find<'a>(frames: &'a [LinkFrame], name: &str) -> Result<&'a LinkFrame> {
    frames.iter().find(|f| f.name == name).ok_or_else(|| {
        let names: Vec<&str> = frames.iter().map(|f| f.name.as_str()).collect();
        Error::UnknownLink {
            name: name.to_string(),
            known: names.join(", "),
        }
    })
}
