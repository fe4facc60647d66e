"""Batch Jacobians + Yoshikawa manipulability: manip vs a Pinocchio loop vs Robotics Toolbox.

For 100 000 random configurations (``--quick``: 10 000) of the PUMA 560 (built-in D-H arm, 6 × 6
Jacobian: ``w = |det J|``) and example-robot-data's Panda (6 × 7: ``w = sqrt(det(J Jᵀ))``), one
core, the tool frame's geometric Jacobian and its manipulability ``w``. Methods:

* ``manip compiled`` / ``manip numpy``: :func:`manip.kinematics.batch.jacobian_batch` (poses and
  LOCAL_WORLD_ALIGNED Jacobians, output allocation included), then ``w`` for the whole batch by
  the fastest vectorised numpy method of the table printed first (``manipulability methods``,
  measured in the same run on the same Jacobians);
* ``pinocchio loop``: a Python loop over ``pinocchio.computeFrameJacobian`` with ``w`` from numpy
  per configuration (``abs(np.linalg.det(J))`` or ``sqrt(np.linalg.det(J @ J.T))``); the ratios
  are against this one. ``pinocchio loop, batched w`` keeps the loop for the Jacobians only and
  computes ``w`` as ours does;
* ``rtb jacob0 loop``: Robotics Toolbox for Python's C++ ``ETS.jacob0(q)`` per configuration
  with the same numpy ``w`` per configuration, and ``rtb manipulability``, its own
  ``ETS.manipulability(q)`` (Yoshikawa) per configuration. The toolbox's own models are used
  (``rtb.models.DH.Puma560().ets()``, ``rtb.models.Panda().ets()``): same joint structure, not
  exactly the same tool frames, which does not change the work; the values are not compared.

The ``Jacobian only`` rows time the Jacobians without ``w``.

Then a singularity map of the PUMA: a 400 × 400 grid over θ2, θ3 (0-based joints 1, 2) in
[−π, π], the other joints at the named pose ``qn`` (θ5 = 45°, off the wrist singularity):
Jacobians, ``det J`` and all six singular values (batched ``np.linalg.svd(J,
compute_uv=False)``), and, for comparison, the smallest singular value alone from
``np.linalg.eigvalsh(Jᵀ J)`` (faster, but it squares the condition number).

Each figure is the best of ``--repeat`` runs (``time.perf_counter``). Thread pools are limited
to one thread and the process is pinned to one CPU. ``OPENBLAS_CORETYPE`` and
``OPENBLAS_L2_SIZE`` are removed from this process's environment before numpy is imported (see
``bench_fk.py``; ``--keep-openblas-env`` keeps them).

Run: ``python benchmarks/bench_jacobian.py [--quick]``; the toolbox comes with
``pip install -e .[bench]``.
"""

from __future__ import annotations

import os
import sys

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"
_OPENBLAS_REMOVED = []
if "--keep-openblas-env" not in sys.argv:
    for _var in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):
        if _var in os.environ:
            _OPENBLAS_REMOVED.append(f"{_var}={os.environ.pop(_var)}")

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from collections.abc import Callable  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

import manip.kinematics.batch as bf  # noqa: E402
from manip.model.load import load  # noqa: E402
from manip.model.robot import Robot  # noqa: E402

ROBOTS = ("puma560", "erd:panda")
RTB_MODELS = {"puma560": ("DH", "Puma560"), "erd:panda": ("", "Panda")}
Manipulability = Callable[[np.ndarray], np.ndarray]


def best_time(fn: Callable[[], Any], repeat: int) -> float:
    """Best wall time of ``repeat`` runs [s] (after one warm-up run)."""
    fn()  # warm up (compilation, caches, lazy imports)
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def random_q(robot: Robot, n: int, seed: int = 0) -> np.ndarray:
    lower = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    upper = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return np.random.default_rng(seed).uniform(lower, upper, size=(n, robot.nq))


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def load_rtb() -> Any | None:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import roboticstoolbox as rtb
    except ImportError:
        return None
    return rtb


# ---------------------------------------------------------------------- manipulability
def w_det(J: np.ndarray) -> np.ndarray:
    """``|det J|`` (square J) by batched LAPACK LU."""
    return np.abs(np.linalg.det(J))


def w_det_gram(J: np.ndarray) -> np.ndarray:
    """``sqrt(det(J Jᵀ))``: batched matmul, batched LAPACK LU."""
    return np.sqrt(np.maximum(np.linalg.det(J @ J.transpose(0, 2, 1)), 0.0))


def w_slogdet_gram(J: np.ndarray) -> np.ndarray:
    """``sqrt(det(J Jᵀ))`` through ``np.linalg.slogdet``."""
    sign, logdet = np.linalg.slogdet(J @ J.transpose(0, 2, 1))
    return np.where(sign > 0, np.exp(0.5 * logdet), 0.0)


def w_qr(J: np.ndarray) -> np.ndarray:
    """``|Π diag R|`` of ``Jᵀ = Q R`` (batched LAPACK QR): no squaring of the condition."""
    R = np.linalg.qr(J.transpose(0, 2, 1), mode="r")
    return np.abs(np.prod(np.diagonal(R, axis1=1, axis2=2), axis=1))


def w_gram_soa(J: np.ndarray, chunk: int = 8192) -> np.ndarray:
    """``sqrt(det(J Jᵀ))`` as structure-of-arrays numpy: the upper triangle of the Gram matrix
    ``G = J Jᵀ`` entry by entry on length-``chunk`` rows, then Gaussian elimination without
    pivoting (``G`` is positive semi-definite: a zero pivot means a zero row, skipped)."""
    n, m, nv = J.shape
    out = np.empty(n)
    tmp = np.empty(chunk)
    for s in range(0, n, chunk):
        e = min(s + chunk, n)
        c = e - s
        t = tmp[:c]
        A = np.ascontiguousarray(J[s:e].transpose(1, 2, 0))  # (m, nv, c)
        G: dict[tuple[int, int], np.ndarray] = {}
        for i in range(m):
            for j in range(i, m):
                g = A[i, 0] * A[j, 0]
                for k in range(1, nv):
                    np.multiply(A[i, k], A[j, k], out=t)
                    g += t
                G[i, j] = g
        det = np.ones(c)
        for k in range(m):
            pivot = G[k, k]
            det *= pivot
            inv = np.divide(1.0, pivot, out=np.zeros(c), where=pivot > 0.0)
            for i in range(k + 1, m):
                f = G[k, i] * inv
                for j in range(i, m):
                    np.multiply(f, G[k, j], out=t)
                    G[i, j] -= t
        out[s:e] = det
    return np.sqrt(np.maximum(out, 0.0))


def manipulability_methods(square: bool) -> dict[str, Manipulability]:
    methods: dict[str, Manipulability] = {}
    if square:
        methods["|det J| (np.linalg.det)"] = w_det
    methods["sqrt det(J Jᵀ) (np.linalg.det)"] = w_det_gram
    methods["sqrt det(J Jᵀ) (slogdet)"] = w_slogdet_gram
    methods["|Π diag R|, Jᵀ = QR"] = w_qr
    methods["sqrt det(J Jᵀ), SoA elimination"] = w_gram_soa
    return methods


def w_one(J: np.ndarray) -> float:
    """``w`` of one Jacobian the way a per-configuration loop would."""
    if J.shape[0] == J.shape[1]:
        return abs(float(np.linalg.det(J)))
    return float(np.sqrt(max(np.linalg.det(J @ J.T), 0.0)))


# ---------------------------------------------------------------------- loops
def pinocchio_jacobians(model: pin.Model, frame_id: int, Q: np.ndarray) -> np.ndarray:
    data = model.createData()
    out = np.empty((Q.shape[0], 6, model.nv))
    jac, aligned = pin.computeFrameJacobian, pin.LOCAL_WORLD_ALIGNED
    for i in range(Q.shape[0]):
        out[i] = jac(model, data, Q[i], frame_id, aligned)
    return out


def pinocchio_manipulability(model: pin.Model, frame_id: int, Q: np.ndarray) -> np.ndarray:
    data = model.createData()
    out = np.empty(Q.shape[0])
    jac, aligned = pin.computeFrameJacobian, pin.LOCAL_WORLD_ALIGNED
    for i in range(Q.shape[0]):
        out[i] = w_one(jac(model, data, Q[i], frame_id, aligned))
    return out


def rtb_jacobians(ets: Any, Q: np.ndarray) -> np.ndarray:
    out = np.empty((Q.shape[0], 6, ets.n))
    jacob0 = ets.jacob0
    for i in range(Q.shape[0]):
        out[i] = jacob0(Q[i])
    return out


def rtb_manipulability(ets: Any, Q: np.ndarray) -> np.ndarray:
    out = np.empty(Q.shape[0])
    jacob0 = ets.jacob0
    for i in range(Q.shape[0]):
        out[i] = w_one(jacob0(Q[i]))
    return out


def rtb_builtin(ets: Any, Q: np.ndarray) -> np.ndarray:
    out = np.empty(Q.shape[0])
    m = ets.manipulability
    for i in range(Q.shape[0]):
        out[i] = m(Q[i])
    return out


# ---------------------------------------------------------------------- tables
def print_table(title: str, rows: list[tuple[str, float, str]], base: float) -> None:
    print(f"\n{title}")
    print(f"  {'method':34s} {'configs/s':>12s} {'× pin loop':>10s}  note")
    for label, rate, note in rows:
        known = rate == rate  # not NaN
        shown = f"{rate / 1e6:8.2f} M/s" if known else f"{'-':>12s}"
        ratio = f"{rate / base:10.1f}" if known and base == base else f"{'-':>10s}"
        print(f"  {label:34s} {shown} {ratio}  {note}")


def bench_robot(name: str, n: int, repeat: int, rtb: Any | None) -> None:
    """Time every method on one robot and print its tables."""
    robot = load(name)
    model, fid = robot.model, robot.frame_id()
    Q = random_q(robot, n)
    loop_n = min(n, 20_000)  # the per-configuration loops need fewer samples for a stable rate
    Q_loop = Q[:loop_n]
    has_cc = bf.find_compiler() is not None
    backend = "compiled" if has_cc else "numpy"
    _, J = bf.jacobian_batch(model, fid, Q, cache=robot.cache, backend=backend)
    square = J.shape[1] == J.shape[2]
    w_ref = np.array([w_one(j) for j in J[:loop_n]])

    # Which vectorised w is fastest, on these Jacobians.
    method_rows: list[tuple[str, float, str]] = []
    best_name, best_fn, best_rate = "", w_det_gram, 0.0
    for label, fn in manipulability_methods(square).items():
        err = float(np.max(np.abs(fn(J[:loop_n]) - w_ref)))
        rate = n / best_time(lambda fn=fn: fn(J), repeat)
        method_rows.append((label, rate, f"max |Δw| {err:.1e} vs the per-config det"))
        if rate > best_rate:
            best_name, best_fn, best_rate = label, fn, rate
    print(f"\n{name} (nq = {robot.nq}, J {J.shape[1]} × {J.shape[2]}, frame {robot.tool_frame!r})")
    print(f"  manipulability methods on {n} Jacobians (w only):")
    for label, rate, note in method_rows:
        print(f"    {label:34s} {rate / 1e6:8.2f} M/s  {note}")
    print(f"  fastest: {best_name}")

    rows: list[tuple[str, float, str]] = []
    for backend in ("compiled", "numpy"):
        label = f"manip {backend} + numpy w"
        if backend == "compiled" and not has_cc:
            rows.append((label, float("nan"), "skipped: no C compiler"))
            continue

        def ours(backend: str = backend) -> np.ndarray:
            _, J = bf.jacobian_batch(model, fid, Q, cache=robot.cache, backend=backend)
            return best_fn(J)

        err = float(np.max(np.abs(ours()[:loop_n] - w_ref)))
        rows.append((label, n / best_time(ours, repeat), f"max |Δw| {err:.1e}"))

    loop_rate = loop_n / best_time(lambda: pinocchio_manipulability(model, fid, Q_loop), repeat)
    rows.append(("pinocchio loop", loop_rate, "computeFrameJacobian + np det per config"))

    def loop_batched() -> np.ndarray:
        return best_fn(pinocchio_jacobians(model, fid, Q_loop))

    rate = loop_n / best_time(loop_batched, repeat)
    rows.append(("pinocchio loop, batched w", rate, f"loop for J, then {best_name}"))

    ets = None
    if rtb is not None:
        module, cls = RTB_MODELS[name]
        factory = getattr(getattr(rtb.models, module) if module else rtb.models, cls)
        ets = factory().ets()
        Q_rtb = Q_loop[:, : ets.n]
        rate = loop_n / best_time(lambda: rtb_manipulability(ets, Q_rtb), repeat)
        rows.append(("rtb jacob0 loop", rate, "ETS.jacob0 (C++) + np det per config"))
        rate = loop_n / best_time(lambda: rtb_builtin(ets, Q_rtb), repeat)
        rows.append(("rtb manipulability", rate, "ETS.manipulability(q) per config"))
    else:
        rows.append(("rtb jacob0 loop", float("nan"), "skipped: roboticstoolbox not installed"))
    print_table("  Jacobian + manipulability", rows, loop_rate)

    rows = []
    for backend in ("compiled", "numpy"):
        if backend == "compiled" and not has_cc:
            continue
        rate = n / best_time(
            lambda b=backend: bf.jacobian_batch(model, fid, Q, cache=robot.cache, backend=b),
            repeat,
        )
        rows.append((f"manip {backend}", rate, "poses and Jacobians"))
    jac_rate = loop_n / best_time(lambda: pinocchio_jacobians(model, fid, Q_loop), repeat)
    rows.append(("pinocchio loop", jac_rate, "computeFrameJacobian into an (N, 6, nv) array"))
    if ets is not None:
        Q_rtb = Q_loop[:, : ets.n]
        rate = loop_n / best_time(lambda: rtb_jacobians(ets, Q_rtb), repeat)
        rows.append(("rtb jacob0 loop", rate, "ETS.jacob0 into an (N, 6, n) array"))
    print_table("  Jacobian only", rows, jac_rate)


def singular_values(J: np.ndarray) -> np.ndarray:
    """All singular values of each Jacobian, descending (batched LAPACK SVD)."""
    return np.linalg.svd(J, compute_uv=False)


def sigma_min_eigvalsh(J: np.ndarray) -> np.ndarray:
    """Smallest singular value from the smallest eigenvalue of ``Jᵀ J`` (squares the condition:
    accurate to ≈ ``sqrt(eps)·σ_max`` near a singularity)."""
    return np.sqrt(np.maximum(np.linalg.eigvalsh(J.transpose(0, 2, 1) @ J)[:, 0], 0.0))


def bench_grid(size: int, repeat: int) -> None:
    """The PUMA θ2–θ3 singularity map: Jacobians, det J and singular values on a grid."""
    robot = load("puma560")
    model, fid = robot.model, robot.frame_id()
    q0 = robot.configurations["qn"]
    axis = np.linspace(-np.pi, np.pi, size)
    Q = np.tile(q0, (size * size, 1))
    Q[:, 1], Q[:, 2] = (a.ravel() for a in np.meshgrid(axis, axis, indexing="ij"))
    has_cc = bf.find_compiler() is not None
    print(f"\npuma560 singularity map: {size} × {size} grid over θ2, θ3, others at qn")
    for backend in ("compiled", "numpy"):
        if backend == "compiled" and not has_cc:
            print("  compiled: skipped: no C compiler")
            continue
        times: dict[str, float] = {}

        def jac(backend: str = backend) -> np.ndarray:
            return bf.jacobian_batch(model, fid, Q, cache=robot.cache, backend=backend)[1]

        J = jac()
        times["Jacobians"] = best_time(jac, repeat)
        times["det J"] = best_time(lambda J=J: np.linalg.det(J), repeat)
        times["singular values (svd)"] = best_time(lambda J=J: singular_values(J), repeat)
        times["σ_min (eigvalsh JᵀJ)"] = best_time(lambda J=J: sigma_min_eigvalsh(J), repeat)

        def everything(backend: str = backend) -> tuple[np.ndarray, np.ndarray]:
            J = jac(backend)
            return np.linalg.det(J), singular_values(J)

        total = best_time(everything, repeat)
        sigma = singular_values(J)
        fast = sigma_min_eigvalsh(J)
        parts = ", ".join(f"{k} {v:.3f} s" for k, v in times.items())
        print(f"  {backend:8s}: Jacobians + det + svd {total:.3f} s ({parts})")
        print(
            f"            σ_min via eigvalsh differs from svd by ≤ "
            f"{np.max(np.abs(fast - sigma[:, -1])):.1e}; "
            f"{np.mean(sigma[:, -1] < 1e-3) * 100:.1f} % of the grid has σ_min < 1e-3"
        )


# ---------------------------------------------------------------------- main
def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 000 configurations, 3 repeats")
    parser.add_argument("--n", type=int, default=None, help="configurations (default 100 000)")
    parser.add_argument("--repeat", type=int, default=None, help="repeats (best is kept)")
    parser.add_argument("--grid", type=int, default=400, help="grid points per axis (400)")
    parser.add_argument(
        "--keep-openblas-env",
        action="store_true",
        help="keep OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE (see the docstring)",
    )
    args = parser.parse_args(argv)
    n = args.n or (10_000 if args.quick else 100_000)
    repeat = args.repeat or (3 if args.quick else 7)

    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    rtb = load_rtb()
    cc = bf.find_compiler()
    print(f"batch Jacobian + manipulability, {n} configurations, best of {repeat}, one core")
    print(
        f"  {cpu_name()}; Python {platform.python_version()}, "
        f"numpy {np.__version__}, pin {pin.__version__}, "
        f"compiler {' '.join(cc) if cc else 'none'}, "
        f"roboticstoolbox {getattr(rtb, '__version__', 'not installed')}"
    )
    if _OPENBLAS_REMOVED:
        print(f"  removed from the environment: {', '.join(_OPENBLAS_REMOVED)}")
    if rtb is None:
        print("  rtb: skipped: roboticstoolbox-python not installed (pip install -e .[bench])")
    for name in ROBOTS:
        bench_robot(name, n, repeat, rtb)
    bench_grid(args.grid, min(repeat, 3))
    return 0


if __name__ == "__main__":
    sys.exit(main())
