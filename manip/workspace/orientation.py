"""Orientation bins for the reachability index: directions on the sphere, rotations in SO(3).

Three binnings, each into cells of **equal measure**, so that a uniform distribution of
orientations fills every bin equally:

* ``"approach"``: the approach direction (the frame's z-axis, a unit vector) on the sphere, in
  ``n`` equal-area cells of a zonal partition (in the spirit of Leopardi's recursive zonal
  equal-area partition): ``K ≈ √(πn)/2`` latitude bands, band k cut into ``m_k`` longitude
  sectors, ``Σ m_k = n``, with ``m_k`` the band's share of the sphere rounded cumulatively.
  The band edges are then placed so that band k has height ``Δz_k = 2 m_k / n`` in ``z``
  (Archimedes: a band's area is ``2π Δz``), which makes every cell exactly ``4π/n`` sr. Cells
  are roughly square (``√(4π/n)`` rad a side); the polar caps are cut into ≈ 3 sectors.
* ``"so3"``: the approach direction binned as above and the roll about it, the angle of the
  frame's x-axis in the tangent plane measured from the meridian direction ``−e_θ``,
  ``ψ = atan2(x_y z_x − x_x z_y, −x_z)``, in ``n_r`` equal sectors. The Haar measure of SO(3)
  factors into the uniform measure of z on the sphere times the uniform measure of ψ, so every
  cell has volume ``8π²/n``. ``n_r`` is the divisor of n nearest (in ratio) to ``∛(πn)`` (which
  makes the roll sectors as wide as the direction cells), so the count is exactly n; when no
  divisor lies within a factor 2 of it (n prime, say), ``n_r = round(∛(πn))`` and
  ``n_s = round(n / n_r)``, and the count is ``n_s n_r`` (reported as the actual count).
* ``"planar"`` (arms moving in the base XY plane, whatever the requested mode): the frame's
  rotation angle about z, ``atan2(R_10, R_00)``, in n equal sectors of [−π, π).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from manip.safety import require_memory
from manip.spatial import FloatArray
from manip.validate import choice, integer

#: Valid ``orientation_mode`` values (``"planar"`` is chosen for planar arms).
ORIENTATION_MODES = ("approach", "so3")


@dataclass(frozen=True)
class SphereBins:
    """An equal-area partition of the unit sphere (see the module docstring).

    Attributes:
        n: Number of cells.
        z_edges: Band edges in z, descending from 1 to −1 (length ``K + 1``).
        counts: Sectors per band (length K).
        offsets: Index of each band's first cell (length K).
    """

    n: int
    z_edges: FloatArray
    counts: np.ndarray
    offsets: np.ndarray

    @property
    def bands(self) -> int:
        """Number of latitude bands."""
        return int(self.counts.size)

    def index(self, v: FloatArray) -> np.ndarray:
        """Cell of each direction ``v`` (``(m, 3)``; any non-zero length)."""
        x, y, z = v[..., 0], v[..., 1], v[..., 2]
        z = z / np.sqrt(x * x + y * y + z * z)
        ascending = -self.z_edges
        band = np.searchsorted(ascending, -z, side="right") - 1
        np.clip(band, 0, self.bands - 1, out=band)
        m = self.counts[band]
        phi = np.arctan2(y, x)
        sector = ((phi + math.pi) * (m / (2 * math.pi))).astype(np.intp)
        np.minimum(sector, m - 1, out=sector)
        return self.offsets[band] + sector


def _band_count(n: int) -> int:
    return max(1, round(math.sqrt(math.pi * n) / 2))


def _check_partition(n: int) -> None:
    """Refuse a partition whose band arrays (six of ``K ≈ √(πn)/2`` values) exceed the memory
    limit."""
    bands = math.sqrt(math.pi * n) / 2
    require_memory(48.0 * bands, f"an equal-area partition of the sphere into {n:,} cells")


def sphere_bins(n: int) -> SphereBins:
    """The equal-area zonal partition of the sphere into ``n`` cells.

    Raises:
        InvalidInput: ``n`` not an integer ≥ 1.
        ResourceLimitExceeded: its ≈ 48 √(πn)/2 bytes of band arrays over the memory limit.
    """
    n = integer(n, "number of sphere bins")
    _check_partition(n)
    bands = _band_count(n)
    theta = np.linspace(0.0, math.pi, bands + 1)
    share = (np.cos(theta[:-1]) - np.cos(theta[1:])) / 2 * n  # ideal cells per band
    cumulative = np.round(np.cumsum(share)).astype(np.int64)
    cumulative[-1] = n
    counts = np.diff(np.concatenate([[0], cumulative]))
    if np.any(counts < 1):  # tiny n: fewer, fuller bands
        counts = counts[counts > 0]
    z_edges = 1.0 - 2.0 * np.concatenate([[0], np.cumsum(counts)]) / n
    z_edges[-1] = -1.0
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.intp)
    return SphereBins(n, z_edges, counts.astype(np.intp), offsets)


def _roll_count(n: int) -> int:
    """Roll sectors for ``n`` SO(3) bins (see the module docstring): the divisor of n nearest
    (in ratio) to ``∛(πn)`` when one lies within a factor 2 of it, else ``round(∛(πn))``. Only
    the candidates within the factor 2 are tried (≈ 1.5 ∛(πn) of them, vectorised)."""
    target = (math.pi * n) ** (1.0 / 3.0)
    lo, hi = max(1, math.ceil(target / 2.0)), min(n, math.floor(2.0 * target))
    d = np.arange(lo, hi + 1, dtype=np.int64)
    divisors = d[n % d == 0] if d.size else d
    if divisors.size:
        best = int(divisors[np.argmin(np.abs(np.log(divisors / target)))])
        if abs(math.log(best / target)) <= math.log(2.0):
            return best
    return max(1, round(target))


@dataclass(frozen=True)
class OrientationBins:
    """A binning of frame orientations (see the module docstring).

    Attributes:
        mode: ``"approach"``, ``"so3"`` or ``"planar"``.
        n: Number of bins.
        sphere: The direction cells (``None`` for ``"planar"``).
        roll: Roll sectors (``"so3"``), else 1.
        requested: The number of bins asked for.
    """

    mode: str
    n: int
    sphere: SphereBins | None
    roll: int
    requested: int

    def index(self, R: FloatArray) -> np.ndarray:
        """Bin of each rotation ``R`` (``(m, 3, 3)``; pose arrays ``(m, 4, 4)`` work too)."""
        if self.mode == "planar":
            angle = np.arctan2(R[:, 1, 0], R[:, 0, 0])
            b = ((angle + math.pi) * (self.n / (2 * math.pi))).astype(np.intp)
            return np.minimum(b, self.n - 1, out=b)
        assert self.sphere is not None
        z = R[:, :3, 2]
        cell = self.sphere.index(z)
        if self.mode == "approach":
            return cell
        x = R[:, :3, 0]
        psi = np.arctan2(x[:, 1] * z[:, 0] - x[:, 0] * z[:, 1], -x[:, 2])
        sector = ((psi + math.pi) * (self.roll / (2 * math.pi))).astype(np.intp)
        np.minimum(sector, self.roll - 1, out=sector)
        return cell * self.roll + sector

    def describe(self) -> str:
        """One line: what is binned and how finely."""
        if self.mode == "planar":
            return f"{self.n} sectors of the in-plane angle, {360 / self.n:.3g}° each"
        assert self.sphere is not None
        side = math.degrees(math.sqrt(4 * math.pi / self.sphere.n))
        text = (
            f"{self.sphere.n} equal-area approach-direction cells ({self.sphere.bands} bands, "
            f"≈ {side:.3g}° a side)"
        )
        if self.mode == "so3":
            text += f" × {self.roll} roll sectors ({360 / self.roll:.3g}° each) = {self.n} bins"
        return text


def orientation_bins(n: int, mode: str = "approach", *, planar: bool = False) -> OrientationBins:
    """The orientation binning for ``n`` bins in ``mode`` (``"planar"`` when ``planar``).

    Raises:
        InvalidInput: ``n`` not an integer ≥ 1, or an unknown mode.
        ResourceLimitExceeded: the sphere partition over the memory limit.
    """
    n = integer(n, "orientation_bins")
    choice(mode, "orientation_mode", ORIENTATION_MODES)
    if not planar:
        _check_partition(n)
    if planar:
        return OrientationBins("planar", n, None, 1, n)
    if mode == "approach":
        return OrientationBins("approach", n, sphere_bins(n), 1, n)
    roll = _roll_count(n)
    cells = max(1, round(n / roll))
    return OrientationBins("so3", cells * roll, sphere_bins(cells), roll, n)
