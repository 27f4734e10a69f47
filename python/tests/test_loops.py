"""keep_loops through Python: a torus (its skeleton is a closed circle) gets one loop edge
across the far side from the source, and none without the keyword."""

import numpy as np

import geoskel


def sample_torus(count=12000, ring=4.0, tube=1.0, seed=3):
    """Points on a torus around the z axis: centerline the circle of radius `ring` in z = 0.
    Rejection sampling on the tube angle makes them uniform by area."""
    rng = np.random.default_rng(seed)
    points = []
    while len(points) < count:
        u = rng.uniform(0, 2 * np.pi)  # around the ring
        v = rng.uniform(0, 2 * np.pi)  # around the tube
        if rng.uniform(0, ring + tube) > ring + tube * np.cos(v):
            continue
        rho = ring + tube * np.cos(v)
        points.append((rho * np.cos(u), rho * np.sin(u), tube * np.sin(v)))
    return np.array(points)


def test_a_torus_gets_one_loop_edge_near_its_centerline():
    points = sample_torus()
    result = geoskel.extract(points, keep_loops=True)
    loops = result.loop_edges
    assert loops.shape == (1, 2) and loops.dtype == np.int32
    for node in loops[0]:
        x, y, z = result.nodes[node]
        assert abs(np.hypot(x, y) - 4.0) < 1.0 and abs(z) < 1.0


def test_without_keep_loops_the_torus_is_cut_open():
    result = geoskel.extract(sample_torus(), keep_loops=False)
    assert result.loop_edges.shape == (0, 2)
