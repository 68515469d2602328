"""Tables of text for the terminal, laid out by Rich: the commands' summaries and comparisons.

A table is rendered to plain text (no colour, no box, the same bytes on a terminal and
in a pipe), so that a command's output can be read, diffed and tested. Rich is imported on first
use only.
"""

from __future__ import annotations

import io
from collections.abc import Collection, Sequence


def text_table(header: Sequence[str], rows: Sequence[Sequence[str]], right: Collection[int] = ()) -> str:
    """``header`` and ``rows`` as aligned columns, two spaces apart; the columns in ``right`` (their
    indices) are right-aligned, the others left-aligned."""
    from rich.cells import cell_len
    from rich.console import Console
    from rich.table import Table

    table = Table(box=None, show_edge=False, pad_edge=False, padding=(0, 2, 0, 0), header_style="")
    for i, name in enumerate(header):
        table.add_column(name, justify="right" if i in right else "left", no_wrap=True)
    for row in rows:
        table.add_row(*row)
    # As wide as the widest row: a console narrower than a row makes Rich squeeze the other
    # columns, down to nothing (a top option of long action names would hide its state).
    widths = [max(map(cell_len, column)) for column in zip(header, *rows)]
    width = max(10_000, sum(widths) + 2 * len(widths))
    out = io.StringIO()
    # cells are plain text: a state like ["bold"] or an action ":smile:" is not markup nor an emoji code
    Console(file=out, width=width, color_system=None, force_terminal=False, legacy_windows=False, markup=False,
            emoji=False, highlight=False).print(table)
    return "\n".join(line.rstrip() for line in out.getvalue().splitlines() if line.strip())
