"""The benchmark harness: fair timings, budget rows, and the --json rows."""

from __future__ import annotations

import json

from benchmarks import harness
from benchmarks.__main__ import main


def test_compare_runs_the_baseline_first_with_the_same_runs():
    calls = []
    ours, theirs = harness.compare(lambda: calls.append("ours"),
                                   lambda: calls.append("baseline"), repeat=3, warmup=2)
    assert calls == ["baseline"] * 5 + ["ours"] * 5
    assert len(ours.runs) == len(theirs.runs) == 3
    assert ours.best <= ours.median


def test_interleaved_gives_every_function_the_same_rounds():
    calls = []
    timings = harness.interleaved([lambda: calls.append("a"), lambda: calls.append("b")],
                                  repeat=2, warmup=1)
    assert calls == ["a", "b"] * 3
    assert [len(t.runs) for t in timings] == [2, 2]


def test_a_budget_is_a_target_not_a_comparison():
    row = harness.Result.budget("t", "thing", harness.Timing((0.4, 0.6, 0.5)), 0.45).row()
    assert row["baseline"] is None and row["limit"] == 0.45
    assert row["ours"] == 0.4 and row["ours_median"] == 0.5 and row["met"] is True
    over = harness.Result.budget("t", "thing", 0.5, 0.45)
    assert over.met is False


def test_smoke_run_writes_every_row_as_json(tmp_path, monkeypatch):
    monkeypatch.setattr(harness, "SMOKE", False)
    out = tmp_path / "rows.json"
    assert main(["scenes", "--smoke", "--json", str(out)]) == 0
    rows = json.loads(out.read_text())["rows"]
    assert len(rows) == 3  # the course file, path sampling, sibling linearity
    for row in rows:
        assert {"name", "ours", "baseline_value", "ratio", "target", "met"} <= row.keys()
        assert row["ours"] > 0 and row["baseline_value"] > 0
