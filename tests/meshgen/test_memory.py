"""meshgen.memory: glibc's thresholds raised while any block runs, the process's own after."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading

from meshgen import memory


class _Libc:
    def __init__(self) -> None:
        self.calls: list[tuple[int, int]] = []

    def mallopt(self, parameter: int, value: int) -> int:
        self.calls.append((parameter, value))
        return 1


def test_overlapping_blocks_in_threads_set_the_thresholds_back_once_the_last_ends(monkeypatch):
    libc = _Libc()
    monkeypatch.setattr(memory, "_LIBC", libc)
    inside, release = threading.Event(), threading.Event()

    def job() -> None:
        with memory.reuse_freed_memory():
            inside.set()
            release.wait(10)

    other = threading.Thread(target=job)
    other.start()
    inside.wait(10)
    with memory.reuse_freed_memory():
        pass  # ends while the other thread's block still runs: nothing is set back
    assert len(libc.calls) == 2
    release.set()
    other.join(10)
    assert memory._depth == 0
    assert libc.calls[2:] == [(memory._M_TRIM_THRESHOLD, memory._TRIM_BEFORE),
                              (memory._M_MMAP_THRESHOLD, memory._MMAP_BEFORE)]


def test_the_values_set_back_are_the_environments_when_it_sets_them(tmp_path):
    # as Dask's nanny starts its workers
    probe = ("import json; from meshgen import memory; "
             "print(json.dumps([memory._TRIM_BEFORE, memory._MMAP_BEFORE]))")
    env = {**os.environ, "MALLOC_TRIM_THRESHOLD_": "65536"}
    env.pop("MALLOC_MMAP_THRESHOLD_", None)
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          env=env, cwd=tmp_path, timeout=60)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout) == [65536, 128 * 1024]


def test_a_forked_child_starts_outside_its_parents_blocks_and_lock(monkeypatch):
    # a thread of the parent is inside a block and holds the lock when the process
    # forks: the child (a batch worker) must neither wait for that lock for ever nor
    # count the parent's block as its own
    libc = _Libc()
    monkeypatch.setattr(memory, "_LIBC", libc)
    inside, release = threading.Event(), threading.Event()

    def job() -> None:
        with memory.reuse_freed_memory():
            with memory._lock:
                inside.set()
                release.wait(10)

    other = threading.Thread(target=job)
    other.start()
    assert inside.wait(10)
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: report, and leave without running the parent's code
        code = 1
        try:
            signal.alarm(20)  # (stuck on the lock: killed, and the parent reads nothing)
            depth = memory._depth
            with memory.reuse_freed_memory():
                during = memory._depth
            os.write(write_end, json.dumps([depth, during, memory._depth,
                                            libc.calls]).encode())
            code = 0
        finally:
            os._exit(code)
    try:
        os.close(write_end)
        with os.fdopen(read_end) as answer:
            said = answer.read()
    finally:
        release.set()
        other.join(10)
        _, status = os.waitpid(pid, 0)
    assert status == 0 and said, f"the child ended with status {status}, saying {said!r}"
    depth, during, after, calls = json.loads(said)
    assert (depth, during, after) == (0, 1, 0)
    back = [[memory._M_TRIM_THRESHOLD, memory._TRIM_BEFORE],
            [memory._M_MMAP_THRESHOLD, memory._MMAP_BEFORE]]
    raised = [[memory._M_MMAP_THRESHOLD, memory._LARGE_MMAP],
              [memory._M_TRIM_THRESHOLD, memory._LARGE_TRIM]]
    # the parent's raise, set back at the fork, then the child's own block
    assert calls == raised + back + raised + back
