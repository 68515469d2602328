"""autocop record: the trace it writes, the committed sample traces, bad input, atomic writes."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from autocop_cli import sims
from autocop_cli.agent import load_qtable
from autocop_cli.errors import AutocopError
from autocop_cli.record import record
from autocop_cli.traces import TraceHeader, TraceWriter
from autocop_cli.traces.reader import read_trace

ROOT = Path(__file__).resolve().parent.parent

# The commands of the README's "Sample traces", verbatim after "autocop".
SAMPLE_COMMANDS = {
    "driving": "record --sim driving --ticks 8000 --seed 0 -o traces/driving.jsonl --qtable-out traces/driving.qtable.json",
    "warehouse": "record --sim warehouse --episodes 600 --seed 0 -o traces/warehouse.jsonl --qtable-out traces/warehouse.qtable.json",
}


def autocop(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "autocop_cli", *args], capture_output=True, text=True, cwd=cwd
    )


def lines(path):
    return [json.loads(line) for line in Path(path).read_text().splitlines()]


def test_the_readme_documents_the_sample_commands():
    readme = (ROOT / "README.md").read_text()
    for command in SAMPLE_COMMANDS.values():
        assert f"autocop {command}" in readme


@pytest.mark.parametrize("sim", ["driving", "warehouse"])
def test_the_documented_command_regenerates_the_committed_trace_byte_for_byte(tmp_path, sim):
    (tmp_path / "traces").mkdir()
    result = autocop(*SAMPLE_COMMANDS[sim].split(), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    for name in (f"{sim}.jsonl", f"{sim}.qtable.json"):
        assert (tmp_path / "traces" / name).read_bytes() == (ROOT / "traces" / name).read_bytes(), name


def test_driving_trace_header_and_rows(tmp_path):
    out = tmp_path / "d.jsonl"
    summary = record("driving", out, steps=500, seed=1)
    header, *rows = lines(out)
    assert header["schema"] == "autocop/trace@1" and header["sim"] == "driving"
    assert header["actions"] == ["straight", "slow_down", "speed_up", "steer_left", "steer_right"]
    assert header["goal_states"] == [[60, 0, 4]] and header["params"]["speed_limit"] == 60
    assert header["provenance"]["seed"] == 1 and header["provenance"]["parameters"]["steps"] == 500
    assert [row["t"] for row in rows] == list(range(500))
    assert {row["episode"] for row in rows} == {0}
    assert rows[0]["state"] == [0, 0, 4]
    assert all(a["next_state"] == b["state"] for a, b in zip(rows, rows[1:]))  # a continuous run
    assert set(rows[0]) == {"t", "episode", "state", "action", "reward", "next_state", "done"}
    assert summary.ticks == 500 and summary.metrics["ticks"] == 500


def test_warehouse_trace_marks_episodes_goal_events_and_done(tmp_path):
    out = tmp_path / "w.jsonl"
    summary = record("warehouse", out, episodes=20, seed=0)
    _, *rows = lines(out)
    assert summary.episodes == 20 and len(rows) == summary.ticks
    assert [row["episode"] for row in rows] == sorted(row["episode"] for row in rows)
    assert {row["episode"] for row in rows} == set(range(20))
    done = [row for row in rows if row["done"]]
    assert all(row["action"] == "dropoff" and row["event"] == "dropoff" for row in done)
    assert len(done) == summary.metrics["deliveries"]
    pickups = [row for row in rows if row.get("event") == "pickup"]
    assert len(pickups) == summary.metrics["pickups"] and all(row["reward"] == 10.0 for row in pickups)
    # Each episode starts from the start cell.
    firsts = {row["episode"]: row["state"] for row in reversed(rows)}
    assert set(map(tuple, firsts.values())) == {(0, 0, True)}


def test_jsonl_rows_are_exactly_what_the_trace_writer_writes(tmp_path):
    """record formats JSONL rows itself (cached per transition): same text as TraceWriter."""
    fast = tmp_path / "fast.jsonl"
    record("warehouse", fast, episodes=30, seed=2)
    header_doc, *rows = lines(fast)
    header = TraceHeader(
        header_doc["sim"], header_doc["params"], header_doc["actions"],
        [tuple(s) for s in header_doc["goal_states"]], header_doc["provenance"],
    )
    slow = tmp_path / "slow.jsonl"
    with TraceWriter(slow, header) as writer:
        for row in rows:
            writer.write_fields(
                row["t"], row["episode"], tuple(row["state"]), row["action"], row["reward"],
                tuple(row["next_state"]), row["done"], event=row.get("event"),
            )
    assert fast.read_bytes() == slow.read_bytes()


def test_csv_and_jsonl_traces_hold_the_same_rows(tmp_path):
    record("warehouse", tmp_path / "w.jsonl", episodes=15, seed=3)
    record("warehouse", tmp_path / "w.csv", episodes=15, seed=3)
    header_j, batches_j = read_trace(tmp_path / "w.jsonl")
    header_c, batches_c = read_trace(tmp_path / "w.csv")
    assert header_j == header_c
    assert [r for b in batches_j for r in b] == [r for b in batches_c for r in b]


def test_the_qtable_is_the_trained_agents(tmp_path):
    summary = record("warehouse", tmp_path / "w.jsonl", episodes=600, seed=0, qtable_out=tmp_path / "q.json")
    assert summary.qtable == "q.json"
    table = load_qtable(tmp_path / "q.json")
    assert table.actions == sims.make("warehouse").actions
    assert table.sim["sim"] == "warehouse"
    best = table.atomic[(2, 3, True)]
    assert best.index(max(best)) == table.actions.index("pickup")


def test_same_seed_same_bytes_other_seed_other_trace(tmp_path):
    for name, seed in (("a", 5), ("b", 5), ("c", 6)):
        record("driving", tmp_path / f"{name}.jsonl", steps=2000, seed=seed)
    a, b, c = ((tmp_path / f"{n}.jsonl").read_bytes() for n in "abc")
    assert a == b and a != c


def test_a_config_file_is_recorded_in_the_header_and_provenance(tmp_path):
    config = tmp_path / "fast-road.yaml"
    config.write_text("speed_limit: 80\n")
    record("driving", tmp_path / "d.jsonl", steps=10, seed=0, config=config)
    header = lines(tmp_path / "d.jsonl")[0]
    assert header["goal_states"] == [[80, 0, 4]] and header["params"]["speed_limit"] == 80
    assert header["provenance"]["inputs"][0]["file"] == "fast-road.yaml"
    assert str(tmp_path) not in json.dumps(header)  # no absolute paths


class Failing(sims.DrivingEnv):
    def step(self, action):
        if self._tick == 9000:
            raise AutocopError("the simulator broke")
        return super().step(action)


def test_nothing_is_left_behind_when_recording_fails(tmp_path):
    with pytest.raises(AutocopError, match="broke"):
        record(Failing(), tmp_path / "d.jsonl", steps=20000, seed=0, qtable_out=tmp_path / "q.json")
    assert list(tmp_path.iterdir()) == []


def test_gymnasium_environment_trace(tmp_path):
    summary = record("gymnasium:FrozenLake-v1", tmp_path / "f.jsonl", episodes=10, seed=0)
    header, *rows = lines(tmp_path / "f.jsonl")
    assert header["sim"] == "gymnasium:FrozenLake-v1" and header["actions"] == ["left", "down", "right", "up"]
    assert len(rows) == summary.ticks and rows[0]["state"] == [0, 0]
    assert header["provenance"]["parameters"]["gamma"] == 0.99  # the catalog's for FrozenLake
    assert [row["event"] for row in rows if row.get("event")] == ["goal"] * summary.metrics["successes"]


def test_record_warns_when_the_states_do_not_determine_the_rewards(tmp_path):
    class Hidden:
        """A coin the state does not show decides the reward of 'go'."""

        actions = ["go", "stay"]

        def reset(self, seed=None, state=None):
            self.coin = 0
            return (0,), {}

        def step(self, action):
            self.coin += 1
            reward = float(self.coin % 2) if action in (0, "go") else 0.0
            return (0,), reward, self.coin >= 4, False, {}

    for name in ("h.jsonl", "h.csv"):  # JSONL tells the check of distinct rows only, CSV of every row
        summary = record(sims._Completed(Hidden(), "hidden", {}), tmp_path / name, episodes=20, seed=0)
        assert summary.warnings == ("1 of 2 transitions gave different rewards, e.g. [0] --go--> [0] gave 1 and 0: "
                                    "the state does not show everything the reward depends on (or the reward is "
                                    "random), so an option may not earn again what it earned in the trace",)
    assert record("gymnasium:Taxi-v4", tmp_path / "t.jsonl", episodes=20, seed=0).warnings == ()


def test_cli_records_and_prints_a_summary(tmp_path):
    result = autocop("record", "--sim", "warehouse", "--episodes", "5", "--seed", "0", "-o", str(tmp_path / "w.csv"))
    assert result.returncode == 0, result.stderr
    assert "recorded warehouse:" in result.stdout and "deliveries:" in result.stdout
    assert (tmp_path / "w.csv").read_text().startswith('# {"schema":"autocop/trace@1"')


@pytest.mark.parametrize(
    "args, message",
    [
        (["--sim", "racing", "--steps", "5"], "unknown simulator 'racing'"),
        (["--sim", "driving", "--episodes", "5"], "continuing task"),
        (["--sim", "gymnasium:CartPole-v1", "--steps", "5"], "expected a Discrete observation space"),
        (["--sim", "driving", "--steps", "5", "--config", "CONFIG"], "field 'speed_limit'"),
        # the parameters themselves, as the help's example reads: named as such, not just missing
        (["--sim", "driving", "--steps", "5", "--config", "speed_limit: 80"],
         "speed_limit: 80: no such file (--config names a YAML file of parameters, not the"),
        (["--sim", "gymnasium:CliffWalkingSlippery-v1"], "the catalog has no budget for gymnasium:CliffWalkingSlippery-v1"),
        (["--sim", "driving", "--steps", "5", "--goal", "g=terminated"], "driving defines its own goals"),
        (["--sim", "gymnasium:Taxi-v4", "--steps", "5", "--goal", "g=passenger > pickup"], "cannot compare a number with a text"),
    ],
)
def test_cli_bad_input_is_one_error_line_and_no_file(tmp_path, args, message):
    config = tmp_path / "bad.yaml"
    config.write_text("speed_limit: 65\n")
    out = tmp_path / "t.jsonl"
    result = autocop("record", *[str(config) if a == "CONFIG" else a for a in args], "-o", str(out))
    assert result.returncode == 1
    assert result.stderr.startswith("error: ") and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]


def test_a_missing_out_is_a_usage_error_as_every_missing_option(tmp_path):
    """`record` without -o was `error: missing option: ...`, exit 1, where every other missing
    option (generate's --lang, run's --adaptations) is click's usage error, exit 2, as the
    README says of a missing flag."""
    result = autocop("record", "--sim", "driving", "--ticks", "5", cwd=tmp_path)
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.startswith("Usage: ") and " record [OPTIONS]\n" in result.stderr
    assert result.stderr.strip().splitlines()[-1] == (
        "Error: Missing option '-o' / '--out' (the trace to write)."
    )
    assert list(tmp_path.iterdir()) == []


def test_unknown_trace_suffix(tmp_path):
    with pytest.raises(AutocopError, match="unknown trace format"):
        record("driving", tmp_path / "t.txt", steps=5)


def test_gymnasium_steps_skip_the_standard_wrappers_and_keep_their_rules(tmp_path):
    import gymnasium

    env = sims.make("gymnasium:FrozenLake-v1", {"max_ticks": 500, "is_slippery": False})
    with pytest.raises(gymnasium.error.ResetNeeded):  # OrderEnforcing: no step before a reset
        env.step(0)
    env.reset(seed=0)
    for tick in range(1, 101):  # "left" at the start: the lake never ends the episode
        _, _, terminated, truncated, _ = env.step("left")
        assert not terminated and truncated == (tick == 100)  # the registered limit, under max_ticks
    assert (env._step, env._reset) == (env._env.unwrapped.step, env._env.unwrapped.reset)  # past the checked steps
    env.reset()
    assert [env.step("left")[3] for _ in range(100)].count(True) == 1
    assert env.metrics["ticks"] == 200 and env.metrics["episodes"] == 2
