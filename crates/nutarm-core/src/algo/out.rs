//! Where batches write: the output buffer (initialised or not) and the row runner that
//! spreads rows over cores.
//!
//! A new NumPy array is memory nobody has written yet. A `&mut [f64]` over it would be
//! undefined behaviour even if every value were written before any is read, and zeroing
//! 12.8 MB for a 100k-row FK batch costs a memset of its own; so a batch takes
//! `Out::Uninit`, and the runner initialises each row (a few cache lines, written again
//! right away) just before the row's function fills it. The two casts below are the
//! crate's only unsafe code.

use std::mem::MaybeUninit;

use rayon::prelude::*;

use crate::error::Result;

/// Below this many rows a batch runs on the calling thread: splitting costs more.
const PARALLEL_ROWS: usize = 256;
/// Rows per rayon task, so that each task does a few microseconds of work.
const ROWS_PER_TASK: usize = 128;

/// A batch's output: values already initialised, or memory not yet written (the batch
/// writes every value before returning `Ok`).
///
/// ```
/// use std::mem::MaybeUninit;
/// use nutarm_core::algo::batch::{fk_batch, Rows};
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// let rows = Rows::new(&arm, &[0.0; 4])?;
/// let mut fresh = vec![MaybeUninit::<f64>::uninit(); 16];
/// fk_batch(&arm, &rows, fresh.as_mut_slice())?; // every value written
/// let mut poses = vec![0.0; 16];
/// fk_batch(&arm, &rows, &mut poses)?;
/// # Ok::<(), nutarm_core::Error>(())
/// ```
#[derive(Debug)]
pub enum Out<'a> {
    Init(&'a mut [f64]),
    Uninit(&'a mut [MaybeUninit<f64>]),
}

impl Out<'_> {
    pub fn len(&self) -> usize {
        match self {
            Out::Init(s) => s.len(),
            Out::Uninit(s) => s.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<'a> Out<'a> {
    /// The buffer as slots to write, for the length of the borrow.
    pub(crate) fn into_slots(self) -> &'a mut [MaybeUninit<f64>] {
        match self {
            Out::Init(s) => as_uninit(s),
            Out::Uninit(s) => s,
        }
    }
}

impl<'a> From<&'a mut [f64]> for Out<'a> {
    fn from(s: &'a mut [f64]) -> Self {
        Out::Init(s)
    }
}

impl<'a> From<&'a mut Vec<f64>> for Out<'a> {
    fn from(s: &'a mut Vec<f64>) -> Self {
        Out::Init(s.as_mut_slice())
    }
}

impl<'a, const N: usize> From<&'a mut [f64; N]> for Out<'a> {
    fn from(s: &'a mut [f64; N]) -> Self {
        Out::Init(s.as_mut_slice())
    }
}

impl<'a> From<&'a mut [MaybeUninit<f64>]> for Out<'a> {
    fn from(s: &'a mut [MaybeUninit<f64>]) -> Self {
        Out::Uninit(s)
    }
}

/// Initialised values seen as slots to write.
#[allow(unsafe_code)]
pub(crate) fn as_uninit<O>(s: &mut [O]) -> &mut [MaybeUninit<O>] {
    // SAFETY: MaybeUninit<O> has O's layout. Every user writes initialised values
    // only (`init_row`), so the slice stays initialised for its owner.
    unsafe { &mut *(s as *mut [O] as *mut [MaybeUninit<O>]) }
}

/// Writes `v` into every slot of a row and hands the row out as values.
#[allow(unsafe_code)]
fn init_row<O: Copy>(row: &mut [MaybeUninit<O>], v: O) -> &mut [O] {
    for slot in row.iter_mut() {
        slot.write(v);
    }
    // SAFETY: every element was written on the line above.
    unsafe { &mut *(row as *mut [MaybeUninit<O>] as *mut [O]) }
}

/// Runs `f(row, input_row, out_row)` over rows of `input` (`in_stride` values each, at
/// least 1) and `out` (`out_stride` slots each; each row is set to `blank` first), on
/// the calling thread below `PARALLEL_ROWS` rows and in rayon tasks of `ROWS_PER_TASK`
/// rows above. Every batch of the crate runs here. The error is that of the first
/// failing row in row order (a task stops at its first error; the others run on).
pub(crate) fn try_for_each_row<I, O, F>(
    input: &[I],
    in_stride: usize,
    out: &mut [MaybeUninit<O>],
    out_stride: usize,
    blank: O,
    f: F,
) -> Result<()>
where
    I: Sync,
    O: Copy + Send + Sync,
    F: Fn(usize, &[I], &mut [O]) -> Result<()> + Sync,
{
    let count = input.len() / in_stride;
    debug_assert_eq!(out.len(), count * out_stride);
    let task = |first: usize, ic: &[I], oc: &mut [MaybeUninit<O>]| -> Result<()> {
        let rows = ic
            .chunks_exact(in_stride)
            .zip(oc.chunks_exact_mut(out_stride));
        for (r, (i, o)) in rows.enumerate() {
            f(first + r, i, init_row(o, blank))?;
        }
        Ok(())
    };
    if count < PARALLEL_ROWS {
        return task(0, input, out);
    }
    let outcomes: Vec<Result<()>> = input
        .par_chunks(in_stride * ROWS_PER_TASK)
        .zip(out.par_chunks_mut(out_stride * ROWS_PER_TASK))
        .enumerate()
        .map(|(k, (ic, oc))| task(k * ROWS_PER_TASK, ic, oc))
        .collect();
    outcomes.into_iter().collect()
}
