"""The shipped type stubs describe what the extension really has."""

import ast
from pathlib import Path

import pytest

import nutarm
from nutarm import _core

STUB = Path(nutarm.__file__).with_name("_core.pyi")


def stub_names() -> tuple[set[str], set[str]]:
    tree = ast.parse(STUB.read_text())
    module = {n.name for n in tree.body if isinstance(n, ast.ClassDef | ast.FunctionDef)}
    robot = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Robot")
    methods = {n.name for n in robot.body if isinstance(n, ast.FunctionDef)}
    return module, methods


def test_stub_matches_runtime():
    module, methods = stub_names()
    runtime_module = {n for n in dir(_core) if not n.startswith("_")}
    runtime_methods = {n for n in dir(_core.Robot) if not n.startswith("_")}
    assert module == runtime_module
    assert methods == runtime_methods


def stub_defaults(method: str) -> dict[str, object]:
    """The keyword defaults that `_core.pyi` gives Robot.`method` (or `Class.method`,
    or `_core.function` for a module-level one); for `nutarm.function`, a Python
    wrapper that repeats core defaults, those of its signature."""
    import inspect

    tree = ast.parse(STUB.read_text())
    owner, _, method = method.rpartition(".")
    if owner == "nutarm":
        params = inspect.signature(getattr(nutarm, method)).parameters.values()
        return {p.name: p.default for p in params if p.default is not p.empty}
    if owner == "_core":
        body = tree.body
    else:
        cls = owner or "Robot"
        body = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls).body
    f = next(n for n in body if isinstance(n, ast.FunctionDef) and n.name == method)
    args = f.args
    named = (
        list(zip(args.args[-len(args.defaults) :], args.defaults, strict=True))
        if args.defaults
        else []
    )
    named += [(a, d) for a, d in zip(args.kwonlyargs, args.kw_defaults, strict=True) if d]
    return {a.arg: ast.literal_eval(d) for a, d in named}


def test_stub_defaults_are_the_cores():
    """Each default is defined once, in the core's options; the stubs must agree."""
    for method, defaults in _core.option_defaults().items():
        stub = stub_defaults(method)
        for name, value in defaults.items():
            assert stub[name] == value and type(stub[name]) is type(value), (method, name)


def stub_class(name: str) -> ast.ClassDef:
    tree = ast.parse(STUB.read_text())
    return next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == name)


def signature_defaults(f: ast.FunctionDef) -> dict[str, object]:
    """The keyword-only defaults of a stub's function (`...` left out)."""
    named = zip(f.args.kwonlyargs, f.args.kw_defaults, strict=True)
    out = {a.arg: ast.literal_eval(d) for a, d in named if d is not None}
    return {k: v for k, v in out.items() if v is not Ellipsis}


OPTION_CLASSES = ("PlanOptions", "TaskOptions", "CollisionOptions", "IkOptions", "GradientOptions")


@pytest.mark.parametrize("name", OPTION_CLASSES)
def test_option_class_stubs_are_the_cores(name):
    """Each options class's stub lists every keyword its constructor takes, with the
    core's default: written in the stub, the default builds the default object, and
    where it is not None (None: "not given") it is the getter's value and type."""
    cls = getattr(_core, name)
    node = stub_class(name)
    init = next(n for n in node.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    stub = signature_defaults(init)
    with pytest.raises(TypeError) as e:
        cls(_not_a_keyword=1)
    assert set(stub) == set(e.value.known), name
    default = cls()
    for k, v in stub.items():
        assert cls(**{k: v}) == default, (name, k, v)
        if v is not None:
            got = getattr(default, k)
            assert got == v and type(got) is type(v), (name, k, got, v)
    props = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} - {"__init__"}
    assert props == {n for n in dir(cls) if not n.startswith("_")}, name


def test_planning_stub_defaults_are_the_cores():
    """Robot.plan, plan_task and plan_job's stubs restate the planner's defaults (for
    help() and type checkers): each is PlanOptions'; the rest are the Python face's."""
    import inspect

    from nutarm.job.plan import plan_job
    from nutarm.motion.plan import plan
    from nutarm.motion.task import plan_task

    robot = stub_class("Robot")
    with pytest.raises(TypeError) as e:
        nutarm.PlanOptions(_not_a_keyword=1)
    fields = set(e.value.known)
    for wrapper in (plan, plan_task, plan_job):
        f = next(
            n for n in robot.body if isinstance(n, ast.FunctionDef) and n.name == wrapper.__name__
        )
        stub = signature_defaults(f)
        face = inspect.signature(wrapper).parameters
        assert len(set(stub) & fields) >= 6, wrapper.__name__
        for k, v in stub.items():
            if k in fields:
                assert nutarm.PlanOptions(**{k: v}) == nutarm.PlanOptions(), (wrapper.__name__, k)
                assert getattr(nutarm.PlanOptions(), k) == v, (wrapper.__name__, k)
            else:
                assert face[k].default == v, (wrapper.__name__, k)


def test_an_unknown_or_ill_typed_option_is_a_type_error_naming_it(arm):
    scene = nutarm.Scene()
    scene.add_nut("n", [1.2, 0.0, 0.6], [1.0, 0.0, 0.0])
    unexpected = "\\(\\) got an unexpected keyword argument"
    with pytest.raises(TypeError, match=f"check_task{unexpected} 'seed'") as e:
        arm.check_task(scene, "n", seed=3)
    assert "resolution" in e.value.known and e.value.name == "seed"
    with pytest.raises(TypeError, match="keyword 'seeds' must be a whole number"):
        arm.check_task(scene, "n", seeds="eight")
    with pytest.raises(TypeError, match=f"_plan_path{unexpected} 'dwell'"):
        arm._plan_path(scene, [0.0] * arm.dof, [0.0] * arm.dof, dwell=1.0)
    # None is "not given": the core's default.
    assert (
        arm.check_task(scene, "n", gravity=None, tool_axis=None).feasible
        == arm.check_task(scene, "n").feasible
    )


def test_package_is_typed():
    assert Path(nutarm.__file__).with_name("py.typed").exists()
