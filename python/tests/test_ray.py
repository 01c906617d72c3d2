"""geotraj.ray.plan_dataset on a local Ray cluster equals plan_many."""

import numpy as np
import pytest

import geotraj
from test_plan_many import FIELDS, moves

ray = pytest.importorskip("ray", reason="ray is not installed (pip install ray)")


@pytest.fixture(scope="module")
def cluster():
    ray.init(num_cpus=2, include_dashboard=False)
    yield
    ray.shutdown()


def test_plan_dataset_equals_plan_many(cluster, rs06l, tmp_path):
    from geotraj.ray import plan_dataset

    starts, goals = moves(50, seed=11)
    goals[7, 0] = 100.0
    expected = geotraj.plan_many(rs06l, starts, goals, rate=20.0, errors="return")
    got = plan_dataset("rs06l", starts, goals, chunk_size=16, rate=20.0)
    assert len(got) == 50
    for a, b in zip(expected, got):
        if isinstance(a, geotraj.Error):
            assert isinstance(b, geotraj.Error) and str(a) == str(b)
            continue
        for name in FIELDS:
            assert np.array_equal(getattr(a, name), getattr(b, name))
    paths = plan_dataset("rs06l", starts, goals, chunk_size=16, out_dir=tmp_path, rate=20.0)
    assert len(paths) == 4
    chunk = np.load(paths[0])
    assert np.array_equal(chunk["q"][3], expected[3].q)
    assert "outside its limits" in str(np.load(paths[0])["errors"][7])
