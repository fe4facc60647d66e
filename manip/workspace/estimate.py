"""The volume (area) of a sampled workspace from its per-cell sample counts, corrected for
under-sampling, with an error bar.

**The problem.** The plain estimate, ``(occupied − ½ boundary) × cell``
(:func:`occupancy_estimate`), counts a cell as outside when no sample fell in it. Uniform joint
sampling does not sample the workspace uniformly: the density of the frame origin is the
joint-space density divided by how much the arm stretches the joint space there, so it is low
where the arm moves the frame fast (a spherical RRP arm's outer equator, at 3 M samples and
1 cm cells, gets ≈ 1 sample per cell: e^−1 = 37 % of its cells stay empty). Each empty cell
inside costs a cell, and its occupied neighbours then count as boundary and lose half a cell
each: the estimate falls far below the truth.

**Why not a species-richness estimate.** Chao1 (``f1² / 2 f2`` unseen cells from the
singletons and doubletons) estimates how many cells were missed on the assumption that they
are like the singletons. Here the singletons are a mix of whole cells in sparsely sampled
regions and slivers cut by the workspace's surface, and a missed cell is worth a whole cell
or almost nothing depending on which; Chao1 counts cells, not volume, and does not say where
they are, so the boundary correction cannot be redone around them.

**What is done instead: occupancy where the cells are well sampled, a density ratio where
they are not.** With N samples and a region where a whole cell gets ``Λ`` samples on average,
a block's count ``n`` has the mean ``Λ × (its volume inside the workspace) / cell``, whatever
the shape of that inside part; so ``n / Λ`` estimates the inside volume without bias
(importance weighting, the Horvitz–Thompson estimate of a volume), its empty cells included.
``Λ`` has to be estimated, and the interior tells it:

1. Cells are pooled into blocks of ``k`` cells per axis (``k`` = 2, 4, 8 or 16: the smallest
   for which 95 % of the interior blocks hold at least :data:`MIN_BLOCK_COUNT` samples, so
   that an inside block is empty with probability below e^−10).
2. An **interior block** is an occupied block whose every neighbour (3^d − 1 of them) is
   occupied: a workspace smooth at the scale of a block holds it wholly. It counts whole, its
   empty cells included (holes of the sampling, not of the workspace), and stands for
   ``1 / (1 − e^−μ)`` blocks (Horvitz–Thompson again: an inside block of mean count μ, the
   mean of its neighbourhood, is missed with probability e^−μ).
3. A **layer block** (occupied, not interior) holds the surface. ``Λ`` there is a local
   log-linear least-squares fit of the per-cell counts of the interior blocks within
   :data:`FIT_WINDOW` blocks (weighted by their counts, less Poisson's ``1/2n`` bias of the
   logarithm), evaluated where the block's samples lie (their count-weighted centroid) and
   clamped to [½ min, 2 max] of the values fitted: densities fall off as powers of the
   distance (the shell's as 1/ρ² toward its outer sphere), which a linear fit in the
   logarithm follows better than a linear one (measured: 4 % and 10 % low at the shell's
   outer layer, 2 cm cells). Then

   * where ``Λ`` ≥ :data:`DENSE_COUNT` (an inside cell is empty with probability < e^−8),
     or where no interior block is within reach of the fit (a workspace thinner than a few
     blocks), the cells are measured by their occupancy (occupied − ½ face boundary);
   * where the density rises toward the surface, the ratio to an interior density
     overestimates: at the singular surfaces (the arm stretched out or folded, the outer
     boundary of most arms) the density grows as 1/√distance, within a block. Such blocks
     are told by any of: the fit rises above the window's mean by more than
     :data:`RISE` (and 3σ of its noise); a cell holds more than ``Λ + 3√Λ + 2`` samples; or
     the occupied cells of the layer blocks around hold more samples than whole cells at
     ``Λ`` would (``Λ / (1 − e^−Λ)`` each, given that they are occupied; a cut cell holds
     fewer). There, sparse, the estimate is the midpoint of the ratio and the occupancy
     (one high, the other low), with half their difference in the error bar;
   * elsewhere, ``min(k^d + 2σ, n / Λ)`` cells (σ = √(k^d / Λ), the count's noise, so that
     full blocks keep the upward fluctuations that pay for the empty ones): the sparse part
     of the surface layer, where the occupancy fails.

With enough samples every layer block is dense and the estimate is the plain occupancy one,
less the empty interior cells, which no longer occur: the correction acts only where needed.

**Error bar** (``discretisation + sampling``): the discretisation error of the cells measured
by occupancy, :data:`ERROR_FACTOR_3D` (2-D: :data:`ERROR_FACTOR_2D`) × their face-boundary
cells × cell (the plain estimate's bias with every cut cell found, measured up to ≈ 0.2 ×
boundary × cell on the spherical shell and the annulus); and the sampling error of the
density ratio: twice its Poisson standard deviation (the block counts, and the counts of the
fit, shared by the layer blocks of a window), half the difference between the fit and the
window's mean (the model's own uncertainty) and the midpoints' half differences.
:func:`~manip.workspace.compute_workspace` adds the change from N/2 to N samples.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from manip.workspace.grid import face_boundary

#: Samples 95 % of the interior blocks must hold for a block size to be accepted.
MIN_BLOCK_COUNT = 10.0
#: Largest block edge [cells] tried.
MAX_BLOCK = 16
#: Per-cell count from which a layer block is measured by its occupancy.
DENSE_COUNT = 8.0
#: Relative rise of the fitted density above the window's mean beyond which a layer block is
#: taken to sit at a surface the density rises toward (besides 3σ of the fit's noise).
RISE = 0.1
#: Half width [blocks] of the neighbourhood the local density fit uses.
FIT_WINDOW = 2
#: Discretisation error of the occupancy estimate, per face-boundary cell [cells].
ERROR_FACTOR_3D = 0.25
ERROR_FACTOR_2D = 0.25


@dataclass(frozen=True)
class VolumeEstimate:
    """A volume (area) estimate and its parts.

    Attributes:
        volume: The estimate [m³] (area [m²] in 2-D).
        occupancy: The plain ``(occupied − ½ boundary) × cell`` [m³].
        occupied: Occupied cells.
        boundary: Face-boundary cells (occupied with an empty face neighbour).
        discretisation_error: Error bar of the cells measured by occupancy [m³].
        sampling_error: Error bar of the density ratio [m³] (2σ Poisson + model).
        block: Block edge ``k`` [cells].
        interior: Volume of the interior blocks [m³].
        ratio: Volume of the layer blocks measured by the density ratio [m³].
        measured: Volume of the layer blocks measured by occupancy [m³].
    """

    volume: float
    occupancy: float
    occupied: int
    boundary: int
    discretisation_error: float
    sampling_error: float
    block: int
    interior: float
    ratio: float
    measured: float

    @property
    def error(self) -> float:
        """``discretisation_error + sampling_error`` [m³]."""
        return self.discretisation_error + self.sampling_error


def occupancy_estimate(occupied: np.ndarray, cell: float) -> tuple[float, int, int]:
    """The plain estimate: ``(occupied − ½ face boundary) × cell``.

    Returns:
        ``(estimate [m³], occupied cells, boundary cells)``.
    """
    n = int(np.count_nonzero(occupied))
    nb = int(np.count_nonzero(face_boundary(occupied))) if n else 0
    return (n - 0.5 * nb) * cell, n, nb


def pool_blocks(a: np.ndarray, k: int, reduce: str = "sum") -> np.ndarray:
    """Blocks of ``k`` (a power of two) cells per axis, by halving each axis in turn (an odd
    length is padded with a zero first); ``reduce`` is ``"sum"`` or ``"max"`` (a boolean
    array is summed as integers)."""
    if a.dtype == bool:
        a = a.astype(np.int32)
    op = np.add if reduce == "sum" else np.maximum
    out = a
    while k > 1:
        for axis in range(out.ndim):
            if out.shape[axis] % 2:
                pad = [(0, 0)] * out.ndim
                pad[axis] = (0, 1)
                out = np.pad(out, pad)
            even = [slice(None)] * out.ndim
            odd = [slice(None)] * out.ndim
            even[axis], odd[axis] = slice(0, None, 2), slice(1, None, 2)
            out = op(out[tuple(even)], out[tuple(odd)])
        k //= 2
    return out


#: Layer blocks whose fit windows are gathered at once (bounds the working memory).
FIT_CHUNK = 4096


def _density_fit(
    interior: np.ndarray, lam: np.ndarray, layer: np.ndarray, at: np.ndarray, kd: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The per-cell count of a whole cell at each layer block, from the interior blocks within
    :data:`FIT_WINDOW` blocks.

    Args:
        interior: Interior blocks.
        lam: Per-cell count of each block (its count / ``kd``).
        layer: Layer blocks.
        at: Where to evaluate the fit in each layer block, relative to its centre [blocks],
            ``(layer blocks, dim)``.
        kd: Cells per block.

    Returns:
        ``(fitted, mean, support, sharing)`` at the layer blocks (in ``layer``'s order): the
        log-linear least-squares fit at ``at`` (weighted by the counts; clamped to
        [½ min, 2 max] of the values it used; the mean where the fit is ill-posed), the
        plain mean, the per-cell counts the fit summed (NaN, NaN and 0 where no interior block
        is in reach), and the layer blocks in the window (which share the fit's counts).
    """
    dim, half = lam.ndim, FIT_WINDOW
    pad = [(half, half)] * dim
    # The interior's per-cell counts (0 elsewhere: an interior block is occupied, so > 0
    # marks one), and log λ less Poisson's bias 1/(2n) of the logarithm, weighted by n (its
    # variance is ≈ 1/n).
    inner = np.where(interior, lam, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        y = np.where(interior, np.log(lam) + 0.5 / (lam * kd), 0.0)
    value = np.pad(inner, pad).ravel()
    fit_v = np.pad(y * inner, pad).ravel()
    others = np.pad(layer.astype(np.float32), pad).ravel()
    shape = tuple(n + 2 * half for n in lam.shape)
    strides = np.cumprod((1,) + shape[:0:-1])[::-1]
    offsets = np.stack(
        np.meshgrid(*[np.arange(-half, half + 1)] * dim, indexing="ij"), axis=-1
    ).reshape(-1, dim)
    shift = offsets @ strides
    basis = np.hstack([np.ones((offsets.shape[0], 1)), offsets.astype(float)])  # (K, d + 1)
    outer = (basis[:, :, None] * basis[:, None, :]).reshape(basis.shape[0], -1)
    centres = (np.argwhere(layer) + half) @ strides
    n = centres.size
    linear, mean = np.full(n, np.nan), np.full(n, np.nan)
    support, sharing = np.zeros(n), np.zeros(n)
    for start in range(0, n, FIT_CHUNK):
        sl = slice(start, start + FIT_CHUNK)
        window = centres[sl, None] + shift
        v = value[window]
        inside = v > 0
        m0 = np.count_nonzero(inside, axis=1)
        reach = m0 > 0
        support[sl] = v.sum(axis=1)
        sharing[sl] = others[window].sum(axis=1)
        m = np.where(reach, support[sl] / np.maximum(m0, 1), np.nan)
        A = (v @ outer).reshape(-1, dim + 1, dim + 1)
        b = fit_v[window] @ basis
        fit = reach & (m0 >= 2 * (dim + 1))
        scale = 1.0 / np.sqrt(np.maximum(np.einsum("nii->ni", A), 1e-300))
        normed = A * scale[:, :, None] * scale[:, None, :]
        well = fit & (np.linalg.det(normed) > 1e-6)
        lin = m.copy()
        if well.any():
            coef = np.linalg.solve(A[well], b[well][..., None])[..., 0]
            value_at = coef[:, 0] + np.einsum("ni,ni->n", coef[:, 1:], at[sl][well])
            lin[well] = np.exp(value_at)
        hi = v.max(axis=1)
        lo = np.where(inside, v, np.inf).min(axis=1)
        with np.errstate(invalid="ignore"):
            linear[sl] = np.where(reach, np.clip(lin, 0.5 * lo, 2.0 * hi), np.nan)
        mean[sl] = m
    return linear, mean, support, sharing


def _denser_than_fit(
    shape: tuple[int, ...], layer: np.ndarray, n: np.ndarray, hit: np.ndarray, lam: np.ndarray
) -> np.ndarray:
    """Layer blocks whose neighbourhood's occupied cells hold more samples than whole cells
    at the fitted density would (``λ / (1 − e^−λ)`` each, given that they are occupied), over
    the layer blocks within :data:`FIT_WINDOW` blocks: a cut cell holds fewer, so more says the
    density rises toward the surface within a block (a fold, where the arm is stretched out
    or folded), where the fit from the interior is too low."""
    size = 2 * FIT_WINDOW + 1
    with np.errstate(invalid="ignore", divide="ignore"):
        expect = np.where(lam > 0, hit * lam / -np.expm1(-lam), 0.0)
    seen = np.zeros(shape)
    seen[layer] = n
    wanted = np.zeros(shape)
    wanted[layer] = expect
    seen = ndimage.uniform_filter(seen, size=size, mode="constant")[layer]
    wanted = ndimage.uniform_filter(wanted, size=size, mode="constant")[layer]
    return np.asarray(seen > wanted)


def _centroids(counts: np.ndarray, k: int, layer: np.ndarray, blocks: np.ndarray) -> np.ndarray:
    """Where the samples of each layer block lie: the count-weighted mean of its cells'
    centres, relative to the block's centre [blocks], ``(layer blocks, dim)`` (the density
    fit is evaluated there, in the part of the block that is inside)."""
    out = np.empty((int(layer.sum()), counts.ndim))
    for axis in range(counts.ndim):
        shape = [1] * counts.ndim
        shape[axis] = counts.shape[axis]
        offset = (np.arange(counts.shape[axis]) % k - 0.5 * (k - 1)) / k
        moment = pool_blocks(counts * offset.reshape(shape), k)[layer]
        out[:, axis] = moment / blocks[layer]
    return out


def _crop(counts: np.ndarray) -> np.ndarray:
    """The counts inside the bounding box of the occupied cells, its corners moved out to
    multiples of :data:`MAX_BLOCK` cells (so every block size stays aligned with the grid's):
    the cells outside are empty and change nothing."""
    occupied = counts > 0
    box = []
    for axis in range(counts.ndim):
        others = tuple(a for a in range(counts.ndim) if a != axis)
        hit = np.flatnonzero(occupied.any(axis=others))
        if hit.size == 0:
            return counts
        lo = (int(hit[0]) // MAX_BLOCK) * MAX_BLOCK
        hi = -(-(int(hit[-1]) + 1) // MAX_BLOCK) * MAX_BLOCK
        box.append(slice(lo, min(hi, counts.shape[axis])))
    return counts[tuple(box)]


def _blocks(counts: np.ndarray) -> tuple[int, np.ndarray, np.ndarray]:
    """The smallest block edge ``k`` (2, 4, …, :data:`MAX_BLOCK`) at which 95 % of the
    interior blocks hold :data:`MIN_BLOCK_COUNT` samples or more.

    Returns:
        ``(k, block counts, interior blocks)``.
    """
    structure = np.ones((3,) * counts.ndim)
    k, blocks = 2, pool_blocks(counts, 2)
    while True:
        interior = ndimage.binary_erosion(blocks > 0, structure, border_value=0)
        if k >= MAX_BLOCK or 4 * k > max(counts.shape):
            break
        if interior.any() and float(np.quantile(blocks[interior], 0.05)) >= MIN_BLOCK_COUNT:
            break
        k, blocks = 2 * k, pool_blocks(blocks, 2)
    return k, blocks, interior


def estimate_volume(counts: np.ndarray, cell: float) -> VolumeEstimate:
    """The corrected volume (area) of a grid of per-cell sample counts (see the module
    docstring).

    Args:
        counts: Samples per cell, 2-D (pixels) or 3-D (voxels).
        cell: Volume [m³] (area [m²]) of one cell.

    Returns:
        The :class:`VolumeEstimate`.
    """
    dim = counts.ndim
    counts = _crop(counts)
    occupied = counts > 0
    boundary = face_boundary(occupied)
    n_occ = int(np.count_nonzero(occupied))
    n_bnd = int(np.count_nonzero(boundary))
    plain = (n_occ - 0.5 * n_bnd) * cell
    factor = ERROR_FACTOR_3D if dim == 3 else ERROR_FACTOR_2D
    if n_occ == 0:
        return VolumeEstimate(0.0, 0.0, 0, 0, 0.0, 0.0, 2, 0.0, 0.0, 0.0)
    k, whole, interior = _blocks(counts)
    kd = k**dim
    blocks = whole.astype(float)
    layer = (blocks > 0) & ~interior
    n = blocks[layer]
    lam, mean, support, sharing = _density_fit(
        interior, blocks / kd, layer, _centroids(counts, k, layer, blocks), kd
    )
    busiest = pool_blocks(counts, k, "max")[layer].astype(float)
    edge = pool_blocks(boundary, k)[layer]
    hit = pool_blocks(occupied, k)[layer]
    cells = hit - 0.5 * edge
    with np.errstate(invalid="ignore", divide="ignore"):
        usable = np.isfinite(lam) & (lam > 0)
        spread = 1.0 / np.sqrt(np.maximum(support * kd, 1.0))  # the fit's relative noise
        rising = usable & (
            (lam > mean * (1.0 + RISE + 3.0 * spread))
            | (busiest > lam + 3.0 * np.sqrt(lam) + 2.0)
            | _denser_than_fit(blocks.shape, layer, n, hit, np.where(usable, lam, 0.0))
        )
        # A block holds at most k^d cells: the ratio is cut there, less its Poisson noise
        # (2σ, so that full blocks keep their upward fluctuations, which pay for the empty).
        top = kd + 2.0 * np.sqrt(kd / lam)
        ratio_all = np.where(usable, np.minimum(top, n / lam), 0.0)
        ratio_mean = np.where(usable, np.minimum(top, n / mean), 0.0)
    dense = usable & (lam >= DENSE_COUNT)
    by_ratio = usable & ~rising & ~dense
    mixed = rising & ~dense
    by_cells = ~by_ratio & ~mixed
    ratio = ratio_all[by_ratio]
    both = 0.5 * (ratio_all[mixed] + cells[mixed])
    measured = float(cells[by_cells].sum())
    # Interior blocks, each standing for 1 / (1 − e^−μ) blocks (Horvitz–Thompson): an inside
    # block of mean count μ stays empty with probability e^−μ, and is lost with it.
    mu = ndimage.uniform_filter(blocks, size=3, mode="constant")[interior]
    missed = np.exp(-mu) / -np.expm1(-mu)
    inside = float(interior.sum() + missed.sum()) * kd
    # Poisson: the block's own count, and the counts of its fit, which the layer blocks
    # within a fit window share (counted as fully correlated among them).
    poisson = by_ratio | mixed
    weight = np.where(mixed, 0.5, 1.0)[poisson]
    var_counts = float(((weight * n[poisson] / lam[poisson] ** 2) * weight).sum())
    share = ratio_all[poisson] * weight
    var_fit = float((share**2 * spread[poisson] ** 2 * sharing[poisson]).sum())
    sd = math.sqrt(var_counts + var_fit)
    model = 0.5 * abs(float(ratio.sum() - ratio_mean[by_ratio].sum()))
    between = 0.5 * float(np.abs(ratio_all[mixed] - cells[mixed]).sum())
    disc = factor * float(edge[by_cells].sum() + 0.5 * edge[mixed].sum())
    return VolumeEstimate(
        volume=(inside + float(ratio.sum()) + float(both.sum()) + measured) * cell,
        occupancy=plain,
        occupied=n_occ,
        boundary=n_bnd,
        discretisation_error=disc * cell,
        sampling_error=(2.0 * sd + model + between) * cell,
        block=k,
        interior=inside * cell,
        ratio=(float(ratio.sum()) + 0.5 * float(both.sum())) * cell,
        measured=(measured + 0.5 * float(both.sum())) * cell,
    )


__all__ = [
    "DENSE_COUNT",
    "ERROR_FACTOR_2D",
    "ERROR_FACTOR_3D",
    "FIT_WINDOW",
    "MAX_BLOCK",
    "MIN_BLOCK_COUNT",
    "RISE",
    "VolumeEstimate",
    "estimate_volume",
    "occupancy_estimate",
    "pool_blocks",
]
