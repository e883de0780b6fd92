"""Whatever Python throws at the API, it answers with a finite array, a NutarmError or a
TypeError: never a panic (pyo3's PanicException is a BaseException), a crash or a NaN."""

import warnings

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import nutarm

scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**400), max_value=10**400),
    st.booleans(),
    st.none(),
    st.text(max_size=3),
    st.complex_numbers(max_magnitude=10),
)
garbage = st.recursive(
    scalars, lambda kids: st.lists(kids, max_size=5) | st.tuples(kids), max_leaves=20
)


def answers_sanely(call):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out = call()
    except (nutarm.NutarmError, TypeError):
        return
    assert np.all(np.isfinite(np.asarray(out)))


@settings(max_examples=500)
@given(q=garbage, w=garbage, g=garbage)
def test_garbage_in(arm, q, w, g):
    answers_sanely(lambda: arm.fk(q))
    answers_sanely(lambda: arm.fk_frames(q))
    answers_sanely(lambda: arm.jacobian(q, "body"))
    answers_sanely(lambda: arm.joint_torques(q, w))
    answers_sanely(lambda: arm.gravity_torques(q, g))


@settings(max_examples=300)
@given(screws=garbage, home=garbage, rows=garbage)
def test_garbage_models(screws, home, rows):
    answers_sanely(lambda: nutarm.Robot.from_poe(screws, home).home)
    answers_sanely(lambda: nutarm.Robot.from_dh(rows, convention="standard", joint_types="RR").home)


def test_empty_and_huge_batches(arm):
    assert arm.fk(np.zeros((0, 4))).shape == (0, 4, 4)
    assert arm.jacobian(np.zeros((2, 0, 4))).shape == (2, 0, 6, 4)
    answers_sanely(lambda: arm.fk(np.zeros((0,))))


@settings(max_examples=300)
@given(
    q=st.lists(
        st.one_of(st.floats(-1e6, 1e6), st.just(np.nan), st.just(-np.inf)), min_size=0, max_size=9
    ),
    lead=st.sampled_from([(), (1,), (2,), (3, 1)]),
    dtype=st.sampled_from([np.float64, np.float32, np.int64]),
)
def test_near_miss_arrays(arm, q, lead, dtype):
    """Arrays of almost the right shape and content: wrong lengths, NaN, other dtypes."""
    with np.errstate(invalid="ignore"):
        arr = np.broadcast_to(np.asarray(q, dtype=np.float64).astype(dtype), lead + (len(q),))
    answers_sanely(lambda: arm.fk(arr))
    answers_sanely(lambda: arm.gravity_torques(arr))
