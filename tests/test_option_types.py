"""The core's option structs as Python classes (PlanOptions, TaskOptions,
CollisionOptions; the IK's IkOptions and GradientOptions, whose solvers test_ik_options
runs) and the planners' answers (Planned, PlannedTask, PlannedJob): defaults
that are the ones the core plans and checks with, frozen objects, typed errors, and
options= giving the plan that the same keywords give, bit for bit."""

from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm import CollisionOptions, GradientOptions, IkOptions, PlanOptions, TaskOptions

SCENES = Path(__file__).resolve().parents[1] / "scenes"

PLAN_KEYWORDS = [
    "seed",
    "resolution",
    "step",
    "max_iterations",
    "max_time",
    "shortcut_rounds",
    "self_collision",
    "check_base",
    "single_joint_samples",
    "dynamic_domain",
    "keep_blocked_part",
]
TASK_KEYWORDS = [
    "tool_axis",
    "gravity",
    "resolution",
    "self_collision",
    "check_base",
    "seeds",
    "method",
    "stiffness",
]
IK_KEYWORDS = [
    "position_tolerance",
    "orientation_tolerance",
    "max_iterations",
    "restarts",
    "seed",
    "tool_axis",
    "all_solutions",
]
GRADIENT_KEYWORDS = [
    "rate",
    "threshold",
    "gradient_stop",
    "max_iterations",
    "record_q_history",
    "position_tolerance",
]


@pytest.fixture(scope="module")
def problem():
    """The built-in arm among bench20's boxes, between two free postures (seeded)."""
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(SCENES / "bench20.toml")
    rng = np.random.default_rng(9)
    qs = []
    while len(qs) < 2:
        q = rng.uniform(*arm.limits.T)
        if not arm.collides(q, scene):
            qs.append(list(q))
    return arm, scene, qs[0], qs[1]


def test_each_plan_default_is_what_the_planner_uses_when_not_given(problem):
    """Giving each field its getter's value plans the path that giving nothing plans
    (the core's own Default), and a different value plans another: the getters report
    the defaults the planner runs with, not a copy of them."""
    arm, scene, start, goal = problem
    d = PlanOptions()
    bare = arm._plan_path(scene, start, goal).path
    for k in PLAN_KEYWORDS:
        same = arm._plan_path(scene, start, goal, **{k: getattr(d, k)}).path
        np.testing.assert_array_equal(same, bare, err_msg=k)
    for k, other in [("seed", 1), ("step", 0.5), ("keep_blocked_part", False)]:
        assert getattr(d, k) != other
        p = arm._plan_path(scene, start, goal, **{k: other}).path
        assert p.shape != bare.shape or not np.array_equal(p, bare), k


def test_each_task_default_is_what_the_check_uses_when_not_given(arm):
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    d = TaskOptions()
    bare = arm.check_task(scene, "bolt2")
    for k in TASK_KEYWORDS:
        r = arm.check_task(scene, "bolt2", **{k: getattr(d, k)})
        assert r.feasible == bare.feasible and r.reasons == bare.reasons, k
        for a, b in zip(r.candidates, bare.candidates, strict=True):
            np.testing.assert_array_equal(a.q, b.q, err_msg=k)
            assert (a.clearance, a.label) == (b.clearance, b.label), k
            np.testing.assert_array_equal(a.efforts, b.efforts, err_msg=k)
    # Sensitive: another gravity changes the efforts.
    other = arm.check_task(scene, "bolt2", gravity=[0.0, 0.0, -1.62])
    assert not np.array_equal(other.candidates[0].efforts, bare.candidates[0].efforts)


def test_defaults_and_none():
    # The tool axis None is "the robot's", resolved where the options meet a robot.
    assert TaskOptions().tool_axis is None and TaskOptions().stiffness is None
    assert PlanOptions().dynamic_domain is None
    assert PlanOptions().collision == CollisionOptions() == TaskOptions().collision
    # None counts as not given.
    assert PlanOptions(dynamic_domain=None) == PlanOptions()
    assert TaskOptions(gravity=None, tool_axis=None) == TaskOptions()


def test_getters_give_back_what_was_given():
    p = PlanOptions(seed=7, step=0.25, self_collision=False, dynamic_domain=3.0)
    assert (p.seed, p.step, p.self_collision, p.dynamic_domain) == (7, 0.25, False, 3.0)
    assert p.collision == CollisionOptions(self_collision=False)
    t = TaskOptions(tool_axis=[0, 0, 1], gravity=1.62, method="numeric", stiffness=True)
    assert t.tool_axis == (0.0, 0.0, 1.0) and t.gravity == (0.0, 0.0, -1.62)
    assert t.method == "numeric"
    # The stiffness check's defaults are the simulation's seat allowance: 1 mm, 0.5°.
    assert t.stiffness == pytest.approx({"play": 1e-3, "tilt": np.radians(0.5)}, rel=1e-15)
    assert TaskOptions(stiffness={"play": 2e-3}).stiffness["play"] == 2e-3
    assert TaskOptions(stiffness=False).stiffness is None


@pytest.mark.parametrize(
    "o",
    [
        PlanOptions(),
        PlanOptions(seed=3, resolution=1e-5, dynamic_domain=2.0, check_base=True),
        PlanOptions.vamp_like(),
        TaskOptions(),
        TaskOptions(tool_axis=[0, 0, 1], method="numeric", stiffness={"play": 2e-3}),
        CollisionOptions(check_base=True),
        IkOptions(),
        IkOptions(restarts=0, tool_axis=[0, 0, 1], all_solutions=True),
        GradientOptions(gradient_stop="error", threshold=0.0),
    ],
    ids=repr,
)
def test_repr_is_a_call_that_makes_an_equal_object(o):
    assert eval(repr(o), vars(nutarm)) == o
    assert repr(o).startswith(type(o).__name__ + "(")


def test_equality_and_replace():
    assert PlanOptions(seed=1) != PlanOptions()
    assert PlanOptions().replace(seed=1) == PlanOptions(seed=1)
    base = PlanOptions(step=0.5)
    assert base.replace(seed=2) == PlanOptions(step=0.5, seed=2)
    assert base == PlanOptions(step=0.5)  # replace made a new one
    assert TaskOptions(seeds=3).replace(method="numeric") == TaskOptions(seeds=3, method="numeric")
    assert TaskOptions(stiffness=True).replace(seeds=2).stiffness is not None
    assert PlanOptions.vamp_like().replace() == PlanOptions.vamp_like() != PlanOptions()


@pytest.mark.parametrize(
    ("o", "field"),
    [
        (PlanOptions(), "seed"),
        (PlanOptions(), "collision"),
        (TaskOptions(), "resolution"),
        (CollisionOptions(), "self_collision"),
        (IkOptions(), "restarts"),
        (IkOptions(), "tool_axis"),
        (GradientOptions(), "rate"),
    ],
)
def test_frozen(o, field):
    with pytest.raises(AttributeError):
        setattr(o, field, getattr(o, field))
    with pytest.raises(AttributeError):
        o.new_field = 1


@pytest.mark.parametrize(
    ("make", "name", "known"),
    [
        (PlanOptions, "PlanOptions", PLAN_KEYWORDS),
        (TaskOptions, "TaskOptions", TASK_KEYWORDS),
        (CollisionOptions, "CollisionOptions", ["self_collision", "check_base"]),
        (IkOptions, "IkOptions", IK_KEYWORDS),
        (GradientOptions, "GradientOptions", GRADIENT_KEYWORDS),
    ],
)
def test_an_unknown_keyword_is_a_type_error_naming_the_accepted_ones(make, name, known):
    with pytest.raises(TypeError, match=f"{name}\\(\\) got an unexpected keyword argument 'x'"):
        make(x=1)
    try:
        make(x=1)
    except TypeError as e:
        assert e.name == "x" and sorted(e.known) == sorted(known)
        assert all(k in str(e) for k in known)
    if make is not CollisionOptions:
        with pytest.raises(TypeError, match=f"{name}.replace\\(\\) got an unexpected keyword"):
            make().replace(x=1)
    # options= is the methods', not a field.
    with pytest.raises(TypeError, match="unexpected keyword argument 'options'"):
        make(options=make())


@pytest.mark.parametrize(
    ("make", "kw", "words"),
    [
        (PlanOptions, {"seed": "one"}, "a whole number"),
        (PlanOptions, {"max_iterations": -1}, "a whole number"),
        (PlanOptions, {"step": "far"}, "a real number"),
        (PlanOptions, {"self_collision": 1}, "True or False"),
        (TaskOptions, {"tool_axis": [1, 0]}, "three real numbers"),
        (TaskOptions, {"method": 3}, "text"),
        (CollisionOptions, {"check_base": "yes"}, "True or False"),
        (IkOptions, {"seed": "one"}, "a whole number"),
        (IkOptions, {"position_tolerance": "x"}, "a real number"),
        (IkOptions, {"all_solutions": 1}, "True or False"),
        (GradientOptions, {"record_q_history": "yes"}, "True or False"),
    ],
)
def test_a_wrong_type_is_a_typed_error(make, kw, words):
    with pytest.raises(TypeError, match=f"keyword '{next(iter(kw))}' must be {words}"):
        make(**kw)


def test_a_wrong_choice_or_options_object_is_refused(arm):
    with pytest.raises(nutarm.NutarmError, match="method"):
        TaskOptions(method="fast")
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    with pytest.raises(TypeError, match="'options' must be a nutarm.TaskOptions"):
        arm.check_task(scene, "bolt2", options=PlanOptions())
    with pytest.raises(TypeError, match="'options' must be a nutarm.PlanOptions"):
        arm._plan_path(scene, [0.0] * 4, [0.0] * 4, options=TaskOptions())


def test_planning_with_options_is_planning_with_the_same_keywords(problem):
    arm, scene, start, goal = problem
    kw = dict(seed=4, step=1.0, resolution=0.003, max_iterations=5000)
    by_keywords = arm.plan(scene, start, goal, **kw)
    by_options = arm.plan(scene, start, goal, options=PlanOptions(**kw))
    np.testing.assert_array_equal(by_options.path, by_keywords.path)
    assert (by_options.iterations, by_options.nodes) == (by_keywords.iterations, by_keywords.nodes)
    assert by_options.resolution == by_keywords.resolution == 0.003
    # Keywords given beside options= replace its fields.
    mixed = arm.plan(scene, start, goal, options=PlanOptions(**kw | {"seed": 0}), seed=4)
    np.testing.assert_array_equal(mixed.path, by_keywords.path)
    raw = arm._plan_path(scene, start, goal, options=PlanOptions(**kw))
    assert raw.options == PlanOptions(**kw)
    np.testing.assert_array_equal(raw.path, by_keywords.path)


def test_checking_with_options_is_checking_with_the_same_keywords(arm):
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    kw = dict(resolution=2e-3, method="numeric", seeds=3, gravity=[0.0, 0.0, -5.0])
    a = arm.check_task(scene, "bolt2", **kw)
    b = arm.check_task(scene, "bolt2", options=TaskOptions(**kw))
    assert [c.label for c in a.candidates] == [c.label for c in b.candidates]
    for x, y in zip(a.candidates, b.candidates, strict=True):
        np.testing.assert_array_equal(x.q, y.q)
        np.testing.assert_array_equal(x.efforts, y.efforts)
    many = arm.check_tasks(scene, options=TaskOptions(**kw))
    assert [r.feasible for r in many] == [
        arm.check_task(scene, n, **kw).feasible for n in scene.nuts
    ]


def test_the_planned_answers_are_the_plans(problem):
    arm, scene, start, goal = problem
    raw = arm._plan_path(scene, start, goal, seed=2)
    assert isinstance(raw, nutarm._core.Planned)
    np.testing.assert_array_equal(raw.path[0], start)
    np.testing.assert_array_equal(raw.path[-1], goal)
    assert raw.bound.shape == (arm.dof,) and np.all(raw.bound > 0)
    assert raw.iterations >= 1 and raw.nodes >= 2
    assert raw.search_seconds >= 0 and raw.shortcut_seconds >= 0
    assert "waypoints" in repr(raw)
    with pytest.raises(AttributeError):
        raw.iterations = 0


def test_a_task_plan_crosses_as_segments_and_its_task():
    robot = nutarm.nut_arm(
        efforts=[60.0, 60.0, 80.0, 30.0],
        velocities=[1.0, 1.0, 0.5, 2.0],
        accelerations=[2.0, 2.0, 1.0, 4.0],
    )
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    raw = robot._plan_task(scene, "bolt2", [0.0] * 4, seed=1)
    segs = raw.segments
    assert [s.name for s in segs] == ["free", "approach", "dwell", "retract"]
    assert segs[0].start == 0 and segs[-1].stop == len(raw.path) - 1
    assert all(a.stop == b.start for a, b in zip(segs, segs[1:], strict=False))
    assert all(s.step is None for s in segs)
    assert raw.task.nut == "bolt2" and raw.task.feasible
    np.testing.assert_array_equal(raw.path[segs[2].start], raw.task.q)
    assert raw.wrench.shape == (6,)
    plan = robot.plan_task(scene, "bolt2", np.zeros(4), seed=1, options=PlanOptions(seed=9))
    np.testing.assert_array_equal(plan.path, raw.path)


def test_a_star_order_crosses_as_the_cores_bolt_circle():
    from nutarm.job import BoltCircle, star_order

    nuts = nutarm.Scene.load(SCENES / "flange_job.toml").nuts
    order, circle = star_order(nuts)
    assert isinstance(circle, BoltCircle) and sorted(order) == list(range(len(nuts)))
    # Independently: the nuts' distances from the centre in the circle's plane are the
    # radius (to the fit's RMS), and the numbering is the angles sorted.
    p = np.array([n.position for n in nuts]) - circle.center
    inplane = p - np.outer(p @ circle.normal, circle.normal)
    r = np.linalg.norm(inplane, axis=1)
    assert np.sqrt(np.mean((r - circle.radius) ** 2)) <= circle.rms + 1e-12
    assert circle.numbering() == list(np.argsort(circle.angles, kind="stable"))
    assert abs(np.linalg.norm(circle.normal) - 1.0) < 1e-12
    with pytest.raises(AttributeError):
        circle.radius = 1.0
    assert "BoltCircle(8 nuts" in repr(circle)


@pytest.mark.parametrize(
    "o",
    [
        PlanOptions(seed=3, dynamic_domain=2.0),
        TaskOptions(tool_axis=[0, 0, 1], stiffness=True, gravity=3.7),
        CollisionOptions(check_base=True),
        IkOptions(restarts=2, tool_axis=[0, 0, 1], all_solutions=True),
        GradientOptions(gradient_stop="error", rate=0.5),
    ],
    ids=repr,
)
def test_options_pickle_and_copy(o):
    """A sweep ships its options to other processes (dask): pickle keeps them whole."""
    import copy
    import pickle

    assert pickle.loads(pickle.dumps(o)) == o
    assert copy.deepcopy(o) == o and copy.copy(o) == o


def test_a_plan_keeps_the_options_it_was_planned_with(problem):
    arm, scene, start, goal = problem
    plan = arm.plan(scene, start, goal, options=PlanOptions(step=1.0), seed=3)
    assert plan.options == PlanOptions(step=1.0, seed=3)
    again = arm.plan(scene, start, goal, options=plan.options)
    np.testing.assert_array_equal(again.path, plan.path)
