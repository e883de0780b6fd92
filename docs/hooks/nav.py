"""MkDocs hook: the site's order without a `nav` list to keep up to date. Pages are found
by folder (mkdocs.yml has no `nav`); this puts the front pages first, then the folders in
reading order, and files any other page at the top of docs/ (a capability's walkthrough,
docs/<topic>.md) under Tutorials, where a reader looks for it."""

from __future__ import annotations

from mkdocs.structure.nav import (
    Navigation,
    Page,
    Section,
    _add_parent_links,
    _add_previous_and_next_links,
    _get_by_type,
)

FRONT = ["index.md", "getting-started.md"]
FOLDERS = ["tutorials", "how-to", "formats", "reference"]
BACK = ["conventions.md", "speed.md", "layout.md"]
READING_ORDER = [
    "kinematics", "task", "placement", "structure", "motion", "job", "sizing",
    "simulation", "motionbench", "viewer", "design", "report",
]  # fmt: skip
"""Tutorials by file stem, in the order a reader meets the capabilities; others after."""


def _reading_key(page: Page) -> tuple[int, str]:
    stem = page.file.src_uri.rsplit("/", 1)[-1].removesuffix(".md")
    rank = READING_ORDER.index(stem) if stem in READING_ORDER else len(READING_ORDER)
    return rank, stem


def _folder(section: Section) -> str:
    first = next(iter(_get_by_type(section.children, Page)), None)
    return first.file.src_uri.split("/")[0] if first else ""


def on_nav(nav: Navigation, config, files) -> Navigation:
    top = [i for i in nav.items if isinstance(i, Page)]
    sections = {_folder(s): s for s in nav.items if isinstance(s, Section)}
    tutorials = sections.get("tutorials")
    front = [p for name in FRONT for p in top if p.file.src_uri == name]
    back = [p for name in BACK for p in top if p.file.src_uri == name]
    others = [p for p in top if p not in front and p not in back]
    if tutorials is not None:
        tutorials.children = sorted([*tutorials.children, *others], key=_reading_key)
        others = []
    ordered = [sections[f] for f in FOLDERS if f in sections]
    ordered += [s for k, s in sections.items() if k not in FOLDERS]
    nav.items = [*front, *others, *ordered, *back]
    for item in nav.items:
        item.parent = None
    _add_parent_links(nav.items)
    nav.pages = _get_by_type(nav.items, Page)
    _add_previous_and_next_links(nav.pages)
    return nav
