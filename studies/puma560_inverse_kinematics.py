"""PUMA 560 inverse kinematics: one pose and its eight solutions, and how many exist where.

Run: ``python studies/puma560_inverse_kinematics.py [OUTPUT_FOLDER]``
(default ``out/puma560_inverse_kinematics``).

1. A pose in front of the arm, its closed-form solutions (Pieper's method from the D-H table,
   Craig ch. 4), each checked by FK, and the same set found numerically by multistart.
2. How many solutions there are across the workspace: for 2 000 random reachable poses, with and
   without the joint limits; and over a vertical plane through the shoulder with the tool
   pointing down, as a map (PNG).
3. The three solvers on the same 500 targets: success and time.
"""

from __future__ import annotations

import math
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

import manip
from manip import ik
from manip.ik.analytic import analytic_solutions
from manip.kinematics import fk, fk_batch
from manip.render.figures import pyplot
from manip.spatial import rot_x, transform


def describe(robot: manip.Robot, q: np.ndarray) -> str:
    """The branch as the signs of the signed distances to the shoulder, elbow and wrist
    singularities (each sign flips when the arm passes through that singularity)."""
    from manip.singularity import wrist_factors

    f = wrist_factors(robot, q)
    return " ".join(f"{k} {'+' if f[k] >= 0 else '−'}" for k in ("shoulder", "elbow", "wrist"))


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    robot = manip.load("puma560")
    q_true = np.radians([20.0, -40.0, 10.0, 30.0, 50.0, -20.0])
    T = fk(robot, q_true)
    print("PUMA 560, target = FK of q = (20, −40, 10, 30, 50, −20)°:")
    print(f"  position {np.round(T[:3, 3], 4).tolist()} m")
    every = analytic_solutions(robot, T, within_limits=False)
    inside = analytic_solutions(robot, T, within_limits=True)
    print(f"\n1. {len(every)} closed-form solutions ({len(inside)} inside the joint limits):")
    print(
        f"  {'#':>2}  {'θ1':>8} {'θ2':>8} {'θ3':>8} {'θ4':>8} {'θ5':>8} {'θ6':>8}   "
        "FK error [m]   branch            limits"
    )
    for k, q in enumerate(every, 1):
        err = np.linalg.norm(fk(robot, q, limits="ignore")[:3, 3] - T[:3, 3])
        ok = "inside" if robot.limit_violation(q) == "" else "outside"
        angles = " ".join(f"{v:8.2f}" for v in np.degrees(q))
        print(f"  {k:>2}  {angles}   {err:.1e}       {describe(robot, q)}  {ok}")
    numeric = ik.solve_all(robot, T, starts=400)
    print(
        f"  multistart (400 starts, inside the limits) found {len(numeric.solutions)} distinct "
        f"solutions in {1e3 * numeric.time:.1f} ms; the closed form has {len(inside)}"
    )

    print("\n2. Solution counts over 2 000 random reachable poses (seed 0):")
    rng = np.random.default_rng(0)
    Q = rng.uniform(robot.lower, robot.upper, size=(2000, 6))
    Ts = fk_batch(robot, Q)
    counts_all = Counter(len(analytic_solutions(robot, Tk, within_limits=False)) for Tk in Ts)
    counts_in = Counter(len(analytic_solutions(robot, Tk, within_limits=True)) for Tk in Ts)
    print(f"  ignoring the limits: {dict(sorted(counts_all.items()))}")
    print(f"  inside the limits:   {dict(sorted(counts_in.items()))}")

    # Map: tool pointing straight down, positions on the x–z plane at y = d3.
    xs = np.linspace(-0.9, 0.9, 91)
    zs = np.linspace(-0.9, 0.9, 91)
    down = transform(rot_x(math.pi))
    counts = np.zeros((len(zs), len(xs)))
    for i, z in enumerate(zs):
        for j, x in enumerate(xs):
            Tk = down.copy()
            Tk[:3, 3] = (x, 0.15005, z)
            counts[i, j] = len(analytic_solutions(robot, Tk, within_limits=True))
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.2, 5.2), layout="constrained")
    mesh = ax.imshow(
        counts,
        origin="lower",
        extent=(xs[0], xs[-1], zs[0], zs[-1]),
        cmap=plt.get_cmap("viridis", 9),
        vmin=-0.5,
        vmax=8.5,
    )
    fig.colorbar(mesh, ax=ax, ticks=range(9), label="IK solutions inside the limits")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("PUMA 560: solutions with the tool pointing down, y = d3", fontsize=10)
    path = out / "solution_counts.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    reached = counts[counts > 0]
    print(
        f"  map with the tool pointing down, y = d3: {int((counts > 0).sum())} of {counts.size} "
        f"positions reachable, median {np.median(reached):.0f} solutions there -> {path}"
    )

    print("\n3. The solvers on 500 of those targets (tolerance 1e-6 m / rad):")
    for solver in ("fast", "analytic", "casadi"):
        ok, times = 0, []
        for Tk in Ts[:500]:
            start = time.perf_counter()
            res = ik.solve(robot, Tk, solver=solver)
            times.append(time.perf_counter() - start)
            ok += res.success
        print(
            f"  {solver:<9} {100 * ok / 500:6.2f} % solved, median {1e3 * np.median(times):.3f} ms"
        )


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/puma560_inverse_kinematics"))
