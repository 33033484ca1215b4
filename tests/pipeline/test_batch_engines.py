"""Whole libraries through the batch engine, locally and on a real Dask cluster on localhost:
a few hundred tiny meshes (mixed formats, some corrupt) converted, validated and given
thumbnails, every output and every manifest line checked; then a worker killed with
SIGKILL in the middle of a batch, and a file that kills every worker that reads it.

The cluster is a `dask scheduler` and two `dask worker` processes (one thread each)
started from the venv on free ports for the session, stopped at the end even when a
test fails. Thumbnails are 32x32 pixels here to keep the render batch short.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from _batch_support import CpuMarker, CrashingConvert, SlowMarker
from PIL import Image

from meshgen import box, cylinder, exporters, sphere, torus
from meshgen.cli import main
from meshgen.pipeline.batch import LocalEngine, plan, run_batch, temporary_names
from meshgen.pipeline.cluster import DaskEngine
from meshgen.pipeline.convert import Options
from meshgen.pipeline.manifest import Manifest, read_entries
from meshgen.pipeline.summary import write_summary
from meshgen.pipeline.tasks import ConvertTask, RenderTask, ValidateTask

FILES = 200  # good inputs; plus the corrupt ones below
FORMATS = (".3d", ".obj", ".ply", ".off", ".stl", ".glb")
CORRUPT = {
    "bad_truncated.3d": b"3d 1\nvertices 8\n0 0 0\n",
    "bad_garbage.obj": b"v 1 2\nf 1 2 3 4 oops\n",
    "bad_header.ply": b"ply\nformat ascii 1.0\nelement vertex banana\nend_header\n",
    "bad_empty.stl": b"",
    "bad_random.glb": bytes(range(256)) * 4,
}
BIN = Path(sys.executable).parent
HERE = Path(__file__).resolve().parent


# -- the library -------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    """FILES tiny meshes in six formats, and the corrupt files; {name: triangles}."""
    folder = tmp_path_factory.mktemp("library")
    makers = [lambda i: sphere(1.0, 6 + i % 5, 4 + i % 3), lambda i: torus(2.0, 0.5, 6 + i % 4, 4),
              lambda i: cylinder(1.0, 2.0, 5 + i % 6), lambda i: box(1.0, 2.0, 3.0, 1 + i % 2)]
    triangles = {}
    for i in range(FILES):
        mesh = makers[i % len(makers)](i)
        name = f"m{i:03d}{FORMATS[i % len(FORMATS)]}"
        exporters.write_mesh(mesh, folder / name)
        triangles[name] = mesh.triangle_count
    for name, data in CORRUPT.items():
        (folder / name).write_bytes(data)
    return folder, triangles


# -- the cluster -------------------------------------------------------------------------------


def _stop(processes):
    for proc in processes:  # each started in a session of its own: its nanny's children too
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
    deadline = time.monotonic() + 20
    for proc in processes:
        try:
            proc.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


@pytest.fixture(scope="session")
def cluster(tmp_path_factory):
    """A scheduler and two single-threaded workers on localhost; (address, client)."""
    from distributed import Client

    folder = tmp_path_factory.mktemp("cluster")
    scheduler_file = folder / "scheduler.json"
    env = dict(os.environ)
    # a task whose worker dies is tried once more elsewhere, then reported (KilledWorker)
    env["DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES"] = "1"
    # the workers import the test's crashing task (_batch_support) from this folder
    env["PYTHONPATH"] = os.pathsep.join(
        p for p in (str(HERE), env.get("PYTHONPATH", "")) if p)
    logs = []
    processes = []

    def start(*args):
        log = open(folder / f"{len(processes)}.log", "wb")
        logs.append(log)
        processes.append(subprocess.Popen([str(BIN / "dask"), *args], stdout=log, stderr=log,
                                          env=env, cwd=folder, start_new_session=True))

    client = None
    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(scheduler_file))
        deadline = time.monotonic() + 180
        while not scheduler_file.exists():
            assert processes[0].poll() is None, (folder / "0.log").read_text()
            assert time.monotonic() < deadline, "the scheduler did not start"
            time.sleep(0.2)
        address = json.loads(scheduler_file.read_text())["address"]
        for i in range(2):
            start("worker", address, "--nthreads", "1", "--nworkers", "1", "--memory-limit",
                  "1GiB", "--no-dashboard", "--host", "127.0.0.1", "--name", f"w{i}",
                  "--death-timeout", "60", "--local-directory", str(folder / f"w{i}"))
        client = Client(address, timeout=120, set_as_default=False)
        client.wait_for_workers(2, timeout=180)
        yield address, client
    finally:
        if client is not None:
            client.close()
        _stop(processes)
        for log in logs:
            log.close()


@pytest.fixture(params=["local", "dask"])
def engine(request):
    """(engine, kill_one_worker) for the local processes or the Dask cluster."""
    if request.param == "local":
        import multiprocessing

        def kill_local():
            children = [p for p in multiprocessing.active_children() if p.pid]
            assert children, "no worker process to kill"
            os.kill(children[0].pid, signal.SIGKILL)

        return LocalEngine(2), kill_local
    address, client = request.getfixturevalue("cluster")

    def kill_remote():
        # a worker that crash.obj has just killed is still listed while its nanny restarts
        # it: ask the ones that answer
        for _ in range(100):
            pids = sorted(client.run(os.getpid, on_error="ignore").values())
            try:
                if pids:
                    os.kill(pids[0], signal.SIGKILL)
                    return
            except ProcessLookupError:  # (crash.obj got there first)
                pass
            time.sleep(0.1)
        raise AssertionError("no Dask worker answered")

    return DaskEngine(address), kill_remote


# -- checks ------------------------------------------------------------------------------------


def digest(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def check_manifest(path, inputs, kind, statuses):
    """Every line of the manifest: one per input, its fields true to the files."""
    entries = read_entries(path)
    assert len(entries) == len(inputs)
    assert sorted(e["input"] for e in entries) == sorted(str(p.resolve()) for p in inputs)
    for entry in entries:
        source = Path(entry["input"])
        assert entry["status"] == statuses(source.name), entry
        assert entry["task"] == kind and entry["settings"]
        assert entry["size"] == source.stat().st_size
        assert entry["sha256"] == digest(source)
        assert entry["seconds"] >= 0 and entry["peak_memory"] > 10 * 2**20
        assert entry["worker"] and entry["finished"]
        if entry["status"] == "failed":
            assert entry["error"] and entry["outputs"] == []
        else:
            assert entry["error"] is None and entry["outputs"]
            assert all(Path(p).is_file() for p in entry["outputs"])
    return {Path(e["input"]).name: e for e in entries}


def no_partials(folder):
    names = [p.name for p in Path(folder).rglob("*")]
    assert not [n for n in names if n.startswith(".") and ".tmp" in n], names


def good_or_failed(library):
    return lambda name: "failed" if name in CORRUPT else "ok"


# -- convert, validate, render: every output and every line --------------------------------------


def run_kind(engine, task, library, out, manifest_path, **kw):
    folder, _ = library
    jobs = plan([str(folder)], out, task.extension)
    seen = []
    with Manifest(manifest_path) as manifest:
        results = run_batch(jobs, task, force=kw.get("force", False), progress=seen.append,
                            manifest=manifest, engine=engine)
    assert sorted(r.job.source.name for r in seen) == sorted(j.source.name for j in jobs)
    return jobs, results


def test_convert_a_library_and_resume_it(engine, library, tmp_path):
    eng, _ = engine
    folder, triangles = library
    out, manifest = tmp_path / "glb", tmp_path / "convert.jsonl"
    jobs, results = run_kind(eng, ConvertTask(Options(to_format="glb")), library, out, manifest)
    for r in results:
        assert r.status == ("failed" if r.job.source.name in CORRUPT else "converted"), r
    for name, count in triangles.items():
        back = exporters.read_mesh(out / (Path(name).stem + ".glb"))
        assert back.triangle_count == count, name
    assert not any((out / (Path(n).stem + ".glb")).exists() for n in CORRUPT)
    no_partials(out)
    inputs = [j.source for j in jobs]
    lines = check_manifest(manifest, inputs, "convert", good_or_failed(library))

    # again: everything done is skipped (by hash), one changed input is redone
    changed = folder / "m000.3d"
    original = changed.read_bytes()
    try:
        exporters.write_mesh(sphere(2.0, 9, 5), changed)
        _, again = run_kind(eng, ConvertTask(Options(to_format="glb")), library, out, manifest)
        statuses = {r.job.source.name: r.status for r in again}
        assert statuses.pop("m000.3d") == "converted"
        assert {statuses[n] for n in CORRUPT} == {"failed"}
        assert {s for n, s in statuses.items() if n not in CORRUPT} == {"skipped"}
        entries = read_entries(manifest)
        assert len(entries) == 2 * len(inputs)
        last = {Path(e["input"]).name: e for e in entries[len(inputs):]}
        assert last["m000.3d"]["sha256"] == digest(changed) != lines["m000.3d"]["sha256"]
        assert exporters.read_mesh(out / "m000.glb").triangle_count == \
            sphere(2.0, 9, 5).triangle_count
    finally:
        changed.write_bytes(original)


def test_validate_a_library_per_file_and_in_summary(engine, library, tmp_path):
    eng, _ = engine
    folder, triangles = library
    out, manifest = tmp_path / "reports", tmp_path / "validate.jsonl"
    jobs, results = run_kind(eng, ValidateTask(), library, out, manifest)
    lines = check_manifest(manifest, [j.source for j in jobs], "validate",
                           good_or_failed(library))
    for name, count in triangles.items():
        report = json.loads((out / (Path(name).stem + ".json")).read_text())
        assert report["info"]["totalTriangleCount"] == count
        codes = {}
        for message in report["issues"]["messages"]:
            codes[message["code"]] = codes.get(message["code"], 0) + message["count"]
        assert lines[name]["validation"] == {"errors": report["issues"]["numErrors"],
                                             "warnings": report["issues"]["numWarnings"],
                                             "codes": codes}
    summary, written = write_summary(results, out)
    data = json.loads(written[0].read_text())
    assert data["files"] == len(jobs) and data["unreadable"] == len(CORRUPT)
    worst = [Path(row["input"]).name for row in data["worst"]]
    assert sorted(worst[:len(CORRUPT)]) == sorted(CORRUPT)  # unreadable files first
    # each one UNREADABLE error, as `meshgen validate FILE` counts it, in the manifest too
    assert all(row["errors"] == 1 and row["codes"] == {"UNREADABLE": 1}
               for row in data["worst"][:len(CORRUPT)])
    assert {"code": "UNREADABLE", "severity": "error", "files": len(CORRUPT),
            "count": len(CORRUPT)} in data["codes"]
    assert data["failed"] == 0
    for name in CORRUPT:
        assert lines[name]["validation"] == {"errors": 1, "warnings": 0,
                                             "codes": {"UNREADABLE": 1}}
    errors = [row["errors"] for row in data["worst"][len(CORRUPT):]]
    assert errors == sorted(errors, reverse=True)
    # STL cannot hold normals, so every STL input has the NO_NORMALS note
    stls = sum(1 for n in triangles if n.endswith(".stl"))
    no_normals = next(r for r in data["codes"] if r["code"] == "NO_NORMALS")
    assert no_normals["files"] >= stls
    assert "<table>" in written[1].read_text()


def test_thumbnails_of_a_library(engine, library, tmp_path):
    eng, _ = engine
    _, triangles = library
    out, manifest = tmp_path / "png", tmp_path / "render.jsonl"
    jobs, _ = run_kind(eng, RenderTask(size=(32, 32)), library, out, manifest)
    check_manifest(manifest, [j.source for j in jobs], "render", good_or_failed(library))
    for name in triangles:
        image = np.asarray(Image.open(out / (Path(name).stem + ".png")).convert("RGB"))
        assert image.shape == (32, 32, 3)
        assert 0.02 < (image.max(axis=2) > 30).mean() < 0.9, name  # framed, not blank
    no_partials(out)


# -- a worker killed in the middle, a file that kills every worker --------------------------------


def test_a_killed_worker_loses_no_input_and_leaves_no_partial_file(engine, library, tmp_path):
    eng, kill_one_worker = engine
    folder, triangles = library
    inputs = tmp_path / "in"
    inputs.mkdir()
    for name in list(triangles)[:60] + list(CORRUPT):
        os.link(folder / name, inputs / name)
    exporters.write_mesh(sphere(1.0, 6, 4), inputs / "crash.obj")
    out, manifest_path = tmp_path / "out", tmp_path / "m.jsonl"
    jobs = plan([str(inputs)], out, ".glb")
    if isinstance(eng, DaskEngine):  # chunks of several jobs: crash.obj's neighbours too
        eng = dataclasses.replace(eng, chunk=8)
    killed = []

    def progress(result):
        if len(killed) == 0 and result.status == "converted":
            kill_one_worker()
            killed.append(result)

    with Manifest(manifest_path) as manifest:
        results = run_batch(jobs, CrashingConvert(Options(to_format="glb")), progress=progress,
                            manifest=manifest, engine=eng)
    assert killed, {r.error for r in results}
    entries = read_entries(manifest_path)
    assert sorted(e["input"] for e in entries) == sorted(str(j.source.resolve()) for j in jobs)
    by_name = {Path(e["input"]).name: e for e in entries}
    assert by_name["crash.obj"]["status"] == "failed"
    assert by_name["crash.obj"]["error"]  # why: the workers died on it
    for name, entry in by_name.items():
        assert entry["status"] in ("ok", "failed")
        if entry["status"] == "failed":
            assert entry["error"], entry
        else:
            back = exporters.read_mesh(out / (Path(name).stem + ".glb"))
            assert back.triangle_count == triangles[name]
    ok = [n for n, e in by_name.items() if e["status"] == "ok"]
    # only what cannot be read and what kills every worker that tries it fail: the jobs
    # of a killed worker, and those that shared a chunk with crash.obj, are run again
    failed = {n: e["error"] for n, e in by_name.items() if e["status"] == "failed"}
    expected = {"crash.obj", *CORRUPT}
    assert set(failed) == expected, {n: e for n, e in failed.items() if n not in expected}
    assert sorted(p.name for p in out.iterdir()) == sorted(Path(n).stem + ".glb" for n in ok)
    no_partials(out)
    assert sum(r.status == "failed" for r in results) == len(entries) - len(ok)
    for job in jobs:
        pattern = temporary_names(job.target)
        assert not [p for p in out.iterdir() if pattern.match(p.name)]


# -- the command line on the cluster --------------------------------------------------------------


def test_the_commands_on_a_cluster_and_the_status(cluster, library, tmp_path, capsys,
                                                  monkeypatch):
    address, _ = cluster
    folder, triangles = library
    pattern = str(folder / "m00*")
    manifest = tmp_path / "m.jsonl"
    argv = ["convert", pattern, str(folder / "bad_garbage.obj"), "-o", str(tmp_path / "out"),
            "--to", "glb", "--manifest", str(manifest)]
    assert main([*argv, "--scheduler", address]) == 1
    assert "10 converted, 0 up to date, 1 failed" in capsys.readouterr().out
    monkeypatch.setenv("MESHGEN_SCHEDULER", address)
    assert main(argv) == 1
    assert "0 converted, 10 up to date, 1 failed" in capsys.readouterr().out
    assert main(["batch", "status", str(manifest)]) == 1
    text = capsys.readouterr().out
    assert "11 inputs (22 lines): 10 ok (10 found done before), 1 failed" in text
    assert "bad_garbage.obj" in text.splitlines()[1]
    out = tmp_path / "thumbs"
    assert main(["render", pattern, "-o", str(out), "--size", "24x24"]) == 0
    assert sorted(p.name for p in out.iterdir()) == [f"m00{i}.png" for i in range(10)]
    assert main(["validate", pattern, "-o", f"{tmp_path / 'reports'}/"]) == 0
    assert (tmp_path / "reports" / "summary.html").is_file()
    assert len(triangles) == FILES


# -- chunks on a cluster ----------------------------------------------------------------------


@pytest.mark.parametrize(("jobs", "threads", "size"), [(400, 2, 25), (10_000, 2, 32), (5, 2, 1),
                                                       (400, 64, 1), (100, 0, 12)])
def test_chunks_give_each_worker_thread_several_and_stay_small(jobs, threads, size):
    from meshgen.pipeline.cluster import chunk_size

    assert chunk_size(jobs, threads) == size


def test_an_interrupted_cluster_batch_stops_its_running_chunks(cluster, tmp_path):
    address, _ = cluster
    inputs = tmp_path / "in"
    inputs.mkdir()
    for i in range(24):
        (inputs / f"j{i:02d}.3d").write_bytes(b"")
    out = tmp_path / "out"
    jobs = plan([str(inputs)], out, ".glb")
    seen = []

    def progress(result):
        seen.append(result)
        raise KeyboardInterrupt  # Ctrl-C once the first chunk of four is back

    with pytest.raises(KeyboardInterrupt):
        run_batch(jobs, SlowMarker(Options(to_format="glb")), progress=progress,
                  engine=DaskEngine(address, chunk=4))
    time.sleep(2.5)  # what still runs after the command has stopped would write now
    written = sorted(p.name for p in out.iterdir())
    # the first chunk, the one that ran beside it, and at most one more job on each
    # worker: not the four chunks left (16 jobs)
    assert len(seen) == 1 and 4 <= len(written) <= 10, written


def test_cpu_places_number_the_single_threaded_workers_of_each_host():
    from meshgen.pipeline import cluster
    from meshgen.pipeline.cluster import cpu_places

    nthreads = {"tcp://10.0.0.5:4002": 1, "tcp://10.0.0.5:4001": 1,  # one host, 2 workers
                "tcp://10.0.0.6:4001": 4,  # a host of one 4-thread worker
                "tcp://10.0.0.7:4001": 1, "tcp://10.0.0.7:4002": 2,  # mixed: left alone
                "tcp://[::1]:4001": 1}
    assert cpu_places(nthreads) == {"tcp://10.0.0.5:4001": (0, 2), "tcp://10.0.0.5:4002": (1, 2),
                                    "tcp://[::1]:4001": (0, 1)}
    # a worker whose address this client cannot read: where it runs is unknown
    assert cpu_places({**nthreads, "foo://somewhere": 1}) == {}
    # a cluster too big to send its places with every chunk
    many = {f"tcp://10.1.{i // 200}.{i % 200}:4001": 1 for i in range(cluster.PLACES_MAX + 1)}
    assert cpu_places(many) == {}
    assert len(cpu_places(dict(list(many.items())[:-1]))) == cluster.PLACES_MAX


def test_each_worker_runs_its_jobs_on_a_cpu_of_its_own(engine, tmp_path):
    # two single-threaded workers on this machine, local or a Dask cluster on localhost:
    # on 2 CPUs each stays on one of them; otherwise the system places them
    engine, _ = engine
    if isinstance(engine, DaskEngine):  # (a worker killed by an earlier test is back)
        from distributed import Client

        with Client(engine.address, set_as_default=False) as client:
            client.wait_for_workers(2, timeout=120)
    folder = tmp_path / "in"
    folder.mkdir()
    for i in range(16):
        (folder / f"m{i:02d}.3d").write_text("not read")
    jobs = plan([str(folder)], tmp_path / "out", "glb")
    with Manifest(tmp_path / "manifest.jsonl") as manifest:
        run_batch(jobs, CpuMarker(Options(to_format="glb")), manifest=manifest,
                  engine=engine)
    by_worker: dict[str, set[str]] = {}
    for entry in read_entries(tmp_path / "manifest.jsonl"):
        assert entry["status"] == "ok", entry
        by_worker.setdefault(entry["worker"], set()).add(Path(entry["outputs"][0]).read_text())
    allowed = sorted(os.sched_getaffinity(0))
    seen = [json.loads(cpus) for cpus_of_one in by_worker.values() for cpus in cpus_of_one]
    if len(allowed) == 2:
        assert len(by_worker) == 2, by_worker  # (16 jobs: both workers ran some)
        assert all(len(cpus_of_one) == 1 for cpus_of_one in by_worker.values()), by_worker
        assert all(len(cpus) == 1 and cpus[0] in allowed for cpus in seen), by_worker
        assert len({cpus[0] for cpus in seen}) == len(seen)  # (a CPU for each worker)
    else:
        assert all(cpus == allowed for cpus in seen), by_worker
    if isinstance(engine, DaskEngine):  # a Dask worker's thread gets its CPUs back
        from distributed import Client

        with Client(engine.address, set_as_default=False) as client:
            # the thread that ran the jobs (each worker has one), and every other thread
            # of the worker (Arrow's pool, if a job started it)
            def cpus_of_every_thread():
                return sorted({tuple(sorted(os.sched_getaffinity(int(tid))))
                               for tid in os.listdir("/proc/self/task")})

            after = [client.submit(cpus_of_every_thread, workers=[address], pure=False,
                                   allow_other_workers=False).result(timeout=60)
                     for address in client.nthreads()]
        assert after and all(cpus == [tuple(allowed)] for cpus in after), after


def test_a_job_keeps_freed_memory_for_reuse_while_it_runs(tmp_path, monkeypatch):
    # a Dask worker's environment makes glibc give freed memory back at once; a job raises
    # the thresholds for its own run (mallopt) and sets the process's own back after it
    from meshgen import memory
    from meshgen.pipeline.batch import Job, run_job

    calls = []

    class Libc:
        def mallopt(self, parameter, value):
            calls.append((parameter, value))

    monkeypatch.setattr(memory, "_LIBC", Libc())
    exporters.write_mesh(box(1.0, 1.0, 1.0, 2), tmp_path / "box.3d")
    result = run_job(Job(tmp_path / "box.3d", tmp_path / "box.glb"), Options())
    assert result.status == "converted" and (tmp_path / "box.glb").is_file()
    assert calls[:2] == [(memory._M_MMAP_THRESHOLD, 32 << 20),
                         (memory._M_TRIM_THRESHOLD, 1 << 30)]
    assert sorted(calls[2:]) == sorted([(memory._M_TRIM_THRESHOLD, memory._TRIM_BEFORE),
                                       (memory._M_MMAP_THRESHOLD, memory._MMAP_BEFORE)])
    assert memory._depth == 0


def test_a_cluster_error_names_the_input_as_it_was_given(tmp_path, monkeypatch):
    # (workers are given absolute paths: their errors named the input so, the local
    # engine's as the user wrote it, and the two summaries of one library differed)
    from meshgen.pipeline.batch import Job, JobResult
    from meshgen.pipeline.cluster import _as_given

    monkeypatch.chdir(tmp_path)
    job = Job(Path("lib/bad.3d"), Path("out/bad.glb"))
    result = JobResult(job, "failed", error=f"{tmp_path}/lib/bad.3d:1: not a number")
    _as_given(result)
    assert result.error == "lib/bad.3d:1: not a number"
    other = JobResult(job, "failed", error="the worker process crashed")
    _as_given(other)
    assert other.error == "the worker process crashed"
