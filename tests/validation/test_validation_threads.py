"""A big mesh is checked in two threads where two are allowed: the report must be the one
the checks give in one thread, defect for defect."""

from __future__ import annotations

import pytest
from meshgen.validation import validate
from meshgen.validation.analysis import PARALLEL_FROM, MeshAnalysis

from meshgen import threads
from meshgen.mesh import concatenate
from meshgen.shapes import sphere
from tests.validation.validation_corpus import all_cases

pytestmark = pytest.mark.skipif(threads.cpus() < 2, reason="one CPU: no second thread")


@pytest.fixture
def limit():
    before = threads.current_limit()
    yield threads.limit
    threads.limit(before)


@pytest.mark.parametrize("case", all_cases(), ids=lambda case: case.name)
def test_a_big_mesh_checked_in_two_threads_reports_as_in_one(case, limit):
    # the planted defect beside a sphere big enough for the two-thread path
    big = concatenate([case.mesh, sphere(1.0, 200, 170)], name=case.name)
    assert big.triangle_count >= PARALLEL_FROM
    limit(1)
    assert not MeshAnalysis(big).parallel
    one = _findings(validate(big, case.expect))
    limit(None)
    assert MeshAnalysis(big).parallel
    two = _findings(validate(big, case.expect))
    assert two == one
    assert set(case.codes) <= {f["code"] for f in one[0]}  # still found beside the sphere


def _findings(report) -> tuple[list[dict], dict]:
    mesh = report.meshes[0]
    return [f.to_dict() for f in mesh.findings], mesh.statistics
