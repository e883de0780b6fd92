"""A report as a list of blocks, written out as Markdown (PNGs beside it) and as one
self-contained HTML file (PNGs embedded as base64 data URIs, no external resource)."""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Text:
    text: str
    """A paragraph; `code` spans in backquotes are kept as code."""


@dataclass
class Table:
    headers: list[str]
    rows: list[list[str]]


@dataclass
class Figure:
    path: Path
    caption: str


@dataclass
class Pre:
    text: str


Block = Text | Table | Figure | Pre


@dataclass
class Section:
    title: str
    blocks: list[Block] = field(default_factory=list)

    def add(self, *blocks: Block) -> Section:
        self.blocks.extend(blocks)
        return self


def _md_cell(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def to_markdown(title: str, sections: list[Section]) -> str:
    out = [f"# {title}", ""]
    for section in sections:
        out += [f"## {section.title}", ""]
        for b in section.blocks:
            if isinstance(b, Text):
                out += [b.text, ""]
            elif isinstance(b, Pre):
                out += ["```", b.text, "```", ""]
            elif isinstance(b, Table):
                out.append("| " + " | ".join(_md_cell(h) for h in b.headers) + " |")
                out.append("|" + "---|" * len(b.headers))
                out += ["| " + " | ".join(_md_cell(c) for c in r) + " |" for r in b.rows]
                out.append("")
            elif isinstance(b, Figure):
                out += [f"![{b.caption}]({b.path.name})", "", f"*{b.caption}*", ""]
    return "\n".join(out)


def _inline(text: str) -> str:
    """HTML-escape a paragraph and turn `code` spans into <code>."""
    parts = html.escape(text).split("`")
    return "".join(f"<code>{p}</code>" if i % 2 else p for i, p in enumerate(parts))


STYLE = """
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em;
       line-height: 1.45; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 3px 6px; vertical-align: top; }
th { background: #eee; }
td { font-family: monospace; }
td.text { font-family: sans-serif; }
img { max-width: 100%; }
figure { margin: 1.5em 0; }
figcaption { font-style: italic; }
pre { background: #f4f4f4; padding: 0.6em; overflow-x: auto; }
.agrees { background: #e6f5e6; } .reproduced { background: #fff6d6; }
.unexplained { background: #fbe1e1; }
"""


STATUSES = ("agrees", "reproduced", "unexplained")
"""Cells that colour their table row (the seed-vs-nutarm verdicts)."""


def to_html(title: str, sections: list[Section]) -> str:
    out = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{html.escape(title)}</title><style>{STYLE}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
    ]
    for section in sections:
        out.append(f"<h2>{html.escape(section.title)}</h2>")
        for b in section.blocks:
            if isinstance(b, Text):
                out.append(f"<p>{_inline(b.text)}</p>")
            elif isinstance(b, Pre):
                out.append(f"<pre>{html.escape(b.text)}</pre>")
            elif isinstance(b, Table):
                out.append("<table><tr>" + "".join(f"<th>{_inline(h)}</th>" for h in b.headers))
                for r in b.rows:
                    status = next((c for c in r if c in STATUSES), "")
                    cls = f' class="{status}"' if status else ""
                    cells = "".join(
                        f'<td class="text">{_inline(c)}</td>'
                        if _is_prose(c)
                        else f"<td>{_inline(c)}</td>"
                        for c in r
                    )
                    out.append(f"<tr{cls}>{cells}</tr>")
                out.append("</table>")
            elif isinstance(b, Figure):
                data = base64.b64encode(b.path.read_bytes()).decode("ascii")
                out.append(
                    f'<figure><img alt="{html.escape(b.caption)}" '
                    f'src="data:image/png;base64,{data}"><figcaption>{html.escape(b.caption)}'
                    "</figcaption></figure>"
                )
    out.append("</body></html>")
    return "\n".join(out)


def _is_prose(cell: str) -> bool:
    return len(cell) > 40 and " " in cell and not cell.lstrip().startswith(("(", "[", "-", "0"))
