"""Multi-file outputs (.gltf + .bin + images): all or none, never replacing another file,
no temporaries left, and a batch that says "no partial outputs" only when that is true."""

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time

import pytest
from meshgen.exporters.threed import write_threed

from meshgen import shapes
from meshgen.cli import main
from meshgen.fileio import write_together
from meshgen.shapes import torus

TEMPORARY = re.compile(r"^\..*\.tmp(\.\w+)?$")


def _temporaries(folder):
    return sorted(p.name for p in folder.iterdir() if TEMPORARY.match(p.name))


def _buffers(gltf):
    return [b["uri"] for b in json.loads(gltf.read_text())["buffers"]]


def test_an_unrelated_bin_beside_the_target_is_kept_and_another_name_chosen(tmp_path):
    write_threed(shapes.cube(1.0), tmp_path / "s.3d")
    (tmp_path / "x.bin").write_bytes(b"someone else's data")
    assert main(["convert", str(tmp_path / "s.3d"), str(tmp_path / "x.gltf")]) == 0
    assert (tmp_path / "x.bin").read_bytes() == b"someone else's data"
    assert _buffers(tmp_path / "x.gltf") == ["x_1.bin"]
    # a second run replaces its own buffer (the one x.gltf names), not a third name
    assert main(["convert", str(tmp_path / "s.3d"), str(tmp_path / "x.gltf")]) == 0
    assert _buffers(tmp_path / "x.gltf") == ["x_1.bin"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.3d", "x.bin", "x.gltf", "x_1.bin"]


def test_a_gltf_own_bin_is_replaced_in_place(tmp_path):
    write_threed(shapes.cube(1.0), tmp_path / "s.3d")
    for _ in range(2):
        assert main(["convert", str(tmp_path / "s.3d"), str(tmp_path / "x.gltf")]) == 0
    assert _buffers(tmp_path / "x.gltf") == ["x.bin"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.3d", "x.bin", "x.gltf"]


def test_a_gltf_that_fails_before_its_json_leaves_no_bin(tmp_path, capsys):
    write_threed(shapes.cube(1.0), tmp_path / "a.3d")
    scale = "<scale x='1e300' y='1e300' z='1e300'/>"
    (tmp_path / "s.xml").write_text(f"<scene><group>{scale}{scale}<models><model "
                                    "file='a.3d'/></models></group></scene>")
    assert main(["convert", str(tmp_path / "s.xml"), str(tmp_path / "o.gltf")]) == 1
    assert f"{tmp_path / 'o.gltf'}: " in capsys.readouterr().err  # names the file
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.3d", "s.xml"]


def test_write_together_places_none_when_a_rename_fails(tmp_path, monkeypatch):
    (tmp_path / "m.bin").write_bytes(b"old")
    real = os.replace
    calls = []

    def failing(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        real(src, dst)

    monkeypatch.setattr(os, "replace", failing)
    with pytest.raises(OSError):
        write_together([(tmp_path / "t.png", [b"png"]), (tmp_path / "m.bin", [b"bin"]),
                        (tmp_path / "m.gltf", [b"{}"])])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.bin"]  # t.png backed out
    assert _temporaries(tmp_path) == []


def test_write_together_names_every_temporary_after_the_main_file(tmp_path, monkeypatch):
    seen = []
    real = os.replace

    def spy(src, dst):
        seen.append(os.path.basename(src))
        real(src, dst)

    monkeypatch.setattr(os, "replace", spy)
    write_together([(tmp_path / "m.bin", [b"bin"]), (tmp_path / "m.gltf", [b"{}"])])
    assert len(seen) == 2 and all(re.fullmatch(r"\.m\.gltf\.\w+\.tmp", s) for s in seen)
    assert (tmp_path / "m.bin").read_bytes() == b"bin"


def test_write_together_holds_sigterm_until_all_are_placed(tmp_path, monkeypatch):
    real = os.replace
    got = []
    previous = signal.signal(signal.SIGTERM, lambda n, f: got.append(n))
    try:
        def replace_then_signal(src, dst):
            real(src, dst)
            if not got and str(dst).endswith(".bin"):
                # Sent to this thread, not the process: a process-wide signal may be handed
                # to any other thread alive in the test run (pyarrow's, dask's), which does
                # not block it, and CPython then runs the handler whenever it next looks.
                signal.pthread_kill(threading.main_thread().ident, signal.SIGTERM)
                assert signal.SIGTERM in signal.sigpending()  # blocked: pending, not lost
                assert got == []  # held off: nothing handled yet

        monkeypatch.setattr(os, "replace", replace_then_signal)
        write_together([(tmp_path / "m.bin", [b"bin"]), (tmp_path / "m.gltf", [b"{}"])])
        assert got == [signal.SIGTERM]  # delivered once both were in place
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.bin", "m.gltf"]


def _inputs(folder, count=16):
    folder.mkdir()
    for i in range(count):
        write_threed(torus(2, 0.5, 120 + i, 60), folder / f"t{i:02d}.3d")


@pytest.mark.parametrize("delay", [0.0, 0.3, 0.7, 1.0, 1.4, 1.8, 2.3, 2.8, 3.5, 4.5])
def test_an_interrupted_gltf_batch_leaves_whole_outputs_and_says_so_truthfully(
    tmp_path, delay
):
    _inputs(tmp_path / "in")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "meshgen", "convert", str(tmp_path / "in"), "-o", str(out),
           "--to", "gltf", "-j", "2"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None and not (
        out.is_dir() and any(out.iterdir())
    ):
        time.sleep(0.01)
    time.sleep(delay / 10)
    proc.send_signal(signal.SIGTERM)
    _, stderr = proc.communicate(timeout=120)
    assert "Traceback" not in stderr and "internal error" not in stderr
    files = sorted(p.name for p in out.iterdir()) if out.is_dir() else []
    assert _temporaries(out) == [] if out.is_dir() else True
    gltfs = [f for f in files if f.endswith(".gltf")]
    named = sorted(uri for g in gltfs for uri in _buffers(out / g))
    assert sorted(f for f in files if f.endswith(".bin")) == named  # no orphan .bin
    if proc.returncode == 128 + signal.SIGTERM:  # what it says is true: no part file above
        assert stderr.startswith("meshgen: interrupted")
        assert "partial outputs were left (" not in stderr
        if len(gltfs) < 16:  # stopped within the batch: the batch's own message
            assert "no partial outputs were left, run the same command again" in stderr
    elif proc.returncode == -signal.SIGTERM:  # the signal came as the finished run exited
        assert len(gltfs) == 16, stderr
    else:  # it finished before the signal came
        assert proc.returncode == 0 and len(gltfs) == 16, stderr


def test_partial_outputs_finds_orphan_buffers_and_temporaries_only(tmp_path):
    from meshgen.pipeline.batch import Job, partial_outputs

    since = time.time() - 1.0
    old = since - 100
    for name in ("a.bin", "b.gltf", "b.bin", "c.bin", ".d.gltf.x1y2_k9z.tmp", "e.bin"):
        (tmp_path / name).write_bytes(b"x")
    os.utime(tmp_path / "c.bin", (old, old))  # there before the run: not ours to count
    jobs = [Job(tmp_path / f"{s}.3d", tmp_path / f"{s}.gltf") for s in "abcd"]
    assert partial_outputs(jobs, since) == [tmp_path / ".d.gltf.x1y2_k9z.tmp", tmp_path / "a.bin"]


_INTERRUPTED_OVER_AND_OVER = """
import os, random, signal, sys, threading, time
from pathlib import Path
from meshgen.cli._batch import Terminated, sigterm_as_interrupt
from meshgen.pipeline.batch import Interrupted, plan, run_batch
from meshgen.pipeline.convert import Options

jobs = plan([sys.argv[1]], sys.argv[2], "off")
random.seed(int(sys.argv[4]))
for trial in range(int(sys.argv[3])):
    delay = random.uniform(0.0, 0.4)
    timer = threading.Timer(delay, os.kill, (os.getpid(), signal.SIGTERM))
    with sigterm_as_interrupt():
        timer.start()
        try:
            run_batch(jobs, Options(), workers=2, force=True)
            word = "finished"
        except Interrupted as exc:
            word = f"interrupted {exc.exit_code} {len(exc.leftovers)}"
        try:  # (a signal that comes after the batch is handled here)
            timer.join()
            time.sleep(0.2)
        except Terminated:
            pass
    print(trial, word, flush=True)
"""


def test_a_pool_batch_stopped_by_sigterm_at_any_moment_always_comes_back(tmp_path):
    # A signal raised as an exception inside concurrent.futures' wait() could leave a
    # future's lock held; the pool's own thread then waited on it and the batch never
    # returned (about one SIGTERM in twenty). Many tiny jobs keep the parent in wait().
    folder = tmp_path / "in"
    folder.mkdir()
    for i in range(150):
        write_threed(shapes.sphere(1, 4, 4), folder / f"s{i:03d}.3d")
    trials = 25
    proc = subprocess.run(
        [sys.executable, "-c", _INTERRUPTED_OVER_AND_OVER, str(folder), str(tmp_path / "out"),
         str(trials), "17"], capture_output=True, text=True, timeout=150)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert len(lines) == trials, proc.stdout + proc.stderr
    words = [line.split(" ", 1)[1] for line in lines]
    assert all(w in ("finished", "interrupted 143 0") for w in words), words
    assert words.count("interrupted 143 0") >= trials // 2  # most stopped mid-batch
    assert _temporaries(tmp_path / "out") == []


def test_a_signal_whose_handler_lets_the_batch_go_on_loses_no_job(tmp_path):
    # the pool is stopped at the signal; the jobs it cut short go to the next pool, and
    # those that ended before it are reported once, as every other job
    from meshgen.pipeline.batch import plan, run_batch
    from meshgen.pipeline.convert import Options

    folder = tmp_path / "in"
    folder.mkdir()
    for i in range(60):
        write_threed(shapes.sphere(1, 30, 20), folder / f"s{i:02d}.3d")
    jobs = plan([str(folder)], tmp_path / "out", "off")
    noted = []
    ended = []

    def progress(result):
        ended.append(result.job)
        if len(ended) == 10:
            signal.pthread_kill(threading.main_thread().ident, signal.SIGTERM)

    previous = signal.signal(signal.SIGTERM, lambda n, frame: noted.append(n))
    try:
        results = run_batch(jobs, Options(), workers=2, force=True, progress=progress)
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert noted == [signal.SIGTERM]
    assert sorted(str(j.source) for j in ended) == sorted(str(j.source) for j in jobs)  # once
    assert [r.status for r in results] == ["converted"] * len(jobs)
    assert all(job.target.is_file() for job in jobs)
    assert _temporaries(tmp_path / "out") == []


_SIGNALS_FASTER_THAN_JOBS = """
import json, signal, sys, threading, time
from meshgen.pipeline.batch import plan, run_batch
from meshgen.pipeline.convert import Options

jobs = plan([sys.argv[1]], sys.argv[2], "glb")
noted = []
signal.signal(signal.SIGTERM, lambda n, frame: noted.append(n))
done = threading.Event()

def storm():
    while not done.is_set():
        signal.pthread_kill(threading.main_thread().ident, signal.SIGTERM)
        time.sleep(0.002)

threading.Thread(target=storm, daemon=True).start()
results = run_batch(jobs, Options(), workers=2, force=True)
done.set()
print(json.dumps([[str(r.job.source), r.status] for r in results]))
"""


def test_signals_that_come_faster_than_jobs_end_still_let_the_batch_end(tmp_path):
    # a handler that lets the batch go on, and a SIGTERM every 2 ms: every pool is
    # stopped before a job ends; such rounds count a try, so the batch ends (here with
    # every job failed) instead of restarting the same jobs for ever
    folder = tmp_path / "in"
    folder.mkdir()
    for i in range(4):
        write_threed(shapes.sphere(1, 200, 100), folder / f"s{i}.3d")
    proc = subprocess.run(
        [sys.executable, "-c", _SIGNALS_FASTER_THAN_JOBS, str(folder), str(tmp_path / "out")],
        capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    results = json.loads(proc.stdout.strip().splitlines()[-1])
    assert sorted(source for source, _ in results) == sorted(
        str(p) for p in folder.iterdir())
    assert all(status in ("converted", "failed") for _, status in results)
    assert _temporaries(tmp_path / "out") == [] if (tmp_path / "out").is_dir() else True


_SIGTERM_IN_A_CALLBACK = """
import signal, sys, threading, weakref
from meshgen.cli import convert, main

real = convert.summary_table

class Thing:
    pass

def table(results):
    # a SIGTERM whose handler runs inside a weakref callback, as inside an import's
    def callback(ref):
        signal.pthread_kill(threading.main_thread().ident, signal.SIGTERM)
        sum(range(1000))  # (the handler runs here, in the callback)
    thing = Thing()
    keep = weakref.ref(thing, callback)
    del thing
    return real(results)

convert.summary_table = table
sys.exit(main(sys.argv[1:]))
"""


def test_a_sigterm_during_the_batch_summary_is_not_lost_in_a_callback(tmp_path):
    # raised inside a callback, the interrupt was printed as "Exception ignored" with a
    # traceback, and the command went on; held over the summary, it takes effect after
    _inputs(tmp_path / "in", count=3)
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-c", _SIGTERM_IN_A_CALLBACK, "convert", str(tmp_path / "in"),
         "-o", str(out), "--to", "glb", "-j", "2"], capture_output=True, text=True, timeout=120)
    assert "Traceback" not in proc.stderr and "ignored" not in proc.stderr, proc.stderr
    assert proc.returncode == 128 + signal.SIGTERM, proc.stderr
    assert proc.stderr.startswith("meshgen: interrupted")
    assert sorted(p.name for p in out.iterdir()) == [f"t{i:02d}.glb" for i in range(3)]


def _no_space_for_html(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make putting an .html file in place fail (the last of a set), as a full disk would."""
    real = os.replace

    def failing(src, dst):
        if str(dst).endswith(".html"):
            raise OSError(28, "No space left on device")
        real(src, dst)

    monkeypatch.setattr(os, "replace", failing)


def test_write_together_gives_files_it_replaced_their_bytes_back_when_it_fails(tmp_path,
                                                                               monkeypatch):
    from meshgen.fileio import write_together

    (tmp_path / "a.json").write_bytes(b"old a")
    (tmp_path / "a.html").write_bytes(b"old html")
    _no_space_for_html(monkeypatch)
    with pytest.raises(OSError):
        write_together([(tmp_path / "a.json", [b"new a"]), (tmp_path / "a.html", [b"new"])])
    monkeypatch.undo()
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == {
        "a.json": b"old a", "a.html": b"old html"}  # (and no temporary left)


def test_write_together_without_hard_links_leaves_a_replaced_file_rather_than_none(
        tmp_path, monkeypatch):
    # where the old bytes cannot be kept aside (no hard links: vfat, some SMB mounts),
    # backing out must not remove the file it replaced: the new bytes stay in its place
    from meshgen.fileio import write_together

    (tmp_path / "a.json").write_bytes(b"old a")
    def no_links(*args, **kwargs):
        raise OSError(1, "Operation not permitted")

    _no_space_for_html(monkeypatch)
    monkeypatch.setattr(os, "link", no_links)
    with pytest.raises(OSError):
        write_together([(tmp_path / "a.json", [b"new a"]), (tmp_path / "a.html", [b"new"])])
    monkeypatch.undo()
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == {"a.json": b"new a"}
