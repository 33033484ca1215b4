"""The local engine's own pool of worker processes: its workers do not outlive a batch
process that is killed, and a job that cannot be handed to a worker fails alone."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

from _batch_support import SlowMarker

from meshgen.pipeline import batch
from meshgen.pipeline.batch import Job
from meshgen.pipeline.convert import Options

HERE = Path(__file__).parent


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def _running(pid: int) -> bool:
    """Alive and not a zombie (an orphan's end is reaped by init a moment later)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_workers_end_when_the_batch_process_is_killed(tmp_path):
    # SIGKILL leaves the parent no time to stop its workers: each must see its pipe end.
    # A forked worker holds copies of the parent's ends of the pipes of the workers
    # started before it, so the first one never did until it closed them.
    (tmp_path / "in").mkdir()
    script = textwrap.dedent(f"""
        from pathlib import Path
        from _batch_support import SlowMarker
        from meshgen.pipeline import batch
        from meshgen.pipeline.convert import Options
        jobs = [batch.Job(Path({str(tmp_path)!r}) / "in" / f"{{i}}.3d",
                          Path({str(tmp_path)!r}) / "out" / f"{{i}}.glb") for i in range(400)]
        batch._run_pool(jobs, SlowMarker(Options(to_format="glb")), {{}}, False, 2,
                        lambda result: None)
    """)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        p for p in (str(HERE), os.environ.get("PYTHONPATH", "")) if p))
    parent = subprocess.Popen([sys.executable, "-c", script], env=env,
                              stderr=subprocess.PIPE, text=True)
    workers: list[int] = []
    try:
        deadline = time.monotonic() + 60
        while len(_children(parent.pid)) < 2:
            assert parent.poll() is None, "the batch process ended before its workers began"
            assert time.monotonic() < deadline, "no workers started"
            time.sleep(0.05)
        time.sleep(0.5)  # (both at work)
        workers = _children(parent.pid)
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait()
        deadline = time.monotonic() + 10
        while any(_running(pid) for pid in workers) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not [pid for pid in workers if _running(pid)]
        # and they went quietly (the workers share the batch's stderr)
        assert parent.stderr.read() == ""
    finally:
        if parent.poll() is None:
            parent.kill()
        for pid in workers + _children(parent.pid):
            if _running(pid):
                os.kill(pid, signal.SIGKILL)


def test_a_job_that_cannot_be_handed_over_fails_and_the_others_run(tmp_path):
    (tmp_path / "out").mkdir()
    jobs = [Job(tmp_path / f"{i}.3d", tmp_path / "out" / f"{i}.glb") for i in range(5)]
    previous = {jobs[2]: {"a manifest line": lambda: None}}  # (cannot be pickled)
    results = []
    broken, cut, unstarted = batch._run_pool(
        jobs, SlowMarker(Options(to_format="glb")), previous, False, 2, results.append)
    assert (broken, cut, unstarted) == ([], [], [])
    by_job = {result.job: result for result in results}
    assert sorted(by_job, key=str) == sorted(jobs, key=str)  # each reported once
    assert len(results) == len(jobs)
    assert by_job[jobs[2]].status == "failed"
    assert "internal error" in by_job[jobs[2]].error
    assert [by_job[job].status for job in jobs if job != jobs[2]] == ["converted"] * 4
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "0.glb", "1.glb", "3.glb", "4.glb"]
