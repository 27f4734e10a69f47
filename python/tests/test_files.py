"""Reading and writing files, and scoring: the same bytes as the command line, round trips."""

import os
import subprocess

import numpy as np
import pytest

import geoskel


def test_point_cloud_round_trip(cylinder, tmp_path):
    path = tmp_path / "tube.xyz"
    np.savetxt(path, cylinder, fmt="%.17g")
    points = geoskel.read_point_cloud(str(path))
    assert points.shape == cylinder.shape and points.dtype == np.float64
    assert np.array_equal(points, cylinder)


@pytest.mark.parametrize("extension", ["swc", "json", "ply", "obj"])
def test_skeleton_round_trip(cylinder, tmp_path, extension):
    result = geoskel.extract(cylinder)
    path = tmp_path / f"axis.{extension}"
    geoskel.write_skeleton(result, path)
    skeleton = geoskel.read_skeleton(path)
    assert len(skeleton) == len(result)
    assert np.allclose(skeleton.nodes, result.nodes)
    if extension in ("swc", "json", "ply"):
        assert np.allclose(skeleton.radii, result.radii)
    # The skeleton's own arrays, and plain dicts, write too.
    geoskel.write_skeleton(skeleton, tmp_path / f"again.{extension}")
    geoskel.write_skeleton({"nodes": skeleton.nodes, "parents": skeleton.parents,
                            "radii": skeleton.radii}, tmp_path / f"dict.{extension}")
    assert (tmp_path / f"dict.{extension}").stat().st_size > 0


def test_a_result_writes_the_bytes_of_the_command_line(cylinder, tmp_path):
    cli = os.environ.get("GEOSKEL_CLI")
    if not cli:
        pytest.skip("GEOSKEL_CLI (the geoskel command) is not set")
    cloud = tmp_path / "tube.xyz"
    np.savetxt(cloud, cylinder, fmt="%.17g")
    subprocess.run([cli, "extract", str(cloud), "-o", str(tmp_path / "cli.json"), "-q"],
                   check=True)
    geoskel.write_skeleton(geoskel.extract(geoskel.read_point_cloud(cloud)),
                           tmp_path / "py.json")
    assert (tmp_path / "py.json").read_bytes() == (tmp_path / "cli.json").read_bytes()


def test_score_against_the_true_axis(cylinder):
    result = geoskel.extract(cylinder)
    axis = {"nodes": np.c_[np.zeros(9), np.zeros(9), np.arange(9.0)],
            "parents": np.arange(-1, 8), "radii": np.ones(9)}
    score = geoskel.score(result, axis)
    assert score["mean_distance_r"] < 0.1
    assert score["coverage"] > 0.9
    assert score["branch_nodes"] == 0 and score["truth_endpoints"] == 2
    assert "mean" in score["summary"]
    far = dict(axis, nodes=axis["nodes"] + [5.0, 0.0, 0.0])
    assert geoskel.score(result, far)["mean_distance_r"] > 4.0
