"""Configurations inside the joint limits, drawn in chunks (uniform, Sobol or Halton).

Every joint with one coordinate (revolute or prismatic) is drawn uniformly between its limits;
the limits are used as given, also when a revolute joint's range is wider than one turn (the
UR5's ±360°: the joint space is what the limits say). A revolute joint without finite limits is
drawn on [−π, π). A continuous joint (``JointModelRUB*``, two coordinates ``(cos θ, sin θ)``)
gets θ uniform on [−π, π). A prismatic joint without finite limits, and any other joint with
several coordinates (free-flyer, planar, spherical), is refused with :class:`InvalidInput`.

The draws are one stream per run: ``numpy.random.default_rng(seed).random`` (uniform) or
scipy's scrambled ``qmc.Sobol`` / ``qmc.Halton`` seeded with ``seed``, one unit-cube coordinate
per degree of freedom. The stream does not depend on how it is cut into chunks, so a run with
another ``chunk`` draws the same configurations.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from manip.errors import InvalidInput
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.spatial import FloatArray
from manip.validate import choice, integer

#: Valid ``sampler`` values.
SAMPLERS = ("uniform", "sobol", "halton")

#: Default number of configurations per chunk.
DEFAULT_CHUNK = 16384


@dataclass(frozen=True)
class JointSpace:
    """How each degree of freedom of a robot is sampled.

    Attributes:
        lower: Lower end of each sampled coordinate (length ``nv``) [rad] / [m].
        upper: Upper end (length ``nv``).
        idx_q: Where each degree of freedom's value goes in q (length ``nv``).
        continuous: Whether the degree of freedom is a continuous joint, written as
            ``(cos θ, sin θ)`` at ``idx_q`` and ``idx_q + 1``.
        limited: Whether the degree of freedom has finite, distinct limits in the model (the
            joint-limit margin looks at these only).
        nq: Length of a configuration.
    """

    lower: FloatArray
    upper: FloatArray
    idx_q: np.ndarray
    continuous: np.ndarray
    limited: np.ndarray
    nq: int

    @property
    def dim(self) -> int:
        """Number of sampled coordinates (degrees of freedom)."""
        return int(self.lower.size)

    def configurations(self, u: FloatArray) -> FloatArray:
        """Configurations ``(m, nq)`` from unit-cube points ``u`` (``(m, dim)``, in [0, 1))."""
        values = self.lower + u * (self.upper - self.lower)
        if not self.continuous.any():
            if np.array_equal(self.idx_q, np.arange(self.nq)):
                return values
            Q = np.empty((u.shape[0], self.nq))
            Q[:, self.idx_q] = values
            return Q
        Q = np.empty((u.shape[0], self.nq))
        plain = ~self.continuous
        Q[:, self.idx_q[plain]] = values[:, plain]
        cont = np.flatnonzero(self.continuous)
        Q[:, self.idx_q[cont]] = np.cos(values[:, cont])
        Q[:, self.idx_q[cont] + 1] = np.sin(values[:, cont])
        return Q


#: The :class:`JointSpace` of a robot, in ``robot.cache``.
JOINT_SPACE: CacheSlot[JointSpace] = CacheSlot("workspace.joint_space")


def joint_space(robot: Robot) -> JointSpace:
    """The sampled range of every degree of freedom (see the module docstring).

    Raises:
        InvalidInput: a joint that cannot be sampled (its name and type are given).
    """
    return robot.cache.get_or_build(JOINT_SPACE(), lambda: _build_joint_space(robot))


def _build_joint_space(robot: Robot) -> JointSpace:
    """A new :class:`JointSpace` of ``robot`` (uncached; :func:`joint_space` caches it)."""
    lower, upper, idx, cont, limited = [], [], [], [], []
    lo_q, hi_q = robot.lower, robot.upper
    for joint, name in zip(list(robot.model.joints)[1:], robot.joint_names):
        short = joint.shortname()
        if joint.nq == 1 and joint.nv == 1:
            lo, hi = float(lo_q[joint.idx_q]), float(hi_q[joint.idx_q])
            prismatic = short.startswith(("JointModelP", "JointModelPrismaticUnaligned"))
            finite = math.isfinite(lo) and math.isfinite(hi)
            if not finite:
                if prismatic:
                    raise InvalidInput(
                        f"joint {quote(name)} is prismatic without finite limits "
                        f"([{lo:g}, {hi:g}]): cannot sample its range"
                    )
                lo, hi = -math.pi, math.pi
            lower.append(lo)
            upper.append(hi)
            idx.append(joint.idx_q)
            cont.append(False)
            limited.append(finite and hi > lo)
        elif joint.nq == 2 and joint.nv == 1 and short.startswith("JointModelRUB"):
            lower.append(-math.pi)
            upper.append(math.pi)
            idx.append(joint.idx_q)
            cont.append(True)
            limited.append(False)
        else:
            raise InvalidInput(
                f"joint {quote(name)} ({short.removeprefix('JointModel')}, nq = {joint.nq}, "
                f"nv = {joint.nv}) cannot be sampled: workspace sampling supports revolute, "
                "prismatic and continuous joints"
            )
    return JointSpace(
        lower=np.array(lower, dtype=float),
        upper=np.array(upper, dtype=float),
        idx_q=np.array(idx, dtype=np.intp),
        continuous=np.array(cont, dtype=bool),
        limited=np.array(limited, dtype=bool),
        nq=robot.nq,
    )


def check_sampler(sampler: str) -> str:
    """``sampler`` itself, or :class:`InvalidInput` listing the valid ones."""
    return choice(sampler, "sampler", SAMPLERS)


def _qmc_engine(sampler: str, dim: int, seed: int, n: int) -> object:
    from scipy.stats import qmc

    cls = qmc.Sobol if sampler == "sobol" else qmc.Halton
    kwargs: dict[str, object] = {"scramble": True}
    if sampler == "sobol" and n > 2**30:
        kwargs["bits"] = 64
    try:
        return cls(d=dim, rng=np.random.default_rng(seed), **kwargs)
    except TypeError:  # scipy < 1.15 names it seed
        return cls(d=dim, seed=np.random.default_rng(seed), **kwargs)


def unit_stream(
    dim: int, sizes: Iterable[int], *, seed: int = 0, sampler: str = "uniform", total: int = 0
) -> Iterator[FloatArray]:
    """Unit-cube points ``(m, dim)`` in [0, 1), one array per entry of ``sizes``.

    Args:
        dim: Dimension of the cube.
        sizes: Rows of each chunk.
        seed: Seed of the generator (numpy's ``default_rng`` or the scrambling of the QMC
            sequence).
        sampler: ``"uniform"``, ``"sobol"`` or ``"halton"``.
        total: Sum of ``sizes`` (for Sobol's bit count), if known.
    """
    check_sampler(sampler)
    if sampler == "uniform":
        rng = np.random.default_rng(seed)
        for m in sizes:
            yield rng.random((m, dim))
        return
    engine = _qmc_engine(sampler, dim, seed, total)
    for m in sizes:
        with warnings.catch_warnings():
            # Sobol warns when a chunk is not a power of two: the sequence as a whole is used.
            warnings.simplefilter("ignore", UserWarning)
            u = engine.random(m)  # type: ignore[attr-defined]
        yield np.minimum(u, np.nextafter(1.0, 0.0))


def chunk_sizes(n: int, chunk: int, marks: Iterable[int] = ()) -> Iterator[int]:
    """Chunk sizes that add up to ``n``, at most ``chunk`` each, with a cut at every mark
    (yielded one by one: a billion one-row chunks cost no list)."""
    cuts = sorted({int(m) for m in marks if 0 < m < n} | {n})
    start = 0
    for cut in cuts:
        while start < cut:
            step = min(chunk, cut - start)
            yield step
            start += step


def check_count(value: object, what: str, *, minimum: int = 1) -> int:
    """An integer ``≥ minimum`` (bools refused), or :class:`InvalidInput` naming ``what``."""
    return integer(value, what, minimum=minimum)


def _chunk_bytes(chunk: int, space: JointSpace) -> float:
    """Bytes of one chunk of :func:`sample_configurations`: unit-cube points and
    configurations, 8 per value."""
    return 8.0 * chunk * (space.dim + space.nq)


def sample_configurations(
    robot: Robot,
    n: int,
    *,
    seed: int = 0,
    sampler: str = "uniform",
    chunk: int = DEFAULT_CHUNK,
) -> Iterator[FloatArray]:
    """Configurations inside the joint limits, in chunks (see the module docstring).

    The arguments are checked, and the request against the limits in force, when this is
    called (not at the first ``next``): ``n`` against the sample limit, one chunk's arrays
    (``8 × chunk × (dof + nq)`` bytes) against the memory limit.

    Args:
        robot: The robot (revolute, prismatic and continuous joints).
        n: Number of configurations.
        seed: Seed of the stream; the same seed gives the same configurations whatever
            ``chunk`` is.
        sampler: ``"uniform"`` (numpy), ``"sobol"`` or ``"halton"`` (scipy's ``qmc``,
            scrambled and seeded; Halton is ≈ 20× slower than Sobol).
        chunk: At most this many configurations per yielded array.

    Returns:
        An iterator of arrays of shape ``(m, nq)`` [rad] / [m], ``m ≤ chunk``, ``n`` rows in
        all.

    Raises:
        InvalidInput: bad ``n``, ``chunk``, ``seed`` or ``sampler``, or a joint that cannot be
            sampled.
        ResourceLimitExceeded: ``n`` or one chunk over the limits in force.
    """
    n = check_count(n, "samples")
    chunk = check_count(chunk, "chunk")
    seed = check_count(seed, "seed", minimum=0)
    check_sampler(sampler)
    space = joint_space(robot)
    require_count(n, "sampled configurations")
    rows = min(n, chunk)
    require_memory(_chunk_bytes(rows, space), f"a chunk of {rows:,} configurations")
    stream = unit_stream(space.dim, chunk_sizes(n, chunk), seed=seed, sampler=sampler, total=n)
    return (space.configurations(u) for u in stream)


def joint_limit_margin(space: JointSpace, Q: FloatArray) -> FloatArray | None:
    """Normalised distance of each configuration to its nearest joint limit.

    For joint i with limits ``[l_i, u_i]`` the distance is ``min(q_i − l_i, u_i − q_i)`` divided
    by half the range, so 0 at a limit and 1 at mid-range; the margin is the minimum over the
    joints with finite, distinct limits (continuous joints and revolute joints without limits
    have none).

    Returns:
        Margins (length m) in [0, 1], or ``None`` when no joint has limits.
    """
    limited = np.flatnonzero(space.limited)
    if limited.size == 0:
        return None
    out: FloatArray | None = None
    for k in limited:  # column by column: ≈ 5× faster than reducing an (m, nq) array
        q = Q[:, space.idx_q[k]]
        lo, hi = float(space.lower[k]), float(space.upper[k])
        d = np.minimum(q - lo, hi - q)
        d *= 2.0 / (hi - lo)
        out = d if out is None else np.minimum(out, d, out=out)
    assert out is not None
    return np.clip(out, 0.0, 1.0, out=out)
