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


def test_package_is_typed():
    assert Path(nutarm.__file__).with_name("py.typed").exists()
