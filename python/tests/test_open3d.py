"""Points handed over from Open3D: np.asarray(pcd.points), and the point cloud itself."""

import numpy as np
import pytest

import geoskel

o3d = pytest.importorskip("open3d", reason="open3d is not installed (Debian: python3-open3d)")


def test_open3d_points(cylinder):
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(cylinder))
    from_numpy = geoskel.extract(cylinder)
    from_open3d = geoskel.extract(np.asarray(pcd.points))
    assert len(from_open3d) > 20
    assert np.array_equal(from_open3d.nodes, from_numpy.nodes)
    # The point cloud object itself: its `points` attribute is taken.
    assert np.array_equal(geoskel.extract(pcd).nodes, from_numpy.nodes)
