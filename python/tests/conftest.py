"""Shared test data: a capped cylinder sampled on its surface, whose axis is the z axis."""

import numpy as np
import pytest


def sample_cylinder(count=4000, radius=1.0, length=8.0, seed=1):
    """Points uniform by area on a cylinder of `radius` along z in [0, length], closed by
    hemispherical caps, so its true skeleton is the segment x = y = 0, 0 <= z <= length."""
    rng = np.random.default_rng(seed)
    side = 2 * np.pi * radius * length
    cap = 2 * np.pi * radius**2  # each hemisphere
    on_side = rng.random(count) < side / (side + 2 * cap)
    points = np.empty((count, 3))
    n_side = int(on_side.sum())
    angle = rng.uniform(0, 2 * np.pi, n_side)
    points[on_side] = np.c_[radius * np.cos(angle), radius * np.sin(angle),
                            rng.uniform(0, length, n_side)]
    n_cap = count - n_side
    direction = rng.normal(size=(n_cap, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    top = direction[:, 2] > 0
    points[~on_side] = radius * direction + np.where(top, length, 0.0)[:, None] * [0, 0, 1]
    return points


@pytest.fixture(scope="session")
def cylinder():
    return sample_cylinder()
