"""The core's layers point one way: the `crate::` paths of every top-level module of
crates/nutarm-core/src (test code aside) name only modules listed before it in the
layer list at the top of lib.rs, and the graph they make has no cycle.

The parser is tested on hand-written sources too, so that a graph found empty by a
broken parser cannot pass for a clean one.
"""

import re
from graphlib import CycleError, TopologicalSorter
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "crates" / "nutarm-core" / "src"

LAYER = re.compile(r"^//! +\d+\. `(\w+)`", re.MULTILINE)
DECLARED = re.compile(r"^(?:pub(?:\(crate\))? )?mod (\w+);", re.MULTILINE)
TEST_ITEM = re.compile(r"#\[cfg\(test\)\]")
TEST_FILE = re.compile(r"#\[cfg\(test\)\]\s*(?:pub(?:\(\w+\))? )?mod (\w+)\s*;")
CRATE_PATH = re.compile(r"\bcrate::(\{|\w+)")


def strip_comments(src: str) -> str:
    """The source without `//` comments (doc comments and doctests included)."""
    return re.sub(r"//[^\n]*", "", src)


def strip_test_items(src: str) -> str:
    """The source without the items under `#[cfg(test)]`: up to the `;` that ends a
    declaration or through the braces of a block, whichever comes first."""
    out, i = [], 0
    while (m := TEST_ITEM.search(src, i)) is not None:
        out.append(src[i : m.start()])
        j = m.end()
        while src[j] not in ";{":
            j += 1
        if src[j] == "{":
            depth = 0
            while True:
                depth += {"{": 1, "}": -1}.get(src[j], 0)
                j += 1
                if depth == 0:
                    break
        else:
            j += 1
        i = j
    out.append(src[i:])
    return "".join(out)


def crate_roots(src: str) -> set[str]:
    """The first segment of every `crate::` path, `crate::{a::x, b}` giving a and b."""
    roots = set()
    for m in CRATE_PATH.finditer(src):
        if m.group(1) != "{":
            roots.add(m.group(1))
            continue
        depth, j, start = 1, m.end(), m.end()
        items = []
        while depth:
            c = src[j]
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
            if depth == 1 and c == "," or depth == 0:
                items.append(src[start:j])
                start = j + 1
            j += 1
        roots.update(re.match(r"\s*(\w*)", it).group(1) for it in items if it.strip())
    return roots


def files_of_test_modules(path: Path, src: str) -> set[Path]:
    """Files of test modules declared in `path` (`#[cfg(test)] mod tests;`)."""
    here = path.parent if path.name in ("mod.rs", "lib.rs") else path.with_suffix("")
    found = set()
    for name in TEST_FILE.findall(src):
        found |= {here / f"{name}.rs", here / name / "mod.rs"}
    return found


def top_module(path: Path) -> str:
    first = path.relative_to(SRC).parts[0]
    return first.removesuffix(".rs")


def root_names() -> dict[str, str]:
    """Names lib.rs re-exports at the crate root (`crate::Model`) -> their module."""
    lib = (SRC / "lib.rs").read_text()
    names = {}
    for module, items in re.findall(r"^pub use (\w+)::\{([^}]*)\};", lib, re.MULTILINE):
        names.update({n.strip(): module for n in items.split(",") if n.strip()})
    for module, item in re.findall(r"^pub use (\w+)::(\w+);", lib, re.MULTILINE):
        names[item] = module
    return names


def layer_graph() -> dict[str, set[str]]:
    """Top-level module -> the top-level modules its non-test code names (a name
    re-exported at the root counts as its module's)."""
    names = root_names()
    files = sorted(p for p in SRC.rglob("*.rs") if p.name != "lib.rs")
    skipped: set[Path] = set()
    for p in files:
        skipped |= files_of_test_modules(p, p.read_text())
    graph: dict[str, set[str]] = {}
    for p in files:
        top = top_module(p)
        deps = graph.setdefault(top, set())
        if p in skipped or any(parent in skipped for parent in p.parents):
            continue
        src = strip_test_items(strip_comments(p.read_text()))
        deps |= {names.get(r, r) for r in crate_roots(src)} - {top}
    return graph


def layer_order() -> list[str]:
    return LAYER.findall((SRC / "lib.rs").read_text())


def test_the_parser_reads_paths_and_skips_tests():
    src = strip_comments(
        "use crate::lie::Se3; // crate::motion in a comment\n"
        "/// crate::scene in a doc comment\n"
        "use crate::{error::Result, model::{Model, Joint}};\n"
        "#[cfg(test)]\nmod tests { use crate::task::x; fn f() { let _ = {1}; } }\n"
        "#[cfg(test)]\nuse crate::build::nut_arm;\n"
        "fn g() -> crate::algo::Frame { crate::geometry::X }\n"
    )
    assert crate_roots(strip_test_items(src)) == {"lie", "error", "model", "algo", "geometry"}
    here = SRC / "algo" / "collision.rs"
    assert files_of_test_modules(here, "#[cfg(test)]\nmod tests;") == {
        SRC / "algo" / "collision" / "tests.rs",
        SRC / "algo" / "collision" / "tests" / "mod.rs",
    }


def test_lib_lists_every_top_level_module_once():
    order = layer_order()
    declared = DECLARED.findall((SRC / "lib.rs").read_text())
    assert len(order) == len(set(order)), order
    assert sorted(order) == sorted(declared)
    assert set(layer_graph()) == set(declared)


def test_the_graph_is_acyclic():
    graph = layer_graph()
    # The parser sees the floors it must see: a graph read as empty proves nothing.
    assert {"collision", "scene", "geometry", "model"} <= graph["task"]
    try:
        tuple(TopologicalSorter(graph).static_order())
    except CycleError as e:  # pragma: no cover - the failure message
        pytest.fail(f"the core's modules import each other in a ring: {e.args[1]}")


def test_every_module_uses_only_the_layers_below_it():
    order = layer_order()
    rank = {m: i for i, m in enumerate(order)}
    graph = layer_graph()
    unknown = {(m, d) for m, deps in graph.items() for d in deps if d not in rank}
    assert not unknown, f"crate:: paths to no listed module: {unknown}"
    upward = {(m, d) for m, deps in graph.items() for d in deps if rank[d] >= rank[m]}
    assert not upward, f"uses of a layer at or above the user (lib.rs order {order}): {upward}"
