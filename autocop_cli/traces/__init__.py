"""Execution traces: the row and header types, the fast writer and the streaming reader."""

from autocop_cli.traces.schema import State, TraceHeader, TraceRow
from autocop_cli.traces.mapping import TraceMapping, load_mapping
from autocop_cli.traces.reader import read_trace
from autocop_cli.traces.writer import TraceWriter

__all__ = ["State", "TraceHeader", "TraceMapping", "TraceRow", "TraceWriter", "load_mapping", "read_trace"]
