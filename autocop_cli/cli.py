"""The ``autocop`` command: a thin layer over the library.

Each command parses its options and calls one library function; heavy modules (numpy, the
simulators, jinja2, matplotlib) are imported inside the commands so that ``autocop --help``
stays fast. Errors caused by the input are printed as one line, ``error: ...``, with exit
status 1; so is any other failure (a last-resort handler: no traceback reaches the user unless
``--debug`` or ``AUTOCOP_DEBUG=1`` asks for it, see docs/untrusted-input.md). What a command
shows while it works (progress bars on a terminal, ``--quiet``) is ``terminal.Terminal``'s job.
"""

from __future__ import annotations

import copy
import functools
import math
import os
import re
import signal
import sys
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any, NamedTuple, Optional

import typer

from autocop_cli import interrupts
from autocop_cli.errors import DISK_REFUSED, AutocopError
from autocop_cli.terminal import Terminal, in_options

app = typer.Typer(
    name="autocop",
    help=(
        "Learn context-oriented adaptations from execution traces (Auto-COP): record a trace, "
        "mine the action sequences that reach the goal, learn which one is best in each state, "
        "and generate COP adaptations that a running system loads."
    ),
    no_args_is_help=True,
    add_completion=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


_debug = [os.environ.get("AUTOCOP_DEBUG", "") not in ("", "0")]


def _terminal(quiet: bool, *outputs: Optional[Path]) -> Terminal:
    """The command's terminal; its results go to stderr when one of its outputs is ``-``
    (standard output then carries that file, unmixed)."""
    return Terminal(quiet, results_on_stderr=any(o is not None and str(o) == "-" for o in outputs))


def _wrote(terminal: Terminal, *outputs: Optional[Path]) -> None:
    named = [str(o) for o in outputs if o is not None and str(o) != "-"]
    if named:
        listed = named[0] if len(named) == 1 else f"{', '.join(named[:-1])} and {named[-1]}"
        terminal.say(f"wrote {listed}")


_JSON_HELP = "Also write the command's result as JSON (schema autocop/result@1; - for standard output)."


def _json_option():
    return typer.Option(None, "--json", metavar="FILE", help=_JSON_HELP)


_NOT_PARAMETERS = {"json_out", "quiet", "traces"}  # where the result goes, how it is shown, the inputs (hashed)


def _piped_sha256(origin: dict) -> str | None:
    """The sha256 an output's provenance gives standard input (an input named ``<stdin>``)."""
    from autocop_cli.fileio import STDIN_NAME

    return next((entry["sha256"] for entry in origin.get("inputs", ()) if entry["file"] == STDIN_NAME), None)


def _write_result(
    ctx: typer.Context, json_out: Optional[Path], command: str, result: dict,
    reads: list[tuple[str, Optional[Path]]] | tuple = (), stdin_sha256: str | None = None,
) -> None:
    """``--json FILE``: the command's result as one JSON document, machine-readable (``-``: standard
    output, where the command's own lines then do not go). Its provenance names the files the
    command read (``reads``, as given to ``check_outputs``) with their sha256, standard input
    (a read ``-``) as ``<stdin>`` with ``stdin_sha256`` (the bytes the command read: it cannot be
    read again), and the options of the command line (paths as given; each file it wrote has its
    own provenance)."""
    if json_out is None:
        return
    from autocop_cli.fileio import atomic_write_text, dump_json, provenance, sha256_file
    from autocop_cli.fileio import STDIN, STDIN_NAME

    given = ctx.params
    parameters = {name: value for name, value in sorted(given.items())
                  if name not in _NOT_PARAMETERS and value is not None and value != ()}
    inputs: dict[str | Path, str] = {}
    for _, path in reads:
        if path is not None and str(path) == STDIN and stdin_sha256 is not None:
            inputs[STDIN_NAME] = stdin_sha256
        elif path is not None and str(path) != STDIN and Path(path).is_file():
            inputs.setdefault(path, sha256_file(path))
    origin = provenance(command, inputs, parameters, given.get("seed"))
    atomic_write_text(json_out, dump_json({"schema": "autocop/result@1", "command": command, "provenance": origin, **result}, json_out))


def main(held_interrupts: Optional[set[int]] = None) -> None:
    """Run the command ``sys.argv`` names. ``held_interrupts``: the signal mask to restore once
    the handler below is in place, when the entry point held Ctrl-C back while it started."""
    # Called by the entry point (which held Ctrl-C back), the process ends when this returns:
    # from the command's end on, a Ctrl-C waits (``ended``), and the process ends with the
    # command's status. Called in a program's own process, the signal mask is left as it is.
    ended = interrupts.hold if held_interrupts is not None else lambda: None
    try:
        _run_command(held_interrupts, ended)
    except KeyboardInterrupt:  # in the instant between the command's end and its handler's hold
        ended()
        _interrupted()


def _run_command(held_interrupts: Optional[set[int]], ended: Callable[[], object]) -> None:
    """``main``'s work: each way a command ends, as one line and its exit status. Each handler
    first calls ``ended``, so that a Ctrl-C does not cut its report short."""
    _named_classes.clear()
    shown = warnings.showwarning
    warnings.showwarning = functools.partial(_one_line_warning, shown)
    try:
        interrupts.release(held_interrupts)
        _app_for(sys.argv[1:])()
    except KeyboardInterrupt:
        _interrupted()
    except SystemExit as stop:
        ended()
        if _caused_by_interrupt(stop):  # typer turns Ctrl-C into a silent exit with status 130
            _interrupted()
        raise
    except BrokenPipeError:  # the reader of our output went away (| head): nothing to report
        ended()
        sys.stdout = open(os.devnull, "w")  # no second error while Python flushes at exit
        raise SystemExit(1) from None
    except Exception as exc:  # whatever it is, one line (the traceback only with --debug)
        ended()
        if _caused_by_interrupt(exc):  # CPython 3.11 wraps one raised in __set_name__ (RuntimeError)
            _interrupted()
        if _debug[0]:
            raise
        print(f"error: {_error_line(exc)}", file=sys.stderr)
        raise SystemExit(1) from None
    finally:
        warnings.showwarning = shown


_TERMINAL_CODES = re.compile(r"\x1b\[[0-9;]*m")


def _one_line_warning(pythons_own: Callable[..., None], message: Warning | str, category: type[Warning],
                      filename: str, lineno: int, file: Any = None, line: str | None = None) -> None:
    """A warning a library raises while a command runs (Gymnasium's environment checker, say),
    as autocop's own: one ``warning:`` line on stderr, without the library's source line and
    colour codes (``--debug``: Python's own, with where it was raised)."""
    if _debug[0]:
        pythons_own(message, category, filename, lineno, file, line)
        return
    text = " ".join(_TERMINAL_CODES.sub("", str(message)).split()).removeprefix("WARN: ")
    print(f"warning: {text}", file=sys.stderr if file is None else file, flush=True)


def _app_for(args: list[str]) -> typer.Typer:
    """The application with only the command ``args`` name: typer turns every registered
    command's signature into click parameters on each call (about a tenth of a short command's
    start-up), and only the invoked one is used. Its help, usage and errors are the same; without
    a command name (``--help``, ``--version``), with an unknown one (click suggests the near
    names) or when the shell asks for completions, the whole application."""
    name = next((arg for arg in args if not arg.startswith("-")), None)  # the root's options are flags
    invoked = [command for command in app.registered_commands if command.name == name]
    if not invoked or f"_{app.info.name.upper()}_COMPLETE" in os.environ:
        return app
    narrowed = copy.copy(app)
    narrowed.registered_commands = invoked
    return narrowed


def _interrupted() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C while ending is no traceback
    print("interrupted", file=sys.stderr)
    raise SystemExit(130) from None


def _caused_by_interrupt(exc: BaseException | None) -> bool:
    """Whether a ``KeyboardInterrupt`` is in the chain of exceptions that led to ``exc``."""
    while exc is not None:
        if isinstance(exc, KeyboardInterrupt):
            return True
        exc = exc.__cause__ or exc.__context__
    return False


def _error_line(exc: Exception) -> str:
    if isinstance(exc, AutocopError):  # autocop's own words, whose values are cut already
        return in_options(_one_line(str(exc), limit=1000, keep_end=True))
    if isinstance(exc, OSError) and exc.filename is not None:
        return f"{exc.filename}: {exc.strerror or type(exc).__name__}"
    if isinstance(exc, OSError) and exc.errno in DISK_REFUSED:  # a write no output helper saw
        return f"{exc.strerror}: a write the disk refused"
    if isinstance(exc, RecursionError):
        return "input nested too deeply"
    if isinstance(exc, MemoryError):
        return "out of memory"
    raised = f"{type(exc).__name__}: {_one_line(str(exc))}"
    where = _raised_outside(exc)
    if where is not None:  # the user's own code (an environment named by --sim) raised it
        return f"{raised} (raised at {where}); run again with --debug for the traceback"
    if _named_classes:  # a slip in the user's class (a list for a state, a 4-value step) ends up here too
        return (f"internal error ({raised}) while running {', '.join(_named_classes)}: check that it follows the environment "
                "protocol (docs/gymnasium.md, 'Your own environment'); run again with --debug for the traceback")
    # the last resort: a bug or an input nobody foresaw
    return f"internal error ({raised}); run again with --debug for the traceback"


def _raised_outside(exc: BaseException) -> Optional[str]:
    """``FILE:LINE in FUNCTION`` where ``exc`` was raised, when autocop's last call before it
    was into the module of a class the command line named (``--sim package.module:Class``),
    else None."""
    sims = sys.modules.get("autocop_cli.sims")
    user_files = {
        os.path.abspath(getattr(sys.modules.get(cls.__module__), "__file__", None) or "")
        for cls in (sims.IMPORTED.values() if sims is not None else ())
    }
    ours = os.path.dirname(os.path.abspath(__file__)) + os.sep
    called, tb = None, exc.__traceback__
    while tb is not None:
        file = os.path.abspath(tb.tb_frame.f_code.co_filename)
        if file.startswith(ours):
            called = None
        elif called is None:
            called = file
        last, tb = tb, tb.tb_next
    if called is None or called not in user_files:
        return None
    return f"{os.path.abspath(last.tb_frame.f_code.co_filename)}:{last.tb_lineno} in {last.tb_frame.f_code.co_name}"


def _one_line(message: str, limit: int = 300, keep_end: bool = False) -> str:
    """A message's first line, at most ``limit`` characters; ``keep_end``: cut in the middle,
    keeping the end of one of autocop's errors (what to do) however long its paths are."""
    first = message.strip().splitlines()[0] if message.strip() else ""
    if len(first) <= limit:
        return first
    if keep_end:
        return first[: limit // 2 - 2] + " ... " + first[-(limit - limit // 2 - 3):]
    return first[: limit - 3] + "..."


_named_classes: list[str] = []  # the classes this command runs, as its line names them (--sim package.module:Class)


def _import_named(value: Optional[str]) -> Optional[str]:
    """--sim may name a Python class (package.module:Class): the command line is the one place
    that may ask autocop to import code (a file never can). Imports it; its name, or None."""
    if value is None or ":" not in value or value.startswith("gymnasium:"):
        return None
    from autocop_cli.sims import import_class

    return import_class(value)


def _command_line_class(value: Optional[str]) -> Optional[str]:
    """--sim of a command that only needs the class's name (generate, report) and never runs it."""
    _import_named(value)
    return value


def _command_line_sim(value: Optional[str]) -> Optional[str]:
    """--sim of a command that runs the simulator: an internal error then points at the
    protocol of the class it names (`_error_line`)."""
    named = _import_named(value)
    if named is not None:
        _named_classes.append(named)
    return value


def _in_unit_interval(low_open: bool):
    """The callback of a learning parameter's flag: typer's ranges are closed and let NaN through;
    QParams' own check (a rate of 0 learns nothing) would exit 1, not as a usage error."""
    interval = "0<x<=1" if low_open else "0<=x<=1"

    def check(value: Optional[float]) -> Optional[float]:
        if value is None:
            return None
        above_low = 0.0 < value if low_open else 0.0 <= value
        if not (above_low and value <= 1.0):  # NaN fails both comparisons
            raise typer.BadParameter(f"{value} is not in the range {interval}.")
        return value

    return check


def _finite(value: Optional[float]) -> Optional[float]:
    """The callback of a number's flag: typer's ranges let NaN through (it fails every
    comparison) and infinity past a lower bound, which the library would refuse later, exit 1,
    not as a usage error."""
    if value is not None and not math.isfinite(value):
        raise typer.BadParameter(f"{value} is not a finite number.")
    return value


def _print_version(value: bool) -> None:
    if value:
        from autocop_cli import __version__

        typer.echo(f"autocop {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_print_version, is_eager=True, help="Print the version and exit."
    ),
    debug: bool = typer.Option(
        False, "--debug", help="Show the traceback of a failure instead of one error line (also: AUTOCOP_DEBUG=1)."
    ),
) -> None:
    """Learn context-oriented adaptations from execution traces (Auto-COP)."""
    _debug[0] = _debug[0] or debug


# ---- options shared by the commands that learn ------------------------------------------------
# Hyperparameters RL Zoo style: a flag wins over --hyperparams FILE, which wins over what the
# trace was recorded with (learn), which wins over the bundled catalog (sims/catalog.yaml).

class _Rates(NamedTuple):
    """The hyperparameter flags of a command that learns."""

    alpha: Any
    gamma: Any
    epsilon: Any
    epsilon_exploit: Any


def _rates(from_trace: bool) -> _Rates:
    """The flags as ``agent.hyperparams_for`` takes them: a value not given is the --hyperparams
    file's, else (``learn``) the one the trace was recorded with, else the catalog's."""
    first = "the --hyperparams file's, else " + ("the trace's (its options file says), else " if from_trace else "")

    def rate(flag: str, low_open: bool, what: str, fallback: str) -> Any:
        return typer.Option(None, flag, callback=_in_unit_interval(low_open=low_open),
                            help=f"{what} [default: {first}the catalog's for the simulator, else {fallback}].")

    return _Rates(
        rate("--alpha", True, "Learning rate in (0, 1]", "0.1"),
        rate("--gamma", False, "Discount factor in [0, 1]", "0.6"),
        rate("--epsilon", False, "Exploration while learning: the probability of a random choice", "0.2"),
        rate("--epsilon-exploit", False, "Exploration while exploiting, recorded for 'autocop run' and 'evaluate'",
             "0.001"),
    )


_RECORDING_RATES, _LEARNING_RATES = _rates(from_trace=False), _rates(from_trace=True)
_HYPERPARAMS = typer.Option(None, "--hyperparams", metavar="FILE.yaml", help="Hyperparameters and budgets keyed by simulator, e.g. 'gymnasium:Taxi-v4: {hyperparams: {gamma: 0.99}, budget: {learn: {episodes: 2000}}}' (the layout of the bundled sims/catalog.yaml).")
_GOAL = typer.Option(None, "--goal", metavar="EVENT=RULE", help="A goal event of a Gymnasium environment and its rule, e.g. 'goal=terminated and reward > 0' or 'pickup=action == pickup and next.passenger == 4' (repeat for several; replaces the catalog's goals; see docs/gymnasium.md).")


_SIM_OF_QTABLE = typer.Option(None, "--sim", metavar="SIM", callback=_command_line_sim, help="The simulator the adaptations were learned on [default: the one their Q-table names, with its parameters; another one is an error].")
_SIM_NAMED = typer.Option(None, "--sim", metavar="package.module:Class", callback=_command_line_class, help="Your own environment class, when the file was made with one: a file never makes autocop import code, so the class is accepted (and imported) only when the command line names it.")
_RUN_MAX_TICKS = typer.Option(None, "--max-ticks", min=1, help="Truncate every episode after this many ticks (episodic environments without a time limit) [default: the cap the Q-table was learned with, if any].")
_REGIME = typer.Option("final", "--regime", metavar="final|scheduled", help="After a learning run that changed parameters (online --change): final runs the parameters after the last change from the first tick, scheduled repeats the changes at their ticks.")


def _flags(alpha: float | None, gamma: float | None, epsilon: float | None, epsilon_exploit: float | None) -> dict:
    return {"alpha": alpha, "gamma": gamma, "epsilon": epsilon, "epsilon_exploit": epsilon_exploit}


def _goals(goal: list[str] | None) -> dict[str, str] | None:
    from autocop_cli.sims.rules import parse_goal

    return dict(parse_goal(text) for text in goal) if goal else None


# ---- commands ------------------------------------------------------------------------------
# One function per command, in pipeline order: record, mine, learn, generate, run, evaluate,
# online, report, demo. Each parses options and calls one library function.

QUIET_HELP = "Print nothing but warnings and errors: no progress, no summary."

# One vocabulary: -o/--out names what a command writes, --ticks counts primitive actions,
# --decisions decision points (an adaptation is one decision of several ticks). The spellings
# they replace (--output, --steps, demo's --workdir) still work, hidden, for one release
# (docs/commands/README.md).
_OLD_OUTPUT = typer.Option(None, "--output", hidden=True)
_OLD_STEPS = typer.Option(None, "--steps", min=1, hidden=True)


def _other_unit(flag: str, counted: str):
    """``flag`` (``--ticks``, ``--decisions``) on a command whose budget counts another unit:
    hidden, and when given, the usage error (exit 2) of what the command counts, where click
    would suggest a flag of another meaning (``Possible options: --max-ticks``)."""

    def refuse(ctx: typer.Context, value: Optional[str]) -> None:
        if value is not None:
            ctx.fail(f"{ctx.info_name} counts {counted}: give {_BUDGETS[ctx.info_name]}.")

    return typer.Option(None, flag, hidden=True, callback=refuse, expose_value=False)


_BUDGETS = {"record": "--ticks N or --episodes N", "online": "--ticks N",
            **dict.fromkeys(("learn", "run", "evaluate"), "--decisions N or --episodes N")}
_TICKS_NOT_COUNTED = _other_unit("--ticks", "decisions, not ticks (an option is one decision of several ticks)")
_DECISIONS_NOT_COUNTED = _other_unit("--decisions", "ticks, not decisions (each tick is one primitive action)")
_EPISODES_NOT_COUNTED = _other_unit("--episodes", "ticks, not episodes (it runs on across them, as the system does)")


def _renamed(value, old_value, name: str, old_name: str):
    """The value of a renamed flag, given under its new name or its old one (not both)."""
    if old_value is None:
        return value
    if value is not None:
        raise AutocopError(f"{old_name} is the old name of {name}: give one of them")
    return old_value


def _required(value, what: str, ctx: typer.Context):
    """``value``, or the usage error of a missing option (exit 2, as click's own), for an option
    that is required under either of its names (``-o/--out`` or the old ``--output``)."""
    if value is None:
        ctx.fail(f"Missing option {what}.")
    return value


def _one_budget(ctx: typer.Context, count, episodes, flag: str, *, required: bool = False) -> None:
    """The usage error (exit 2, as click's own) of a budget given twice (``flag`` and
    ``--episodes``) or, for a command with no default budget (``required``), not given."""
    if count is not None and episodes is not None:
        ctx.fail(f"give one budget, {flag} N or --episodes N, not both.")
    if required and count is None and episodes is None:
        ctx.fail(f"Missing option '{flag}' or '--episodes': "
                 f"give one budget, {flag} N or --episodes N.")


@app.command("record")
def record_command(
    ctx: typer.Context,
    sim: str = typer.Option(..., "--sim", metavar="SIM", callback=_command_line_sim, help="The simulator: driving, warehouse, gymnasium:ID (discrete spaces, e.g. gymnasium:Taxi-v4) or package.module:Class."),
    ticks: Optional[int] = typer.Option(None, "--ticks", min=1, help="Record this many ticks (decisions of the atomic agent) [default: the catalog's budget for the simulator]."),
    steps: Optional[int] = _OLD_STEPS,
    decisions_not_counted: Optional[str] = _DECISIONS_NOT_COUNTED,
    episodes: Optional[int] = typer.Option(None, "--episodes", min=1, help="Record this many episodes (episodic simulators only) [default: the catalog's budget]."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the simulator and the agent: the same seed gives the same trace, byte for byte."),
    output: Optional[Path] = typer.Option(None, "-o", "--out", metavar="FILE", help="The trace to write: .jsonl or .csv (- for standard output, JSONL) (required)."),
    old_output: Optional[Path] = _OLD_OUTPUT,
    config: Optional[Path] = typer.Option(
        None, "--config", metavar="YAML",
        help="A YAML file of simulator parameters overriding the defaults, e.g. one holding "
        "'speed_limit: 80' or 'packages: [[2, 3], [0, 4]]'.",
    ),
    qtable_out: Optional[Path] = typer.Option(None, "--qtable-out", metavar="FILE", help="Also write the learned atomic Q-table (JSON), the baseline of 'autocop evaluate'."),
    max_ticks: Optional[int] = typer.Option(None, "--max-ticks", min=1, help="Truncate every episode after this many ticks (for environments without a time limit)."),
    alpha: Optional[float] = _RECORDING_RATES.alpha,
    gamma: Optional[float] = _RECORDING_RATES.gamma,
    epsilon: Optional[float] = _RECORDING_RATES.epsilon,
    epsilon_exploit: Optional[float] = _RECORDING_RATES.epsilon_exploit,
    hyperparams: Optional[Path] = _HYPERPARAMS,
    goal: Optional[list[str]] = _GOAL,
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Record a trace: train the atomic Q-learning agent in a simulator and log every tick.

    The agent explores with epsilon throughout: the trace is its training run. The
    hyperparameters are the catalog's for the simulator (driving, warehouse: alpha 0.1, gamma
    0.6, epsilon 0.2; Gymnasium's toy-text environments: gamma 0.99, epsilon 0.1) unless flags
    or --hyperparams say otherwise, and so is the budget when neither --ticks nor --episodes is
    given. The trace's first line names the simulator, its parameters (goals included), its goal
    states and the hyperparameters, so later commands need no flags. Prints a summary of the
    simulator's metrics, and a warning when the states do not determine the rewards. Nothing is
    written if the run fails or is interrupted.
    """
    from autocop_cli.agent import hyperparams_for
    from autocop_cli.fileio import check_outputs
    from autocop_cli.record import record

    steps = _renamed(ticks, steps, "--ticks", "--steps")
    _one_budget(ctx, steps, episodes, "--ticks")
    given = _renamed(output, old_output, "-o/--out", "--output")
    output = _required(given, "'-o' / '--out' (the trace to write)", ctx)
    reads = [("--config", config), ("--hyperparams", hyperparams)]
    check_outputs([("-o/--out", output), ("--qtable-out", qtable_out), ("--json", json_out)], reads=reads)
    params = hyperparams_for(sim, user_file=hyperparams, **_flags(alpha, gamma, epsilon, epsilon_exploit))
    terminal = _terminal(quiet, output, qtable_out, json_out)
    total, unit = (steps, "ticks") if steps is not None else (episodes, "episodes")
    with terminal.progress("recording", total, unit) as update:
        summary = record(
            sim, output, steps=steps, episodes=episodes, seed=seed, config=config,
            qtable_out=qtable_out, max_ticks=max_ticks,
            progress=None if update is None else lambda ticks, ended: update(ticks if steps is not None else ended),
            params=params, hyperparams_file=hyperparams, goals=_goals(goal), on_problem=terminal.warn,
        )
    for line in summary.lines():
        terminal.say(line)
    for message in summary.warnings:
        terminal.warn(message)
    _write_result(ctx, json_out, "record", {
        "sim": summary.sim, "trace": str(output), "qtable": None if qtable_out is None else str(qtable_out),
        "ticks": summary.ticks, "episodes": summary.episodes, "metrics": summary.metrics,
        "warnings": list(summary.warnings),
    }, reads)


@app.command("mine")
def mine_command(
    ctx: typer.Context,
    traces: list[str] = typer.Argument(..., metavar="TRACE...", help=(
        "The traces: .jsonl or .csv files written by 'autocop record' (or any delimited or JSON-lines log "
        "with --mapping), folders of them, glob patterns such as 'fleet/*.jsonl', or - for standard "
        "input (JSONL or CSV, plain or gzip, told by its first bytes). Each file is a stream of "
        "its own; their options are merged.")),
    output: Optional[Path] = typer.Option(None, "-o", "--out", metavar="FILE", help="Where to write the mined options (- for standard output) [default: options.yaml]."),
    old_output: Optional[Path] = _OLD_OUTPUT,
    sim: Optional[str] = typer.Option(None, "--sim", metavar="SIM", callback=_command_line_sim, help="Take the goal (goal states and goal events) from this simulator, e.g. driving, warehouse, gymnasium:Taxi-v4. Default: the trace's header."),
    goal_state: Optional[list[str]] = typer.Option(None, "--goal-state", metavar="V1,V2,...", help="A goal state as comma-separated values, e.g. 60,0,4 (repeat for several). Overrides the trace header and --sim's goal states."),
    max_len: int = typer.Option(10, "--max-len", min=1, help="Longest option, in actions: a sequence that does not reach the goal within it is not an option."),
    min_len: int = typer.Option(2, "--min-len", min=1, help="Shortest option kept (a 1-action option is just an atomic action)."),
    min_count: int = typer.Option(1, "--min-count", min=1, help="Keep an option only if it occurs at least this many times from its state."),
    batch_size: int = typer.Option(500, "--batch-size", min=1, help="Rows read per batch (the result does not depend on it)."),
    mapping: Optional[Path] = typer.Option(None, "--mapping", metavar="MAP.yaml", help="A mapping YAML naming the state, action, next-state and reward columns of a foreign log (the keys of a JSON-lines log's objects); without next-state columns, a row's next state is the state of the row after it."),
    gamma: Optional[float] = typer.Option(None, "--gamma", min=0.0, max=1.0, callback=_finite, help="Discount of the options' mean returns [default: the one the trace was recorded with, else 0.6]."),
    workers: Optional[int] = typer.Option(None, "--workers", min=1, help="Mine the files on a local Dask cluster of this many worker processes (pip install 'autocop[dask]'); the result is the same bytes as serially."),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", metavar="tcp://HOST:PORT", help="Mine the files on an existing Dask cluster (its workers must see the files at the same paths)."),
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Mine candidate options: the action sequences that lead from each state to the goal.

    Prints "N options in M states" and the most frequent option of the busiest states; writes
    options.yaml (nothing is written if a trace is rejected). Gaps in a trace (a state that
    is not the previous row's next state) are reported as warnings.
    """
    from autocop_cli.fileio import check_outputs
    from autocop_cli.mining import (
        MineParams, check_stdin_here, expand_traces, mine_traces, parse_state, summary,
    )
    from autocop_cli.parallel import engine

    output = _renamed(output, old_output, "-o/--out", "--output") or Path("options.yaml")
    trace_files = expand_traces(traces, mapping is not None)
    # (before a cluster starts)
    check_stdin_here(trace_files, in_process=workers is None and scheduler is None)
    if min_len > max_len:
        raise AutocopError(f"--min-len {min_len} is above --max-len {max_len}: an option has from --min-len "
                           "to --max-len actions")
    reads = [*(("the trace", path) for path in trace_files), ("--mapping", mapping)]
    check_outputs([("-o/--out", output), ("--json", json_out)], reads=reads)
    terminal = _terminal(quiet, output, json_out)
    gaps: list[str] = []
    with engine(workers, scheduler) as runner:
        _announce(runner, terminal)
        # in this process the bar counts rows (the whole estimated from the files' sizes); on Dask,
        # tasks (files, and the spans of the large ones)
        serial = runner.in_process
        total = (sum(_rows_in(f) or 0 for f in trace_files) or None) if serial else None
        with terminal.progress("mining", total, "rows" if serial else "tasks") as update:
            option_set = mine_traces(
                traces,
                output,
                params=MineParams(max_len=max_len, min_len=min_len, min_count=min_count),
                sim=sim,
                goal_states=[parse_state(text) for text in goal_state or []],
                batch_size=batch_size,
                mapping=mapping,
                on_warning=gaps.append,
                gamma=gamma,
                engine=runner,
                on_done=None if serial else update,
                on_rows=update if serial else None,
                on_problem=terminal.warn,
            )
    for message in gaps[:5]:
        terminal.warn(message)
    if len(gaps) > 5:
        terminal.warn(f"{len(gaps) - 5} more gap warnings")
    terminal.say(summary(option_set))
    _wrote(terminal, output)
    _write_result(ctx, json_out, "mine", {
        "options_file": str(output), "options": option_set.option_count, "states": len(option_set.states),
        "top": [{"state": list(s.state), "actions": list(s.options[0].actions), "count": s.options[0].count}
                for s in option_set.states if s.options],
    }, reads, stdin_sha256=_piped_sha256(option_set.provenance))


def _rows_in(trace: Path) -> int | None:
    """About how many rows a trace has, for the bar's time left: its size over the length of its
    first lines (None when it cannot be read, mining then reports the error; or is standard
    input or a pipe, which has no size and is read once)."""
    from autocop_cli.fileio import is_pipe

    if str(trace) == "-" or is_pipe(trace):
        return None
    try:
        size = trace.stat().st_size
        with open(trace, "rb") as handle:
            head = handle.read(1 << 20)
    except OSError:
        return None
    lines = head.count(b"\n")
    return max(1, round(size * lines / len(head))) if lines else None


def _saved_qtable(adaptations: Path) -> Path | None:
    """The Q-table ``run`` and ``evaluate`` will read from the folder of adaptations (None when
    there is none: the command then says so)."""
    from autocop_cli.runtime.control import find_qtable

    try:
        return find_qtable(adaptations)
    except AutocopError:
        return None


def _announce(runner: object, terminal: Terminal) -> None:
    """Say on stderr where the tasks of a distributed run go (nothing for a serial run, or with
    ``--quiet``)."""
    from autocop_cli.parallel import DaskEngine

    if isinstance(runner, DaskEngine):
        terminal.note(f"running on {runner.description}")
        if runner.dashboard:
            terminal.note(f"dashboard: {runner.dashboard}")


@app.command("learn")
def learn_command(
    ctx: typer.Context,
    options: Path = typer.Argument(Path("options.yaml"), metavar="OPTIONS_FILE", help="The mined options (written by autocop mine), or - for standard input (autocop mine t.jsonl -o - | autocop learn -)."),
    sim: Optional[str] = typer.Option(None, "--sim", metavar="SIM", callback=_command_line_sim, help="The simulator to learn against [default: the one the trace was recorded with, with its parameters]."),
    decisions: Optional[int] = typer.Option(None, "--decisions", min=1, help="Learn for this many decisions (an option is one decision of several ticks) [default: the catalog's budget for the simulator, else 8000 for a continuing task]."),
    steps: Optional[int] = _OLD_STEPS,
    ticks_not_counted: Optional[str] = _TICKS_NOT_COUNTED,
    episodes: Optional[int] = typer.Option(None, "--episodes", min=1, help="Learn for this many episodes (episodic simulators) [default: the catalog's budget, else 600]."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the simulator and the learner: the same seed gives the same files, byte for byte."),
    output: Optional[Path] = typer.Option(None, "-o", "--out", metavar="FILE", help="Where to write the adaptations (- for standard output) [default: adaptations.yaml]."),
    old_output: Optional[Path] = _OLD_OUTPUT,
    qtable_out: Optional[Path] = typer.Option(None, "--qtable-out", metavar="FILE", help="Where to write the learned Q-table (atomic and option values) [default: qtable.json beside the adaptations]."),
    config: Optional[Path] = typer.Option(
        None, "--config", metavar="YAML",
        help="A YAML file of simulator parameters overriding the recorded ones, e.g. one "
        "holding 'speed_limit: 80'.",
    ),
    decision_cost: Optional[float] = typer.Option(None, "--decision-cost", min=0.0, callback=_finite, metavar="ETA", help="What each decision costs, in reward units: an atomic action pays it every tick, an option once [default: the simulator's, docs/decision-cost.md; 0 for others]."),
    select: str = typer.Option("best-value", "--select", metavar="best-value|tolerance|best-option", help="best-value: a state gets an adaptation when its best option has the highest value of the state; tolerance: within --tolerance of its best atomic action; best-option: the best option of every state that has one (the authors' prototype)."),
    tolerance: Optional[float] = typer.Option(None, "--tolerance", min=0.0, callback=_finite, help="The selection margin, as a fraction of the table's largest |atomic Q|: how far below the best atomic value an option may be with --select tolerance, and below which an option's next action stops it while learning and in the gate (docs/interruption.md) [default: the catalog's for the simulator, else 0.05]."),
    gate_rollouts: int = typer.Option(30, "--gate-rollouts", min=0, help="Rollouts per arm of the no-regression gate: each selected option against the atomic policy from its state, on the same seeds (0: no gate)."),
    intra_option: Optional[bool] = typer.Option(None, "--intra-option/--no-intra-option", help="Update (or not) the one-step values of the primitive actions run inside an option [default: the catalog's for the simulator, else update]."),
    match_options: Optional[bool] = typer.Option(None, "--match-options/--no-match-options", help="Update an option also when the actions taken spell it, or only when it is chosen (right for a stochastic environment, where what spelled it chose each action seeing the state) [default: the catalog's, else also]."),
    option_init: Optional[str] = typer.Option(None, "--option-init", metavar="mean-return|zero", help="Start option values from their discounted return in the trace, or from 0 (in a stochastic environment the trace's returns are those of the runs that reached the goal) [default: the catalog's, else mean-return]."),
    max_ticks: Optional[int] = typer.Option(None, "--max-ticks", min=1, help="Truncate every episode after this many ticks (episodic environments without a time limit)."),
    in_force: Optional[Path] = typer.Option(None, "--in-force", metavar="ADAPTATIONS_FILE", help="Adaptations in force when the trace was logged: options that contain their context names run their actions."),
    start_from: Optional[Path] = typer.Option(None, "--start-from", metavar="QTABLE", help="Start from the values of this Q-table, e.g. the atomic one written by 'autocop record --qtable-out' (rarely visited states then keep what the recording agent learned)."),
    no_interrupt: bool = typer.Option(False, "--no-interrupt", help="Run the options open-loop while learning (to their end, even where the world leaves their path), as before interruption."),
    alpha: Optional[float] = _LEARNING_RATES.alpha,
    gamma: Optional[float] = _LEARNING_RATES.gamma,
    epsilon: Optional[float] = _LEARNING_RATES.epsilon,
    epsilon_exploit: Optional[float] = _LEARNING_RATES.epsilon_exploit,
    hyperparams: Optional[Path] = _HYPERPARAMS,
    curve: Optional[Path] = typer.Option(None, "--curve", metavar="FILE", help="Also write the learning curve (return per 1000 ticks, or per episode) as JSON, for 'autocop report --learning'."),
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Learn which mined option to keep in each state, and write the adaptations.

    SMDP Q-learning against the simulator, with the hyperparameters the trace was recorded with
    (flags and --hyperparams override them), over each state's atomic actions plus the options
    mined from it; an option runs one tick at a time and stops where the state is not the one
    its path expects (as the generated code does).
    Learning maximizes the return minus --decision-cost per decision. A state gets an adaptation
    when its best option has the highest value of the state; then the gate runs each winner
    against the atomic policy from its state and rejects the ones that do worse (printed, and
    listed in adaptations.yaml). Prints the winners beside the paper's view; writes
    adaptations.yaml and the Q-table.
    """
    from autocop_cli.fileio import check_outputs
    from autocop_cli.learning import LearnParams, learn_file, summary

    steps = _renamed(decisions, steps, "--decisions", "--steps")
    _one_budget(ctx, steps, episodes, "--decisions")
    output = _renamed(output, old_output, "-o/--out", "--output") or Path("adaptations.yaml")
    qtable_name = qtable_out if qtable_out is not None else output.with_name("qtable.json")
    qtable_flag = "--qtable-out" if qtable_out is not None else "--qtable-out (by default qtable.json beside -o/--out)"
    reads = [("OPTIONS_FILE", options), ("--in-force", in_force), ("--start-from", start_from),
             ("--config", config), ("--hyperparams", hyperparams)]
    check_outputs([("-o/--out", output), (qtable_flag, qtable_name), ("--curve", curve), ("--json", json_out)], reads=reads)
    if select not in ("best-value", "tolerance", "best-option"):
        raise AutocopError(f"--select: expected best-value, tolerance or best-option, got {select!r}")
    if gate_rollouts == 1:
        raise AutocopError("--gate-rollouts: expected 0 (no gate) or at least 2 (an interval needs two runs)")
    if option_init not in (None, "mean-return", "zero"):
        raise AutocopError(f"--option-init: expected mean-return or zero, got {option_init!r}")
    params = LearnParams(
        decisions=steps, episodes=episodes, seed=seed, tolerance=tolerance, select=select,
        intra_option=intra_option, match_options=match_options,
        option_init=None if option_init is None else option_init.replace("-", "_"), max_ticks=max_ticks,
        decision_cost=decision_cost, gate_rollouts=gate_rollouts, interrupt=not no_interrupt,
        **_flags(alpha, gamma, epsilon, epsilon_exploit),
    )
    terminal = _terminal(quiet, output, qtable_out, json_out)
    unit = "episodes" if episodes else "decisions" if steps else ""  # no budget given: the simulator's, either
    with terminal.stages(("learning", steps or episodes, unit), ("checking adaptations", None, "adaptations")) as (update, gate):
        result = learn_file(
            options, output, sim=sim, config=config, params=params, qtable_out=qtable_out,
            in_force=in_force, start_from=start_from, curve_out=curve,
            progress=update, gate_progress=gate, hyperparams_file=hyperparams, on_warning=terminal.warn,
        )
    terminal.say(summary(result, result.qtable.sim["sim"]))
    _wrote(terminal, output, qtable_name, curve)
    _write_result(ctx, json_out, "learn", {
        "adaptations_file": str(output), "qtable": str(qtable_name), "decisions": result.decisions,
        "ticks": result.ticks, "episodes": result.episodes, "options_executed": result.options_executed,
        "decision_cost": result.decision_cost,
        "adaptations": [{"context": a.context, "state": list(a.state), "actions": list(a.actions), "q": a.q,
                         "best_atomic_q": a.best_atomic_q, "count": a.count} for a in result.adaptations],
        "rejected": [check.adaptation.context for check in result.rejected],
    }, reads, stdin_sha256=_piped_sha256(result.provenance))


@app.command("generate")
def generate_command(
    ctx: typer.Context,
    adaptations: Path = typer.Argument(Path("adaptations.yaml"), metavar="ADAPTATIONS_FILE", help="The learned adaptations (written by autocop learn; - for standard input)."),
    lang: str = typer.Option(..., "--lang", metavar="py|js", help="Target: py (autocop_cli.cop modules) or js (Context Traits, CommonJS)."),
    output: Optional[Path] = typer.Option(None, "-o", "--out", metavar="DIR", help="Output folder, replaced as a whole [default: py/ or js/ beside ADAPTATIONS_FILE, here for -]."),
    old_output: Optional[Path] = _OLD_OUTPUT,
    interrupt: Optional[bool] = typer.Option(
        None, "--interrupt/--no-interrupt", show_default=False,
        help="Options that stop where the state leaves their path, or (--no-interrupt) that run all their actions "
             "open-loop [default: as they were learned: open-loop after learn --no-interrupt or online --no-interrupt]."),
    sim: Optional[str] = _SIM_NAMED,
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Generate one COP module per adaptation, plus an index that installs them all.

    Each module holds a context named after its state (Context_60_0_1), a behavioral variation
    (BAContext_60_0_1) whose option() runs the learned actions in order, stopping and handing
    control back where the state is not the one its path expects, and install(agent),
    which adapts an agent. Python modules use autocop_cli.cop; JavaScript modules use the
    Context Traits API (require("context-traits")). Names from the trace are checked first: an
    action that is not a plain identifier of the language is rejected and nothing is written.
    The folder is replaced atomically; a folder autocop did not generate is never replaced.
    """
    from autocop_cli.codegen import default_output_dir, generate
    from autocop_cli.fileio import check_outputs

    output = _renamed(output, old_output, "-o/--out", "--output")
    reads = [("ADAPTATIONS_FILE", adaptations)]
    check_outputs([("--json", json_out)], reads=reads,
                  folders=[("-o/--out", output if output is not None else default_output_dir(adaptations, lang))])
    result = generate(adaptations, lang, output, interrupt=interrupt, sim=sim)
    _terminal(quiet, json_out).say(f"wrote {result.out_dir}: {result.adaptations} adaptations, {len(result.files)} files")
    _write_result(ctx, json_out, "generate", {
        "out": str(result.out_dir), "language": result.language, "adaptations": result.adaptations,
        "files": list(result.files),
    }, reads, stdin_sha256=_piped_sha256(result.provenance))


@app.command("run")
def run_command(
    ctx: typer.Context,
    sim: Optional[str] = _SIM_OF_QTABLE,
    adaptations: Path = typer.Option(..., "--adaptations", metavar="DIR", help="The generated adaptations: a generated/<sim> folder or its py/ folder."),
    decisions: Optional[int] = typer.Option(None, "--decisions", min=1, help="Run this many decision points (an adaptation is one decision of several ticks)."),
    steps: Optional[int] = _OLD_STEPS,
    ticks_not_counted: Optional[str] = _TICKS_NOT_COUNTED,
    episodes: Optional[int] = typer.Option(None, "--episodes", min=1, help="Run this many episodes (episodic simulators only)."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the simulator's traffic and of the policy's exploration."),
    json_out: Optional[Path] = typer.Option(None, "--json", metavar="FILE", help="Also write the figures of the run as JSON (schema autocop/run@1; - for standard output)."),
    qtable: Optional[Path] = typer.Option(None, "--qtable", metavar="FILE", help="The atomic policy's Q-table [default: DIR/qtable.json or DIR/../qtable.json]."),
    config: Optional[Path] = typer.Option(
        None, "--config", metavar="YAML",
        help="A YAML file of simulator parameters over the defaults [default: those the "
        "Q-table was learned with].",
    ),
    check_every: Optional[int] = typer.Option(None, "--check-every", min=0, help="Look for changed, new or removed modules every N decisions (0: never) [default: every 500, less often where a check would take over a twentieth of the run: a folder of thousands of modules]."),
    import_timeout: float = typer.Option(5.0, "--import-timeout", min=0.01, callback=_finite, metavar="SECONDS", help="A new or changed module is first imported in a child process; one that takes longer is refused."),
    no_interrupt: bool = typer.Option(False, "--no-interrupt", help="Run every adaptation to its end, open-loop, even where the world leaves its path."),
    max_ticks: Optional[int] = _RUN_MAX_TICKS,
    regime: str = _REGIME,
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Run the system with its generated adaptations, hot-loaded from DIR.

    At each decision point: if the state has an adaptation, its context is activated,
    agent.option() runs the learned option through the COP runtime (stopping where the world
    leaves its path), and the context is deactivated; otherwise the atomic policy (greedy on the Q-table, with the epsilon_exploit
    it was learned with, 0.001 by default) takes one action. The simulator and its parameters
    are those the Q-table was learned on. Modules regenerated while it runs are reloaded; a
    module that fails to load is reported and its previous version stays in force; a removed
    module is withdrawn. A folder whose files do not match its manifest.json is refused; a
    module that hangs or exits at import, or an adaptation that raises, exits or runs past its
    budget, is reported and withdrawn.
    """
    from autocop_cli.fileio import check_outputs
    from autocop_cli.runtime.control import run

    steps = _renamed(decisions, steps, "--decisions", "--steps")
    _one_budget(ctx, steps, episodes, "--decisions", required=True)
    check_outputs([("--json", json_out)], reads=[("the Q-table", qtable or _saved_qtable(adaptations)), ("--config", config)])
    terminal = _terminal(quiet, json_out)
    with terminal.progress("running", steps, "decisions") as update:
        result = run(
            sim, adaptations, decisions=steps, episodes=episodes, seed=seed, qtable=qtable,
            config=config, json_out=json_out, check_every=check_every, on_problem=terminal.warn, progress=update,
            import_timeout=import_timeout,
            regime=regime, interrupt=not no_interrupt, max_ticks=max_ticks,
        )
    for line in result.lines():
        terminal.say(line)
    _wrote(terminal, json_out)


@app.command("evaluate")
def evaluate_command(
    ctx: typer.Context,
    sim: Optional[str] = _SIM_OF_QTABLE,
    adaptations: Path = typer.Option(..., "--adaptations", metavar="DIR", help="The generated adaptations: a generated/<sim> folder or its py/ folder."),
    seeds: int = typer.Option(10, "--seeds", min=2, help="Number of seeds (runs per arm); the interval needs at least 2."),
    first_seed: int = typer.Option(1, "--first-seed", min=0, help="The seeds are FIRST .. FIRST+N-1 (the committed traces were recorded with seed 0)."),
    decisions: Optional[int] = typer.Option(None, "--decisions", min=1, help="Decision points per run [default: the catalog's budget for the simulator, else 8000 for a continuing task]."),
    steps: Optional[int] = _OLD_STEPS,
    ticks_not_counted: Optional[str] = _TICKS_NOT_COUNTED,
    episodes: Optional[int] = typer.Option(None, "--episodes", min=1, help="Episodes per run [default: the catalog's budget, else 600 for an episodic task]."),
    json_out: Optional[Path] = typer.Option(None, "--json", metavar="FILE", help="Write the evaluation as JSON (schema autocop/evaluation@1; - for standard output)."),
    qtable: Optional[Path] = typer.Option(None, "--qtable", metavar="FILE", help="The atomic policy's Q-table, used by both arms [default: DIR/qtable.json or DIR/../qtable.json]."),
    config: Optional[Path] = typer.Option(
        None, "--config", metavar="YAML",
        help="A YAML file of simulator parameters over the defaults [default: those the "
        "Q-table was learned with].",
    ),
    no_interrupt: bool = typer.Option(False, "--no-interrupt", help="Run every adaptation to its end, open-loop (to compare with the interrupting default)."),
    max_ticks: Optional[int] = _RUN_MAX_TICKS,
    regime: str = _REGIME,
    decision_cost: Optional[float] = typer.Option(None, "--decision-cost", min=0.0, callback=_finite, metavar="ETA", help="η of the cost-adjusted return (return minus η per decision) [default: the one the adaptations were learned with]."),
    decision_costs: Optional[str] = typer.Option(None, "--decision-costs", metavar="ETA,ETA,...", help="The trade-off: learn again at each η (e.g. 0,0.5,1,2,4) from the same options, evaluate each, print decisions and return of both arms per η (--sweep decision_cost=...)."),
    sweep_spec: Optional[str] = typer.Option(None, "--sweep", metavar="NAME=V,V,...", help="Learn again with each value of a learning parameter (e.g. alpha=0.05,0.1,0.2; gamma, epsilon, episodes, select, ...: the fields of 'autocop learn'), evaluate each, print the trade-off table."),
    options: Optional[Path] = typer.Option(None, "--options", metavar="OPTIONS_FILE", help="With --sweep or --decision-costs: the options to learn from [default: options.yaml beside the adaptations]."),
    start_from: Optional[Path] = typer.Option(None, "--start-from", metavar="QTABLE", help="With --sweep or --decision-costs: the Q-table learning starts from (as 'autocop learn --start-from')."),
    workers: Optional[int] = typer.Option(None, "--workers", min=1, help="Run the seeds (with a sweep: each learning, and each value's seeds) on a local Dask cluster of this many worker processes (pip install 'autocop[dask]'); the figures are the same as serially."),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", metavar="tcp://HOST:PORT", help="Run them on an existing Dask cluster (its workers must see the adaptations at the same paths)."),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Compare the atomic policy with Auto-COP (atomic + adaptations).

    Both arms act on the same Q-table for the same number of decision points (or episodes), on
    the same seeds, so they meet the same traffic; the only difference is the adaptations. The
    simulator, its parameters and the budget are those the Q-table was learned on and the
    catalog's; after an online run with --change, a note says which regime was evaluated.
    Prints mean and 95% interval (Student's t) per metric beside the paper's figures, and
    whether the targets are met: interventions (decisions in a state whose goal is not met) at
    most half, violation rates per 1000 ticks no worse (driving); 100% deliveries and at most
    half the decisions per episode (warehouse). Every environment reports return, decisions
    and the cost-adjusted return per tick or per episode, and success rate where it has a goal.
    With --decision-costs or --sweep, prints the trade-off table (one learning per value, then
    one evaluation per value and seed).
    """
    from functools import partial

    from autocop_cli.fileio import check_outputs
    from autocop_cli.parallel import engine
    from autocop_cli.runtime.evaluate import evaluate, parse_sweep, sweep, sweep_decision_costs, write_evaluation, write_sweep

    steps = _renamed(decisions, steps, "--decisions", "--steps")
    _one_budget(ctx, steps, episodes, "--decisions")
    check_outputs([("--json", json_out)], reads=[("the Q-table", qtable or _saved_qtable(adaptations)), ("--config", config),
                                                 ("--options", options), ("--start-from", start_from)])
    if decision_costs is None and sweep_spec is None and (options is not None or start_from is not None):
        raise AutocopError("--options and --start-from say what a sweep learns from: give them with --sweep or --decision-costs")
    terminal = _terminal(quiet, json_out)
    if decision_costs is not None or sweep_spec is not None:
        if max_ticks is not None:
            raise AutocopError("with a sweep, each value's episodes are truncated as it learned them: sweep the cap "
                               "(like --sweep max_ticks=100,200) to change it, and leave out --max-ticks")
        if decision_costs is not None and sweep_spec is not None:
            raise AutocopError("give --decision-costs or --sweep (one parameter per sweep), not both")
        if decision_costs is not None:
            try:
                values: list = [float(text) for text in decision_costs.split(",")]
            except ValueError:
                raise AutocopError(f"--decision-costs '{decision_costs}': expected numbers separated by commas, like 0,0.5,1,2,4") from None
            run = partial(sweep_decision_costs, sim, adaptations, values)
        else:
            parameter, values = parse_sweep(sweep_spec)
            run = partial(sweep, sim, adaptations, parameter, values)
        tasks = len(values) * (seeds + 1)  # per value: its learning, then one task per seed
        with engine(workers, scheduler) as runner, terminal.progress("learning and evaluating", tasks, "tasks") as update:
            _announce(runner, terminal)
            swept = run(options=options, start_from=start_from, seeds=seeds, first_seed=first_seed,
                        interrupt=False if no_interrupt else None,
                        decisions=steps, episodes=episodes, progress=update, engine=runner, on_warning=terminal.warn)
        terminal.say(swept.table())
        if json_out is not None:
            write_sweep(json_out, swept)
            _wrote(terminal, json_out)
        return

    with engine(workers, scheduler) as runner, terminal.progress("evaluating", seeds, "seeds") as update:
        _announce(runner, terminal)
        evaluation = evaluate(
            sim, adaptations, seeds=seeds, first_seed=first_seed, decisions=steps, episodes=episodes,
            qtable=qtable, config=config, regime=regime, decision_cost=decision_cost, progress=update, engine=runner,
            interrupt=not no_interrupt, max_ticks=max_ticks, on_warning=terminal.warn,
        )
    terminal.say(evaluation.table())
    if json_out is not None:
        write_evaluation(json_out, evaluation)
        _wrote(terminal, json_out)


@app.command("online")
def online_command(
    ctx: typer.Context,
    sim: Optional[str] = typer.Option(None, "--sim", metavar="SIM", callback=_command_line_sim, help="The simulator: driving, warehouse, gymnasium:ID or package.module:Class (required unless --resume)."),
    ticks: Optional[int] = typer.Option(None, "--ticks", min=1, help="Run this many ticks (primitive actions; the last decision completes; required unless --resume)."),
    steps: Optional[int] = _OLD_STEPS,
    decisions_not_counted: Optional[str] = _DECISIONS_NOT_COUNTED,
    episodes_not_counted: Optional[str] = _EPISODES_NOT_COUNTED,
    batch_size: int = typer.Option(500, "--batch-size", min=1, help="Decisions between two rounds of mining the new rows, learning and regenerating."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", metavar="DIR", help="Where the trace, the generated modules (DIR/py), adaptations.yaml, options.yaml and qtable.json go [default: online/<sim>]."),
    change: Optional[list[str]] = typer.Option(None, "--change", metavar="TICK:PARAM=VALUE", help="Change a simulator parameter at a tick, e.g. 20000:speed_limit=50 (repeat for several)."),
    timeline: Optional[Path] = typer.Option(None, "--timeline", metavar="FILE", help="Write per batch the tick, the metrics per 1000 ticks and the adaptations created, replaced or withdrawn (.jsonl or .csv)."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the simulator and of the learner: the same seed gives the same files, byte for byte."),
    config: Optional[Path] = typer.Option(
        None, "--config", metavar="YAML",
        help="A YAML file of simulator parameters overriding the defaults.",
    ),
    epsilon: Optional[float] = typer.Option(None, "--epsilon", min=0.0, max=1.0, callback=_finite, help="Exploration: of the atomic policy, and among the alternatives where an adaptation is in force [default: the catalog's for the simulator, else 0.2]."),
    no_interrupt: bool = typer.Option(False, "--no-interrupt", help="Run adaptations and tried options to their end, open-loop, and generate open-loop modules."),
    decision_cost: Optional[float] = typer.Option(None, "--decision-cost", min=0.0, callback=_finite, metavar="ETA", help="What each decision costs, in reward units, as in 'autocop learn' [default: the simulator's]."),
    alpha: Optional[float] = _RECORDING_RATES.alpha,
    gamma: Optional[float] = _RECORDING_RATES.gamma,
    epsilon_exploit: Optional[float] = _RECORDING_RATES.epsilon_exploit,
    hyperparams: Optional[Path] = _HYPERPARAMS,
    goal: Optional[list[str]] = _GOAL,
    checkpoint_seconds: float = typer.Option(10.0, "--checkpoint-seconds", min=0.0, callback=_finite, metavar="SECONDS", help="Loop time between two checkpoints at least (what --resume continues from; they take at most 2% of the loop's time)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the killed or interrupted run of --out DIR from its last checkpoint, with its own parameters (give --out, and --timeline, --json, --checkpoint-seconds, --quiet; --sim to import a class of your own)."),
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Run the system online (the paper's Listing 1): it acts, logs, mines, learns and
    regenerates its adaptations as it goes, without a restart.

    It starts with atomic Q-learning. Every batch the new rows are mined, option values are
    updated by SMDP learning, and a state whose winning option changes gets its module
    regenerated in DIR/py and hot-loaded; from then on the adaptation runs whenever its context
    is sensed (with epsilon exploration among the alternatives). After a --change the goal
    follows the new parameters: adaptations that now earn less are replaced or withdrawn.
    Ctrl-C stops at the end of the batch (a second at the next decision) with every file
    written and consistent; the trace is appended batch by batch, and --resume continues a
    killed or interrupted run from its last checkpoint to the files of a run never stopped.
    """
    from autocop_cli.fileio import check_outputs
    from autocop_cli.online import RUN_FILES, OnlineParams, default_out_dir, online, parse_change, resume_online, stop_on_interrupt

    steps = _renamed(ticks, steps, "--ticks", "--steps")
    if resume:
        given = _given_flags(ctx, besides=_RESUME_FLAGS)
        if out is None or given:
            raise AutocopError(
                "--resume continues the run of --out DIR with its own parameters: give -o/--out (and --timeline, "
                "--json, --checkpoint-seconds, --quiet; --sim to import a class of your own)"
                f"{', not ' + given[0] if given else ''}"
            )
    elif sim is None or steps is None:
        ctx.fail("give the simulator (--sim SIM) and the ticks to run (--ticks N), "
                 "or --resume -o DIR.")
    out_dir = out if out is not None else default_out_dir(sim)
    reads = [("--config", config), ("--hyperparams", hyperparams)]
    check_outputs([*(("-o/--out", out_dir / name) for name in (*RUN_FILES, "manifest.json")),
                   ("--timeline", timeline), ("--json", json_out)],
                  reads=reads, folders=[("-o/--out", out_dir / "py")], into=[("-o/--out", out_dir)])
    terminal = _terminal(quiet, timeline, json_out)
    # Ctrl-C stops the loop, which then writes its files; from then on more Ctrl-C are ignored
    with stop_on_interrupt(after=signal.SIG_IGN) as stop, terminal.progress("online", steps, "ticks") as update:
        on_batch = None if update is None else lambda record: update(min(record.tick, steps))
        if resume:
            result = resume_online(out, sim=sim, timeline=timeline, on_problem=terminal.warn, checkpoint_seconds=checkpoint_seconds, stop=stop)
        else:
            result = online(
                sim, steps, out=out, changes=[parse_change(text) for text in change or []], timeline=timeline,
                seed=seed, config=config,
                params=OnlineParams(batch_size=batch_size, alpha=alpha, gamma=gamma, epsilon=epsilon,
                                    epsilon_exploit=epsilon_exploit, decision_cost=decision_cost,
                                    interrupt=not no_interrupt),
                on_problem=terminal.warn, on_batch=on_batch, hyperparams_file=hyperparams, goals=_goals(goal),
                checkpoint_seconds=checkpoint_seconds, stop=stop, keep_timeline=False,
            )
    for line in result.lines():
        terminal.say(line)
    _wrote(terminal, timeline)
    _write_result(ctx, json_out, "online", result.summary(), reads)
    if result.interrupted:
        raise KeyboardInterrupt


# what --resume takes: the folder, what does not change the run's files, and the run's own --sim
_RESUME_FLAGS = frozenset({"resume", "out", "sim", "timeline", "json_out", "checkpoint_seconds", "quiet"})


def _given_flags(ctx: typer.Context, besides: frozenset[str]) -> list[str]:
    """The flags given on the command line (not left to their defaults) other than ``besides``,
    each as its first spelling (``--seed``)."""
    return [  # by the source's name: typer carries its own copy of click's enum
        max(param.opts, key=len) for param in ctx.command.params
        if param.name not in besides and getattr(ctx.get_parameter_source(param.name), "name", None) == "COMMANDLINE"
    ]


@app.command("report")
def report_command(
    ctx: typer.Context,
    evaluation: Path = typer.Argument(..., metavar="EVALUATION", help="The evaluation: the JSON file of 'autocop evaluate --json'."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", metavar="DIR", help="The report's folder, replaced as a whole (only if it holds a report) [default: report/ beside EVALUATION]."),
    trace: Optional[Path] = typer.Option(None, "--trace", metavar="FILE", help="The recorded trace (the atomic learner's run), for its learning curve; - reads standard input [default: trace.jsonl beside EVALUATION, if there]."),
    learning: Optional[Path] = typer.Option(None, "--learning", metavar="FILE", help="The learning curve of 'autocop learn --curve' [default: learning-curve.json beside EVALUATION, if there]."),
    adaptations: Optional[Path] = typer.Option(None, "--adaptations", metavar="FILE", help="The adaptations.yaml to draw, state by state [default: adaptations.yaml beside EVALUATION, if there]."),
    timeline: Optional[Path] = typer.Option(None, "--timeline", metavar="FILE", help="The timeline of 'autocop online --timeline', for the online loop's figure [default: timeline.jsonl beside EVALUATION, if there]."),
    sweep: Optional[Path] = typer.Option(None, "--sweep", metavar="FILE", help="The trade-off of 'autocop evaluate --decision-costs ... --json FILE', for decisions against return [default: decision-costs.json beside EVALUATION, if there]."),
    sim: Optional[str] = _SIM_NAMED,
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """Draw the results as one self-contained HTML page, with each figure as SVG and PNG.

    The page shows the learning curves of both learners (atomic Q-learning, and Q-learning with
    the options), each metric of the two arms with its 95% interval, decisions against return
    across decision costs when the evaluation swept them, the online loop batch by batch
    (adaptations created, replaced, withdrawn; the rates before and after each change of the
    environment), and which state got which option (the grid, for the warehouse). It needs no
    network: the figures are inline. Also written: report.json, the plotted numbers.
    """
    from autocop_cli.fileio import check_outputs
    from autocop_cli.report import build_report, default_inputs, default_report_dir

    named = {"trace": trace, "learning": learning, "adaptations": adaptations, "timeline": timeline, "sweep": sweep}
    read = default_inputs(evaluation) | {key: path for key, path in named.items() if path is not None}
    reads = [("EVALUATION", evaluation), *((f"--{key}", path) for key, path in read.items())]
    check_outputs([("--json", json_out)], reads=reads,
                  folders=[("-o/--out", out if out is not None else default_report_dir(evaluation))])
    terminal = _terminal(quiet, json_out)
    with terminal.progress("drawing", None, "figures") as update:
        result = build_report(
            evaluation, out, trace=trace, learning=learning, adaptations=adaptations, timeline=timeline, sweep=sweep,
            progress=update, sim=sim,
        )
    terminal.say("read " + ", ".join(f"{key} {path}" for key, path in result.inputs.items()))
    figures = f"{len(result.figures)} figure{'s' if len(result.figures) != 1 else ''}"
    terminal.say(f"wrote {result.out_dir}: {figures} ({', '.join(result.figures)}) as SVG and PNG, report.json")
    terminal.say(f"open {result.page}")
    _write_result(ctx, json_out, "report", {
        "out": str(result.out_dir), "page": str(result.page), "figures": list(result.figures),
        "inputs": {key: str(path) for key, path in result.inputs.items()},
    }, list(result.inputs.items()))


@app.command("demo")
def demo_command(
    ctx: typer.Context,
    sim: str = typer.Option("all", "--sim", metavar="driving|warehouse|all", help="Which bundled simulator to run the pipeline on."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", metavar="DIR", help="Where every file goes (the committed traces/ and generated/ are not touched) [default: autocop-demo]."),
    workdir: Optional[Path] = typer.Option(None, "--workdir", hidden=True),
    json_out: Optional[Path] = _json_option(),
    quiet: bool = typer.Option(False, "-q", "--quiet", help=QUIET_HELP),
) -> None:
    """The main job: record, mine, learn, generate (Python and JavaScript), evaluate and report.

    On each bundled simulator, with the paper's budgets (driving: 8000 decisions; warehouse:
    600 episodes; seed 0), then the evaluation over 10 seeds: atomic policy vs Auto-COP, and a
    report of it in pictures (DIR/<sim>/report/report.html). Prints each stage as it finishes,
    the comparison tables beside the paper's figures, and the paths of everything it wrote.
    Needs no network; takes a few seconds.
    """
    from autocop_cli.demo import SIMULATORS, STAGES, demo, report
    from autocop_cli.fileio import check_outputs

    workdir = _renamed(out, workdir, "-o/--out", "--workdir") or Path("autocop-demo")

    if sim not in (*SIMULATORS, "all"):
        raise AutocopError(f"--sim {sim}: expected driving, warehouse or all")
    sims = SIMULATORS if sim == "all" else (sim,)
    check_outputs([("--json", json_out)], into=[("-o/--out", workdir)])
    terminal = _terminal(quiet, json_out)
    with terminal.progress("demo", STAGES * len(sims), "stages") as update:
        done = [0]

        def stage(line: str) -> None:
            terminal.note(line)
            done[0] += 1
            if update is not None:
                update(done[0])

        result = demo(sims, workdir, progress=stage, on_warning=terminal.warn)
    terminal.say(report(result))
    _write_result(ctx, json_out, "demo", {
        "workdir": str(result.workdir),
        "simulators": [{"sim": d.sim, "folder": str(d.folder), "adaptations": d.adaptations,
                        "evaluation": d.evaluation.document(), "report": str(d.report),
                        "files": [str(f) for f in d.files]} for d in result.sims],
    })

