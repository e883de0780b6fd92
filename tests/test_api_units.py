"""The API reference gives units: every public function and method of the extension's
stubs (python/nutarm/_core.pyi) and of the Python modules the reference documents says,
in its docstring, the units of each numeric parameter (near the parameter's name) and of
a numeric result; a short allow-list names the unitless ones (seeds, counts, indices).

Read statically (ast), as mkdocstrings reads them for the site."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PY = ROOT / "python" / "nutarm"
FILES = [
    PY / "_core.pyi",
    *(PY / f for f in ("lie.py", "models.py", "placement.py")),
    *sorted((PY / "job").glob("*.py")),
    *(PY / "motion" / f for f in ("plan.py", "task.py", "timing.py", "trajectory.py", "sizing.py")),
    PY / "design" / "__init__.py",
    PY / "drawing" / "capability.py",
    *(PY / "viewer" / f for f in ("app.py", "job.py", "plan.py")),
]
"""The stubs and the modules docs/reference documents (and what they re-export)."""

NUMERIC = re.compile(r"\b(float|int|ArrayLike|FloatArray|NDArray)\b")
UNIT = re.compile(
    r"(\brad\b|\bdeg\b|°|\bm\b|\bmm\b|m/s|rad/s|\bs\b|\bHz\b|\bN\b|N·m|\bkg\b|kg·m²|\bJ\b"
    r"|\bPa\b|\bSI\b|unitless|\bmetres\b|\bradians\b|\bseconds\b|\bfraction|\bratio\b)"
)
NEAR = 160
"""How far (characters) after a parameter's name its units may be given."""

UNITLESS = {
    # counts, indices, seeds and sizes: whole numbers with no unit
    "seed", "seeds", "count", "n", "directions", "max_iterations", "yaws", "index",
    "dof", "link", "samples", "restarts", "iterations", "nodes", "workers", "port",
    "repeat", "pass_index", "step_index", "threads", "numbering", "worst_joint",
    "best_index", "task_checks", "candidates", "brute_force", "approach_checks", "base_yaws",
}  # fmt: skip
"""Parameters (and properties) that are counts, indices or seeds."""


def numeric(annotation: ast.expr | None) -> bool:
    """Whether the annotation holds numbers (bool arrays do not)."""
    if annotation is None:
        return False
    return bool(NUMERIC.search(ast.unparse(annotation).replace("NDArray[np.bool_]", "")))


def public(name: str) -> bool:
    return not name.startswith("_")


def functions(path: Path):
    """(qualified name, node) of every public function and method of public classes."""
    tree = ast.parse(path.read_text())
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and public(node.name):
            yield node.name, node
        elif isinstance(node, ast.ClassDef) and public(node.name):
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and public(item.name):
                    yield f"{node.name}.{item.name}", item


def given_units(doc: str, name: str) -> bool:
    for m in re.finditer(rf"\b{re.escape(name)}\b", doc):
        if UNIT.search(doc[m.end() : m.end() + NEAR]):
            return True
    return False


def problems(path: Path) -> list[str]:
    out = []
    for qual, node in functions(path):
        doc = ast.get_docstring(node) or ""
        args = node.args.posonlyargs + node.args.args + node.args.kwonlyargs
        for a in args:
            if a.arg in ("self", "cls") or a.arg in UNITLESS or not numeric(a.annotation):
                continue
            if not given_units(doc, a.arg):
                out.append(f"{path.name}: {qual}({a.arg}): no units near '{a.arg}'")
        short = qual.rsplit(".", 1)[-1]
        if numeric(node.returns) and short not in UNITLESS and not UNIT.search(doc):
            out.append(f"{path.name}: {qual} -> {ast.unparse(node.returns)}: no units")
    return out


@pytest.mark.parametrize("path", FILES, ids=[str(f.relative_to(PY)) for f in FILES])
def test_every_numeric_parameter_and_result_has_units(path):
    found = problems(path)
    assert not found, f"{len(found)} without units:\n" + "\n".join(found)


def test_the_check_catches_a_missing_unit(tmp_path):
    stub = tmp_path / "stub.pyi"
    stub.write_text(
        "class A:\n"
        "    def f(self, q: float, seed: int) -> float:\n"
        '        """Shape (n,) only."""\n'
        "    def g(self, q: float) -> float:\n"
        '        """``q`` in rad; the angle in rad."""\n'
    )
    assert problems(stub) == [
        "stub.pyi: A.f(q): no units near 'q'",
        "stub.pyi: A.f -> float: no units",
    ]
