//! The second level of the sphere path's hierarchy: each link's spheres split into
//! cells of a few neighbours, each in its own bounding ball (built once). A link ball
//! test that has to be refined asks its cells first and visits the spheres of only
//! the cells whose bound could matter; a self group (two links' balls) is refined by
//! cell pairs (`Block`s). On the spherized Panda the hand's 27 spheres against the
//! forearm's 12 (324 pairs, the two links' balls always overlapping) were most of a
//! certificate's distances: by cells, a few blocks of 3 × 3 pairs are visited.

use super::{bounding_ball, Vec3};

/// The most spheres in a cell: a split stops below it.
const CELL: usize = 4;

/// A few spheres of one link in their bounding ball (the link's frame).
#[derive(Clone, Debug)]
pub(super) struct Cell {
    pub link: usize,
    pub local: Vec3,
    pub radius: f64,
    /// The spheres inside that are tested against the scene.
    pub to_scene: Vec<usize>,
}

/// The self pairs between one cell of the farther link (far) and one of the nearer
/// (near): per sphere of the far cell, its partners in the near cell.
#[derive(Clone, Debug)]
pub(super) struct Block {
    pub far: usize,
    pub near: usize,
    pub rows: Vec<(usize, Vec<usize>)>,
}

/// The spheres `on` (one link's) split into cells of at most `CELL`, each split at the
/// median along the axis where the centres spread most: neighbours share a cell, so
/// a cell's ball stays small. Returns each cell's spheres.
pub(super) fn split(on: &[usize], local: &[Vec3]) -> Vec<Vec<usize>> {
    if on.len() <= CELL {
        return vec![on.to_vec()];
    }
    let spread = |a: usize| {
        let xs = on.iter().map(|&k| local[k][a]);
        xs.clone().fold(f64::NEG_INFINITY, f64::max) - xs.fold(f64::INFINITY, f64::min)
    };
    let axis = (0..3)
        .max_by(|&a, &b| spread(a).total_cmp(&spread(b)))
        .unwrap_or(0);
    let mut sorted = on.to_vec();
    sorted.sort_by(|&a, &b| local[a][axis].total_cmp(&local[b][axis]));
    let (lo, hi) = sorted.split_at(sorted.len() / 2);
    let mut out = split(lo, local);
    out.extend(split(hi, local));
    out
}

/// The cell of spheres `members` on `link`; `to_scene[k]`: whether sphere k is
/// tested against the scene.
pub(super) fn cell(
    link: usize,
    members: &[usize],
    local: &[Vec3],
    radius: &[f64],
    to_scene: &[bool],
) -> Cell {
    let centres: Vec<Vec3> = members.iter().map(|&k| local[k]).collect();
    let radii: Vec<f64> = members.iter().map(|&k| radius[k]).collect();
    let (c, r) = bounding_ball(&centres, &radii);
    Cell {
        link,
        local: c,
        radius: r,
        to_scene: members.iter().copied().filter(|&k| to_scene[k]).collect(),
    }
}

/// A group's pairs (far sphere, its near partners) regrouped by cell pairs;
/// `cell_of[k]`: sphere k's cell.
pub(super) fn blocks(rows: &[(usize, Vec<usize>)], cell_of: &[usize]) -> Vec<Block> {
    let mut out: Vec<Block> = Vec::new();
    for (f, nears) in rows {
        for &n in nears {
            let (cf, cn) = (cell_of[*f], cell_of[n]);
            let b = match out.iter().position(|b| (b.far, b.near) == (cf, cn)) {
                Some(b) => b,
                None => {
                    out.push(Block {
                        far: cf,
                        near: cn,
                        rows: Vec::new(),
                    });
                    out.len() - 1
                }
            };
            match out[b].rows.iter_mut().find(|r| r.0 == *f) {
                Some(r) => r.1.push(n),
                None => out[b].rows.push((*f, vec![n])),
            }
        }
    }
    out
}
