"""``agent.ValueRow``: after any sequence of updates its maximum, the columns that hold it and the
greedy choice are those of a scan of the row, ties and falling values included; the learner's
greedy choice is the one it made with a scan (``list.index``/``count``), draw for draw."""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from autocop_cli.agent import ValueRow

# Few distinct values, so that ties are the rule rather than the exception; rates that land a
# value exactly on its target (1.0) or move it by a little; and rows of one to many columns.
VALUES = st.sampled_from([-3.0, -1.0, -0.0, 0.0, 0.5, 1.0, 2.0])
RATES = st.sampled_from([1.0, 0.5, 0.1, 1e-3])


def scanned(values: list[float]) -> tuple[float, list[int]]:
    best = max(values)
    return best, [column for column, value in enumerate(values) if value == best]


def check(row: ValueRow) -> None:
    best, tied = scanned(row.values)
    assert row.best == best
    assert row.tied == tied
    assert len(row.heap) <= 2 * len(row.values)  # rebuilt before it grows without bound


@settings(max_examples=400, deadline=None)
@given(
    st.lists(VALUES, min_size=1, max_size=12),
    st.lists(st.tuples(st.integers(0, 11), VALUES, RATES), max_size=200),
)
def test_the_maximum_and_its_columns_are_those_of_a_scan_after_any_updates(start, updates):
    row = ValueRow(list(start))
    check(row)
    for column, target, rate in updates:
        column %= len(start)
        expected = list(row.values)
        expected[column] += rate * (target - expected[column])
        row.move_towards(column, target, rate)
        assert row.values == expected
        check(row)


@settings(max_examples=300, deadline=None)
@given(
    st.lists(VALUES, min_size=1, max_size=12),
    st.lists(st.tuples(st.lists(st.integers(0, 11), max_size=8), VALUES, RATES), max_size=60),
    st.lists(st.tuples(st.integers(0, 11), VALUES, RATES), max_size=60),
)
def test_moving_many_columns_at_once_is_moving_each_in_turn(start, batches, singles):
    """``move_all`` (the learner's matched options, hundreds a tick) gives the values and the
    maximum of ``move_towards`` column after column, and later updates (which may find the
    maximum among the columns a batch bounded by one heap entry) still agree with a scan."""
    row, one_by_one = ValueRow(list(start)), ValueRow(list(start))
    for (columns, target, rate), single in zip(batches, singles + [None] * len(batches)):
        columns = tuple(column % len(start) for column in columns)
        row.move_all(columns, target, rate)
        for column in columns:
            one_by_one.move_towards(column, target, rate)
        assert row.values == one_by_one.values
        check(row)
        if single is not None:  # a column moved alone, after the batch
            column, target, rate = single
            row.move_towards(column % len(start), target, rate)
            one_by_one.move_towards(column % len(start), target, rate)
            assert row.values == one_by_one.values
            check(row)


@settings(max_examples=200, deadline=None)
@given(st.lists(VALUES, min_size=2, max_size=8), st.integers(0, 2**32 - 1))
def test_a_falling_maximum_hands_over_to_the_next_value_each_time(start, seed):
    """The case a scan paid for every tick: the best value keeps falling, below the others."""
    row = ValueRow(list(start))
    draws = random.Random(seed)
    for _ in range(60):
        column = row.tied[draws.randrange(len(row.tied))]
        row.move_towards(column, row.best - draws.choice([0.5, 1.0, 4.0]), draws.choice([1.0, 0.5]))
        check(row)


def test_the_greedy_choice_is_the_drawn_tie_in_column_order():
    row = ValueRow([1.0, 3.0, 0.0, 3.0, 3.0])
    asked = []

    def draw(k: int) -> int:
        asked.append(k)
        return 2

    assert row.greedy(draw) == 4 and asked == [3]
    row.move_towards(3, 2.0, 1.0)  # column 3 leaves the tie
    assert row.greedy(lambda k: k - 1) == 4 and row.tied == [1, 4]
    row.move_towards(0, 5.0, 1.0)  # a single best: no draw
    assert row.greedy(lambda k: 1 / 0) == 0


@settings(max_examples=200, deadline=None)
@given(
    st.lists(VALUES, min_size=1, max_size=10),
    st.lists(st.tuples(st.integers(0, 9), VALUES, RATES), max_size=80),
    st.integers(0, 2**32 - 1),
)
def test_greedy_choices_are_those_the_learner_made_by_scanning(start, updates, seed):
    """The learner's tie rule before ValueRow, on a row with its max appended: the k-th column
    holding the max, k drawn among the ties only when there are at least two."""
    row = ValueRow(list(start))
    for column, target, rate in updates:
        row.move_towards(column % len(start), target, rate)
        scan = row.values + [max(row.values)]
        draws_then, draws_now = random.Random(seed), random.Random(seed)
        best = scan[-1]
        choice = scan.index(best)
        tied = scan.count(best) - 1
        if tied > 1:
            for _ in range(draws_then.randrange(tied)):
                choice = scan.index(best, choice + 1)
        assert row.greedy(draws_now.randrange) == choice
        assert draws_now.random() == draws_then.random()  # as many draws taken


def test_five_thousand_columns_update_without_a_scan():
    """The work of an update does not grow with the row: a falling best among 5,000 values is
    found in the heap (a scan would show as O(n) comparisons)."""
    comparisons = 0

    class Counted(float):
        """A value that counts the comparisons made with it (a scan makes one per column)."""

        def _compare(name):
            def compare(self, other):
                nonlocal comparisons
                comparisons += 1
                return getattr(float(self), name)(other)
            return compare

        __eq__, __ne__, __lt__, __le__, __gt__, __ge__ = map(_compare, ("__eq__", "__ne__", "__lt__", "__le__", "__gt__", "__ge__"))
        __hash__ = float.__hash__

    values = [float(column) for column in range(5000)]
    row = ValueRow(values)
    for step in range(2000):
        column = row.tied[0]
        row.move_towards(column, -1.0 - step, 1.0)
    assert row.best == 2999.0 and row.tied == [2999]
    before = comparisons
    row.values[:] = [Counted(v) for v in row.values]
    row.move_towards(2999, -5000.0, 1.0)  # the best falls: the next one comes from the heap
    assert row.best == 2998.0
    assert comparisons - before < 50
