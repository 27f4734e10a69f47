"""Bad arrays raise ValueError, bad keywords TypeError, library errors geoskel.Error (a
ValueError) with the library's message, kind, path and line."""

import numpy as np
import pytest

import geoskel


@pytest.mark.parametrize("points, message", [
    (np.zeros((10, 2)), r"shape \(N, 3\), got \(10, 2\)"),
    (np.zeros(30), r"shape \(N, 3\), got \(30,\)"),
    (np.zeros((2, 5, 3)), r"got \(2, 5, 3\)"),
    ([["a", "b", "c"]], "array of numbers"),
    (None, "shape"),
])
def test_bad_arrays_raise_value_error(points, message):
    with pytest.raises(ValueError, match=message):
        geoskel.extract(points)


def test_a_nan_names_its_point(cylinder):
    points = cylinder.copy()
    points[17, 1] = np.nan
    with pytest.raises(ValueError, match=r"points\[17\] is not finite"):
        geoskel.extract(points)


def test_unknown_and_mistyped_keywords_raise_type_error(cylinder):
    with pytest.raises(TypeError, match="'neighbours'"):
        geoskel.extract(cylinder, neighbours=10)
    with pytest.raises(TypeError, match="neighbor_count must be an int, got float"):
        geoskel.extract(cylinder, neighbor_count=10.5)
    with pytest.raises(TypeError, match="fit_circles must be a bool"):
        geoskel.extract(cylinder, fit_circles=1)
    with pytest.raises(TypeError, match="alpha must be a number"):
        geoskel.extract(cylinder, alpha="0.1")


def test_library_errors_are_geoskel_error_with_the_same_message(cylinder, tmp_path):
    assert issubclass(geoskel.Error, ValueError)
    with pytest.raises(geoskel.Error, match="alpha and --beta must satisfy") as caught:
        geoskel.extract(cylinder, alpha=0.9, beta=0.5)
    assert caught.value.kind == "bad_params"
    with pytest.raises(geoskel.Error, match="expected band, paper, radius or shared-vertex"):
        geoskel.extract(cylinder, sections="magic")
    with pytest.raises(geoskel.Error) as caught:
        geoskel.extract(np.ones((20, 3)))  # all identical
    assert caught.value.kind == "bad_geometry"
    bad = tmp_path / "bad.xyz"
    bad.write_text("0 0 0\n1 zero 0\n")
    with pytest.raises(geoskel.Error) as caught:
        geoskel.read_point_cloud(bad)
    assert caught.value.path == str(bad)
    assert caught.value.line == 2
    assert caught.value.kind == "format"
    assert str(caught.value).startswith(str(bad) + ": line 2: ")
    with pytest.raises(geoskel.Error, match="cannot open") as caught:
        geoskel.read_skeleton(tmp_path / "absent.swc")
    assert caught.value.kind == "io"


def test_bad_skeleton_arrays_raise_value_error(tmp_path):
    nodes = np.zeros((3, 3))
    with pytest.raises(ValueError, match="needs 'nodes'"):
        geoskel.write_skeleton({"nodes": nodes}, tmp_path / "x.swc")
    with pytest.raises(ValueError, match=r"parents\[1\] = 2"):
        geoskel.write_skeleton({"nodes": nodes, "parents": [-1, 2, 0]}, tmp_path / "x.swc")
    with pytest.raises(ValueError, match=r"radii must be an array of shape \(3,\)"):
        geoskel.write_skeleton({"nodes": nodes, "parents": [-1, 0, 1], "radii": [1.0]},
                               tmp_path / "x.swc")
    assert not (tmp_path / "x.swc").exists()
    with pytest.raises(geoskel.Error, match="x.vrml"):
        geoskel.write_skeleton({"nodes": nodes, "parents": [-1, 0, 1]}, tmp_path / "x.vrml")
