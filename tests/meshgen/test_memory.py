"""meshgen.memory: glibc's thresholds raised while any block runs, the process's own after."""

from __future__ import annotations

import json
import os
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
