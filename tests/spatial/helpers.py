"""Helpers and hypothesis strategies shared by the manip.spatial tests."""

from __future__ import annotations

import numpy as np
from hypothesis import settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

DEG = np.pi / 180.0
FAST = settings(max_examples=150, deadline=None)


def assert_printed(actual, printed, decimals: int) -> None:
    """``actual`` agrees with numbers printed to ``decimals`` digits in the notes."""
    np.testing.assert_array_equal(np.round(np.asarray(actual, dtype=float), decimals), printed)


def wrapped(a) -> np.ndarray:
    """Angles wrapped to (−π, π] (so ±π compare equal)."""
    return np.angle(np.exp(1j * np.asarray(a, dtype=float)))


def assert_angles_close(a, b, atol: float = 1e-9) -> None:
    np.testing.assert_allclose(wrapped(np.asarray(a) - np.asarray(b)), 0.0, atol=atol)


def random_transform(rng: np.random.Generator) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = Rotation.random(random_state=rng).as_matrix()
    T[:3, 3] = rng.uniform(-2.0, 2.0, 3)
    return T


angles = st.floats(-np.pi, np.pi, allow_nan=False)
vectors = st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3).map(np.array)
axes = vectors.filter(lambda v: np.linalg.norm(v) > 0.1)
unit_quaternions = (
    st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4)
    .map(np.array)
    .filter(lambda q: np.linalg.norm(q) > 0.1)
    .map(lambda q: q / np.linalg.norm(q))
)
# scipy's quaternions are scalar-last, like Craig's Euler parameters: an independent engine
rotations = unit_quaternions.map(lambda q: Rotation.from_quat(q).as_matrix())
