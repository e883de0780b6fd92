"""MkDocs hook: `<!-- nutarm help FORMAT -->` in a page becomes the text `nutarm help
FORMAT` prints (nutarm.formats.text), so the format pages are the readers' own schema."""

from __future__ import annotations

import re

MARK = re.compile(r"^<!--\s*nutarm help (\w+)\s*-->$", re.MULTILINE)


def on_page_markdown(markdown, page, config, files):
    from nutarm import formats

    return MARK.sub(lambda m: formats.text(m.group(1)), markdown)
