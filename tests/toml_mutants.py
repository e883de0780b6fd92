"""Mutations of TOML files for the readers' fuzz tests (model files and scene files):
random line edits (delete, duplicate, a value or key put in, truncate, stray bytes),
and structured edits of the parsed document (any value replaced by a value of any type,
or deleted), written back with every table inline so that any mix of types stays TOML."""

from __future__ import annotations

import tomllib

from hypothesis import strategies as st


def line_mutants(texts: list[str], values: list[str], keys: list[str]):
    """Texts from `texts` with one to four line edits; `keys` may hold table headers."""

    @st.composite
    def mutants(draw):
        lines = texts[draw(st.integers(0, len(texts) - 1))].splitlines()
        for _ in range(draw(st.integers(1, 4))):
            if not lines:
                break
            i = draw(st.integers(0, len(lines) - 1))
            op = draw(st.sampled_from(["delete", "duplicate", "value", "key", "truncate", "bytes"]))
            if op == "delete":
                del lines[i]
            elif op == "duplicate":
                lines.insert(i, lines[i])
            elif op == "value" and "=" in lines[i]:
                lines[i] = f"{lines[i].split('=', 1)[0]}= {draw(st.sampled_from(values))}"
            elif op == "key":
                key = draw(st.sampled_from(keys))
                alone = "[" in key or draw(st.booleans())
                lines.insert(i, key if alone else f"{key} = {draw(st.sampled_from(values))}")
            elif op == "truncate":
                lines[i] = lines[i][: draw(st.integers(0, max(len(lines[i]) - 1, 0)))]
                del lines[i + 1 :]
            else:
                lines[i] += draw(st.text(max_size=8))
        return "\n".join(lines)

    return mutants()


def any_value(scalars, keys: list[str]):
    """Scalars, lists and tables (keyed from `keys`) of them, a few leaves deep."""
    return st.recursive(
        scalars,
        lambda inner: st.one_of(
            st.lists(inner, max_size=7), st.dictionaries(st.sampled_from(keys), inner, max_size=3)
        ),
        max_leaves=8,
    )


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if v != v:
            return "nan"
        return ("inf" if v > 0 else "-inf") if abs(v) == float("inf") else repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + "}"


def structured_mutants(texts: list[str], values):
    """Documents parsed from `texts` with one to three values replaced (by `values`) or
    deleted, every table written inline."""

    @st.composite
    def mutants(draw):
        doc = tomllib.loads(texts[draw(st.integers(0, len(texts) - 1))])
        for _ in range(draw(st.integers(1, 3))):
            node, path = doc, []
            while isinstance(node, dict | list) and node and draw(st.booleans()):
                key = draw(
                    st.sampled_from(sorted(node) if isinstance(node, dict) else range(len(node)))
                )
                path.append((node, key))
                node = node[key]
            if not path:
                continue
            parent, key = path[-1]
            if isinstance(parent, dict) and draw(st.integers(0, 4)) == 0:
                del parent[key]
            else:
                parent[key] = draw(values)
        return "\n".join(f"{k} = {toml_value(v)}" for k, v in doc.items()) + "\n"

    return mutants()
