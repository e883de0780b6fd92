//! Per-call scratch space: on the stack for the chains we expect, so that a single
//! FK or Jacobian call allocates nothing; on the heap for longer chains.

/// Chains up to this many joints get their scratch on the stack.
const STACK_DOF: usize = 16;

/// Runs `f` on a scratch slice of `n` copies of `init`.
#[inline]
pub(crate) fn with_scratch<T: Copy, R>(n: usize, init: T, f: impl FnOnce(&mut [T]) -> R) -> R {
    if n <= STACK_DOF {
        let mut buf = [init; STACK_DOF];
        f(&mut buf[..n])
    } else {
        let mut heap = vec![init; n];
        f(&mut heap)
    }
}
