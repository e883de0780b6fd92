"""Every command's --help states each numeric argument's units and its default: the test
walks the parser's actions, so a new option without them fails here."""

from __future__ import annotations

import argparse
import re

import pytest

from nutarm.cli import build_parser

UNIT = re.compile(
    r"(\bdeg\b|\brad\b|degrees|radians|\bm\b|\bs\b|\bHz\b|N·m|\bN\b|m/s|rad/s|\bkg\b|unitless)"
)
"""A unit as the help texts write one, or 'unitless' for counts, seeds and factors."""


def subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def numeric(action: argparse.Action) -> bool:
    return (
        action.type is not None
        and action.type not in (str,)
        and action.nargs != 0
        and (getattr(action.type, "__name__", "") in ("float", "int", "positive_int"))
    )


CASES = [
    (name, action) for name, p in subcommands().items() for action in p._actions if numeric(action)
]


def test_the_walk_sees_the_numeric_arguments():
    names = {(n, a.dest) for n, a in CASES}
    assert {("fk", "q"), ("statics", "g"), ("plan", "accelerations"), ("size", "safety")} <= names


@pytest.mark.parametrize("name,action", CASES, ids=[f"{n}:{a.dest}" for n, a in CASES])
def test_numeric_arguments_state_units_and_defaults(name, action):
    text = action.help or ""
    assert UNIT.search(text), f"nutarm {name} {action.dest}: no unit in {text!r}"
    if action.option_strings and not action.required:
        assert "default" in text, (
            f"nutarm {name} {action.option_strings[0]}: no default in {text!r}"
        )
        if action.default is not None:
            shown = (
                f"{action.default:g}" if isinstance(action.default, float) else str(action.default)
            )
            assert shown in text, (
                f"nutarm {name} {action.option_strings[0]}: default {shown} not shown"
            )


def test_positional_q_names_degrees_and_the_slider():
    q = next(a for a in subcommands()["fk"]._actions if a.dest == "q")
    assert "deg" in q.help and "m for the slider" in q.help
