"""``autocop report``: the results as pictures, in one self-contained HTML page.

From an evaluation (``autocop evaluate --json``) and, when given, the learning run (the
recorded trace of the atomic learner, the curve of ``learn --curve``), the adaptations and an
online timeline, the report draws (``report.figures``) the learning curves of both learners,
each metric of the two arms with its 95 % interval, decisions against return across decision
costs when the evaluation has a sweep, the online loop batch by batch, and which state got which
option. It writes a folder (``report.page``)::

    OUT/report.html        the page: every figure inline, no network needed, schema and provenance
    OUT/report.json        the plotted numbers (the same JSON the page embeds)
    OUT/<figure>.svg/.png  each figure as a file

The pipeline: ``model`` reads the files into plain data, ``figures`` draws it, ``page`` renders
and writes.
"""

from autocop_cli.report.model import default_inputs
from autocop_cli.report.page import REPORT_SCHEMA, ReportResult, build_report, default_report_dir

__all__ = ["REPORT_SCHEMA", "ReportResult", "build_report", "default_inputs", "default_report_dir"]
