"""The IK's option classes (IkOptions for Robot.ik and ik_batch, GradientOptions for
ik_gradient): defaults that are the ones the solvers run with, typed errors, and
options= giving the answer that the same keywords give, bit for bit (repr, pickle,
frozen-ness and unknown keywords: test_option_types, with the other option classes)."""

import numpy as np
import pytest
from test_option_types import GRADIENT_KEYWORDS, IK_KEYWORDS

import nutarm
from nutarm import GradientOptions, IkOptions


@pytest.fixture(scope="module")
def targets(arm):
    """Poses of the built-in arm at seeded random postures inside its limits."""
    rng = np.random.default_rng(21)
    return np.array([arm.fk(rng.uniform(*arm.limits.T)) for _ in range(12)])


def same_ik(a, b, what):
    np.testing.assert_array_equal(a.q, b.q, err_msg=what)
    assert (a.converged, a.iterations, a.restarts, a.stop) == (
        b.converged,
        b.iterations,
        b.restarts,
        b.stop,
    ), what
    assert (a.position_error, a.orientation_error) == (b.position_error, b.orientation_error)


def test_each_ik_default_is_what_the_solver_uses_when_not_given(arm, targets):
    """Giving each field its getter's value solves as giving nothing does (the core's
    own Default), and another value solves differently: the getters report the
    defaults the solver runs with, not a copy of them."""
    d = IkOptions()
    pose = targets[0]
    q0 = np.zeros(arm.dof)
    bare = arm.ik(pose, q0=q0)
    for k in IK_KEYWORDS:
        same_ik(arm.ik(pose, q0=q0, **{k: getattr(d, k)}), bare, k)
    # Sensitive: each of these answers differently from the default.
    hard = dict(max_iterations=2, restarts=5)
    few = arm.ik(pose, q0=q0, **hard)
    assert few.iterations != bare.iterations and few.restarts != bare.restarts
    assert not np.array_equal(arm.ik(pose, q0=q0, **hard, seed=1).q, few.q)
    loose = arm.ik(pose, q0=q0, position_tolerance=1e-3, orientation_tolerance=1e-3)
    assert loose.iterations < bare.iterations
    assert arm.ik(pose, q0=q0, all_solutions=True).restarts == d.restarts > bare.restarts
    up = arm.ik(pose[:3, 3], task="axis", axis=[0.0, 0.0, 1.0], tool_axis=[0.0, 0.0, 1.0])
    along = arm.ik(pose[:3, 3], task="axis", axis=[0.0, 0.0, 1.0])
    assert not np.array_equal(up.q, along.q)


def test_each_gradient_default_is_what_the_descent_uses_when_not_given(arm, targets):
    d = GradientOptions()
    p = targets[1][:3, 3]
    bare = arm.ik_gradient(p, max_iterations=2000)
    for k in GRADIENT_KEYWORDS:
        kw = {"max_iterations": 2000} | {k: getattr(d, k)}
        if k == "max_iterations":
            kw = {k: d.max_iterations}
            bare_k = arm.ik_gradient(p)
        else:
            bare_k = bare
        r = arm.ik_gradient(p, **kw)
        np.testing.assert_array_equal(r.q, bare_k.q, err_msg=k)
        assert r.iterations == bare_k.iterations and r.history == bare_k.history, k
    assert arm.ik_gradient(p, max_iterations=2000, rate=2e-3).history != bare.history
    assert arm.ik_gradient(p, max_iterations=2000, threshold=1e-2).iterations < bare.iterations


def test_solving_with_options_is_solving_with_the_same_keywords(arm, targets):
    kw = dict(max_iterations=5, restarts=7, seed=3, position_tolerance=1e-8)
    for pose in targets[:4]:
        same_ik(arm.ik(pose, options=IkOptions(**kw)), arm.ik(pose, **kw), "ik")
    every = dict(kw, max_iterations=30, all_solutions=True)
    p = targets[0][:3, 3]  # a position: a family of solutions on a 4-joint arm
    a = arm.ik(p, task="position", **every)
    b = arm.ik(p, task="position", options=IkOptions(**every))
    assert len(a.solutions) == len(b.solutions) >= 2
    for x, y in zip(a.solutions, b.solutions, strict=True):
        np.testing.assert_array_equal(x, y)
    # Keywords given beside options= replace its fields.
    mixed = arm.ik(targets[0], options=IkOptions(**kw | {"seed": 0}), seed=3)
    same_ik(mixed, arm.ik(targets[0], **kw), "mixed")
    # The axis task with the options' tool axis.
    axis = dict(task="axis", axis=[0.0, 0.0, 1.0])
    same_ik(
        arm.ik(targets[2][:3, 3], **axis, options=IkOptions(tool_axis=[0, 0, 1])),
        arm.ik(targets[2][:3, 3], **axis, tool_axis=[0, 0, 1]),
        "axis",
    )


def test_a_batch_with_options_is_the_batch_with_the_same_keywords(arm, targets):
    kw = dict(max_iterations=4, restarts=3, seed=5)
    a = arm.ik_batch(targets, **kw)
    b = arm.ik_batch(targets, options=IkOptions(**kw))
    for name in ("q", "converged", "position_error", "orientation_error", "iterations"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert a.stop == b.stop
    # One row of the batch is the single solve (as the batch documents).
    np.testing.assert_array_equal(b.q[3], arm.ik(targets[3], options=IkOptions(**kw)).q)


def test_a_batch_refuses_all_solutions(arm, targets):
    with pytest.raises(nutarm.NutarmError, match="all_solutions cannot be given with ik_batch"):
        arm.ik_batch(targets, options=IkOptions(all_solutions=True))


def test_descending_with_options_is_descending_with_the_same_keywords(arm, targets):
    kw = dict(rate=2e-3, threshold=1e-5, gradient_stop="error", max_iterations=3000)
    p = targets[4][:3, 3]
    a = arm.ik_gradient(p, **kw, record_q_history=True)
    b = arm.ik_gradient(p, options=GradientOptions(**kw, record_q_history=True))
    np.testing.assert_array_equal(a.q, b.q)
    assert a.history == b.history and a.iterations == b.iterations
    np.testing.assert_array_equal(a.q_history, b.q_history)
    c = arm.ik_gradient(p, options=GradientOptions(**kw | {"rate": 1e-3}), rate=2e-3)
    assert c.history == arm.ik_gradient(p, **kw).history


def test_getters_give_back_what_was_given():
    o = IkOptions(position_tolerance=1e-6, restarts=2, seed=9, tool_axis=[0, 0, 1])
    assert (o.position_tolerance, o.restarts, o.seed) == (1e-6, 2, 9)
    assert o.tool_axis == (0.0, 0.0, 1.0) and IkOptions().tool_axis is None
    assert IkOptions(tool_axis=None) == IkOptions()  # None: not given
    g = GradientOptions(gradient_stop="error", record_q_history=True, rate=0.5)
    assert (g.gradient_stop, g.record_q_history, g.rate) == ("error", True, 0.5)


def test_equality_and_replace():
    assert IkOptions(seed=1) != IkOptions()
    base = IkOptions(restarts=3)
    assert base.replace(seed=2) == IkOptions(restarts=3, seed=2)
    assert base == IkOptions(restarts=3)  # replace made a new one
    assert base.replace(tool_axis=[0, 1, 0]).replace(seed=1).tool_axis == (0.0, 1.0, 0.0)
    g = GradientOptions(rate=0.1)
    assert g.replace(threshold=0.0) == GradientOptions(rate=0.1, threshold=0.0) != g


def test_the_methods_name_options_among_their_keywords(arm, targets):
    for call in (
        lambda **kw: arm.ik(targets[0], **kw),
        lambda **kw: arm.ik_batch(targets[:1], **kw),
        lambda **kw: arm.ik_gradient(targets[0][:3, 3], **kw),
    ):
        with pytest.raises(TypeError) as e:
            call(x=1)
        assert "options" in e.value.known


@pytest.mark.parametrize(
    ("make", "kw", "error", "words"),
    [
        (IkOptions, {"restarts": -1}, nutarm.NutarmError, "restarts"),
        (IkOptions, {"tool_axis": [1, 0]}, nutarm.NutarmError, "tool_axis"),
        (GradientOptions, {"gradient_stop": "slope"}, nutarm.NutarmError, "gradient_stop"),
        (GradientOptions, {"max_iterations": -2}, nutarm.NutarmError, "max_iterations"),
    ],
)
def test_a_wrong_value_is_a_typed_error_naming_it(make, kw, error, words):
    with pytest.raises(error, match=words):
        make(**kw)


def test_a_wrong_options_object_is_refused(arm, targets):
    with pytest.raises(TypeError, match="'options' must be a nutarm.IkOptions"):
        arm.ik(targets[0], options=GradientOptions())
    with pytest.raises(TypeError, match="'options' must be a nutarm.IkOptions"):
        arm.ik_batch(targets, options=nutarm.TaskOptions())
    with pytest.raises(TypeError, match="'options' must be a nutarm.GradientOptions"):
        arm.ik_gradient(targets[0][:3, 3], options=IkOptions())
