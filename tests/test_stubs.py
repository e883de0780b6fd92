"""The shipped type stubs describe what the extension really has."""

import ast
from pathlib import Path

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
    """The keyword defaults that `_core.pyi` gives Robot.`method`."""
    tree = ast.parse(STUB.read_text())
    robot = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Robot")
    f = next(n for n in robot.body if isinstance(n, ast.FunctionDef) and n.name == method)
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


def test_package_is_typed():
    assert Path(nutarm.__file__).with_name("py.typed").exists()
