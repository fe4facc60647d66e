"""Batch forward kinematics throughput: manip vs a Pinocchio loop vs Robotics Toolbox for Python.

Poses of the tool frame at 100 000 random configurations (``--quick``: 10 000), one core, for the
PUMA 560 (built-in D-H arm) and example-robot-data's Panda. Methods:

* ``manip compiled`` / ``manip numpy``: :func:`manip.kinematics.batch.fk_batch` (output allocation
  included);
* ``pinocchio loop``: a Python loop over ``pinocchio.forwardKinematics`` +
  ``updateFramePlacement`` writing each pose into an ``(N, 4, 4)`` array (the ratios are against
  this one: it returns what the others return), and the same loop that drops the poses
  (``no output``; ≈ 1.8× faster, the figure quoted in DESIGN.md);
* ``rtb ETS fkine``: Robotics Toolbox for Python's batched ``ETS.fkine(Q)`` (returns an ``SE3``
  holding N poses), and ``rtb ETS eval``, the toolbox's raw ``(N, 4, 4)`` array path underneath
  ``fkine``. The toolbox's own models are used (``rtb.models.DH.Puma560().ets()``,
  ``rtb.models.Panda().ets()``); they have the same joint structure but not exactly the same tool
  offsets, which does not change the work.

``--variants`` adds the alternatives weighed in :mod:`manip.codegen.c_emit`'s docstring: the
emitted C built with plain portable flags (``-O2``: scalar ``sin``/``cos``, no vectorised loop)
and CasADi's ``CodeGenerator`` for the same folded expressions (the trace lowered by
:mod:`manip.codegen.casadi_lower`), called from a C loop over N.

Each method reports the best of ``--repeat`` runs (``time.perf_counter``). Thread pools are
limited to one thread and the process is pinned to one CPU. ``OPENBLAS_CORETYPE`` and
``OPENBLAS_L2_SIZE`` are removed from this process's environment before numpy is imported: some
machines set them to values that slow numpy down (``--keep-openblas-env`` keeps them).

Run: ``python benchmarks/bench_fk.py [--quick] [--variants]``; the toolbox comes with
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
import ctypes  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

import manip.kinematics.batch as bf  # noqa: E402
from manip.codegen.c_emit import batch_source  # noqa: E402
from manip.codegen.trace import trace_frame  # noqa: E402
from manip.model.load import load  # noqa: E402
from manip.model.robot import Robot  # noqa: E402

ROBOTS = ("puma560", "erd:panda")
RTB_MODELS = {"puma560": ("DH", "Puma560"), "erd:panda": ("", "Panda")}


def best_rate(fn: Callable[[], Any], n: int, repeat: int) -> float:
    """Best throughput of ``repeat`` runs [configurations/s]."""
    fn()  # warm up (compilation, caches, lazy imports)
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return n / best


def pinocchio_loop(model: pin.Model, frame_id: int, Q: np.ndarray) -> np.ndarray:
    data = model.createData()
    out = np.empty((Q.shape[0], 4, 4))
    fk, update = pin.forwardKinematics, pin.updateFramePlacement
    for i in range(Q.shape[0]):
        fk(model, data, Q[i])
        out[i] = update(model, data, frame_id).homogeneous
    return out


def pinocchio_loop_discard(model: pin.Model, frame_id: int, Q: np.ndarray) -> None:
    data = model.createData()
    fk, update = pin.forwardKinematics, pin.updateFramePlacement
    for q in Q:
        fk(model, data, q)
        update(model, data, frame_id)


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
        import roboticstoolbox as rtb
    except ImportError:
        return None
    return rtb


# ---------------------------------------------------------------------- --variants
def _build(source: str, flags: list[str], workdir: Path, name: str) -> Callable[..., None]:
    cc = bf.find_compiler()
    if cc is None:
        raise RuntimeError("no C compiler")
    c_file, lib = workdir / f"{name}.c", workdir / f"{name}.so"
    c_file.write_text(source, encoding="utf-8")
    subprocess.run(
        [*cc, *flags, "-shared", "-fPIC", "-o", str(lib), str(c_file), "-lm"],
        check=True,
        capture_output=True,
    )
    fn = ctypes.CDLL(str(lib)).manip_fk_batch
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_ssize_t]
    fn.restype = None

    def run(Q: np.ndarray) -> np.ndarray:
        out = np.empty((Q.shape[0], 4, 4))
        fn(Q.ctypes.data, out.ctypes.data, Q.shape[0])
        return out

    return run


def casadi_source(trace: Any) -> str:
    """CasADi CodeGenerator code for the traced (folded) pose, plus a C loop over N around it."""
    import casadi as ca

    from manip.codegen.casadi_lower import trace_function

    f = trace_function(trace, "fk_one")  # the same folded expressions, lowered to SX
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fk_one.c"
        cwd = os.getcwd()
        os.chdir(tmp)
        try:
            gen = ca.CodeGenerator("fk_one.c", {"with_header": False})
            gen.add(f)
            gen.generate()
        finally:
            os.chdir(cwd)
        generated = path.read_text(encoding="utf-8")
    return (
        generated
        + f"""
#include <stddef.h>
void manip_fk_batch(const double *Q, double *out, ptrdiff_t n)
{{
    casadi_real w[{max(int(f.sz_w()), 1)}];
    casadi_int iw[{max(int(f.sz_iw()), 1)}];
    const casadi_real *arg[1];
    casadi_real *res[1];
    for (ptrdiff_t i = 0; i < n; ++i) {{
        arg[0] = Q + i * {trace.nq};
        res[0] = out + i * 16;
        fk_one(arg, res, iw, w, 0);
    }}
}}
"""
    )


def variants(robot: Robot, Q: np.ndarray, workdir: Path) -> dict[str, Callable[[], Any]]:
    trace = trace_frame(robot.model, robot.frame_id())
    return {
        "emitted C, -O2 (scalar)": (lambda run: lambda: run(Q))(
            _build(batch_source(trace), ["-O2"], workdir, "scalar")
        ),
        "CasADi codegen + C loop": (lambda run: lambda: run(Q))(
            _build(casadi_source(trace), ["-O3", "-march=native"], workdir, "casadi")
        ),
    }


def bench_robot(
    name: str, n: int, repeat: int, *, rtb: Any | None, with_variants: bool, workdir: Path
) -> None:
    """Time every method on one robot and print its table."""
    robot = load(name)
    model, fid = robot.model, robot.frame_id()
    Q = random_q(robot, n)
    loop_n = min(n, 50_000)  # the slow loops need fewer samples for a stable rate
    Q_loop = Q[:loop_n]
    ref = pinocchio_loop(model, fid, Q_loop)
    cc = bf.find_compiler()
    rows: list[tuple[str, float, str]] = []

    def ours(backend: str) -> Callable[[], np.ndarray]:
        return lambda: bf.fk_batch(model, fid, Q, cache=robot.cache, backend=backend)

    for backend in ("compiled", "numpy"):
        if backend == "compiled" and cc is None:
            rows.append((f"manip {backend}", float("nan"), "skipped: no C compiler"))
            continue
        run = ours(backend)
        err = float(np.max(np.abs(run()[:loop_n] - ref)))
        rows.append((f"manip {backend}", best_rate(run, n, repeat), f"max |Δ| {err:.1e}"))

    loop_rate = best_rate(lambda: pinocchio_loop(model, fid, Q_loop), loop_n, repeat)
    rows.append(("pinocchio loop", loop_rate, "forwardKinematics + updateFramePlacement"))
    rate = best_rate(lambda: pinocchio_loop_discard(model, fid, Q_loop), loop_n, repeat)
    rows.append(("pinocchio loop, no output", rate, "the same, poses not copied out"))

    rtb_rate = float("nan")
    if rtb is not None:
        module, cls = RTB_MODELS[name]
        factory = getattr(getattr(rtb.models, module) if module else rtb.models, cls)
        ets = factory().ets()
        Q_rtb = Q[:, : ets.n]
        rtb_rate = best_rate(lambda: ets.fkine(Q_rtb), n, repeat)
        rows.append(("rtb ETS fkine", rtb_rate, "returns an SE3 of N poses"))
        rate = best_rate(lambda: ets.eval(Q_rtb), n, repeat)
        rows.append(("rtb ETS eval", rate, "raw (N, 4, 4) array under fkine"))
    else:
        rows.append(("rtb ETS fkine", float("nan"), "skipped: not installed"))

    if with_variants and cc is not None:
        for label, fn in variants(robot, Q, workdir).items():
            note = "alternative (see manip.codegen.c_emit)"
            rows.append((label, best_rate(fn, n, repeat), note))

    print(f"\n{name} (nq = {robot.nq}, frame {robot.tool_frame!r})")
    print(f"  {'method':26s} {'configs/s':>12s} {'× pin loop':>10s} {'× rtb fkine':>11s}  note")
    for label, rate, note in rows:
        known = rate == rate  # not NaN
        vs_loop = f"{rate / loop_rate:10.1f}" if known else f"{'-':>10s}"
        mine = not label.startswith(("pinocchio", "rtb"))
        vs_rtb = f"{rate / rtb_rate:11.1f}" if mine and known and rtb_rate == rtb_rate else " " * 11
        shown = f"{rate / 1e6:8.2f} M/s" if known else f"{'-':>12s}"
        print(f"  {label:26s} {shown} {vs_loop} {vs_rtb}  {note}")


# ---------------------------------------------------------------------- main
def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 000 configurations, 3 repeats")
    parser.add_argument("--n", type=int, default=None, help="configurations (default 100 000)")
    parser.add_argument("--repeat", type=int, default=None, help="repeats (best is kept)")
    parser.add_argument("--variants", action="store_true", help="also time design alternatives")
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
    print(f"batch FK throughput, {n} configurations, best of {repeat}, one core")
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

    with tempfile.TemporaryDirectory(prefix="bench_fk_") as tmp:
        for name in ROBOTS:
            bench_robot(name, n, repeat, rtb=rtb, with_variants=args.variants, workdir=Path(tmp))
    return 0


if __name__ == "__main__":
    sys.exit(main())
