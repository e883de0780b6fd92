//! Per-call scratch space: on the stack for the chains we expect, so that a single
//! FK or Jacobian call allocates nothing; on the heap for longer chains.

/// Chains up to this many joints get their scratch on the stack.
const STACK_DOF: usize = 16;

/// Runs `f` on a scratch slice of `n` copies of `init`.
///
/// The stack buffer comes in sizes 4, 8 and 16: every slot of it is written with
/// `init` first, and for the dynamics' per-link records (~150 bytes each) filling 16
/// of them costs more than a 4-joint mass matrix itself.
#[inline]
pub(crate) fn with_scratch<T: Copy, R>(n: usize, init: T, f: impl FnOnce(&mut [T]) -> R) -> R {
    if n <= 4 {
        f(&mut [init; 4][..n])
    } else if n <= 8 {
        f(&mut [init; 8][..n])
    } else if n <= STACK_DOF {
        f(&mut [init; STACK_DOF][..n])
    } else {
        f(&mut vec![init; n])
    }
}
