"""Where the PUMA 560 loses dexterity, with the maps and the numbers that matter.

Run: ``python studies/puma560_singularities.py [OUTPUT_FOLDER]``
(default ``out/puma560_singularities``).

1. The three singularities of a spherical-wrist arm, located exactly on this table: wrist
   (θ5 = 0), elbow (the wrist centre in the plane of axes 2 and 3) and shoulder (the wrist centre
   on the cylinder of radius d3 around axis 1), each classified boundary or interior.
2. Maps over (θ2, θ3) and (θ4, θ5) with the singular curves bisected to 1e-12 rad (PNG + JSON).
3. How much of the joint space is close to a singularity (200 000 samples).
4. The nearest singularity from the nominal pose, and the manipulability ellipsoids there.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

import manip
from manip.description import catalog
from manip.io import write_png
from manip.render.figures import singularity_map_figure
from manip.singularity import (
    analyse,
    distribution,
    ellipsoids,
    nearest_singularity,
    singularity_map,
    wrist_centre,
    wrist_factors,
)


def deg(x: float) -> str:
    return f"{math.degrees(x):+.4f}°"


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    robot = manip.load("puma560")
    a3, d3, d4 = catalog.PUMA560_A3, catalog.PUMA560_D3, catalog.PUMA560_D4
    qn = robot.configuration("qn")
    print("PUMA 560 (Craig's table, a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m)")
    print(f"nominal pose qn = {np.degrees(qn).round(1).tolist()} deg\n")

    print("1. The named singularities, located by root finding on their factors")
    q = qn.copy()
    q[4] = 0.0
    s = analyse(robot, q)
    print(
        f"   wrist    θ5 = 0: rank {s.measures.rank}/6, kinds {s.kinds}; joints 4 and 6 turn "
        f"against each other: null motion {np.round(s.null_motions[0], 4).tolist()}"
    )
    for guess, label in ((-math.pi / 2, "stretched"), (math.pi / 2, "folded")):
        q = qn.copy()

        def elbow(t3: float, q: np.ndarray = q) -> float:
            q[2] = t3
            return wrist_factors(robot, q)["elbow"]

        q[2] = brentq(elbow, guess - 0.3, guess + 0.3, xtol=1e-15)
        s = analyse(robot, q)
        print(
            f"   elbow    {label:<9} θ3 = {deg(q[2])} (= ±90° + atan(a3/d4) = "
            f"{deg(guess + math.atan2(a3, d4))}), kinds {s.kinds}, σ_min {s.measures.sigma_min:.1e}"
        )
    q = qn.copy()

    def shoulder(t2: float) -> float:
        q[1] = t2
        return wrist_factors(robot, q)["shoulder"]

    grid = np.linspace(robot.lower[1], robot.upper[1], 721)
    values = np.array([shoulder(t) for t in grid])
    k = int(np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))[0])
    q[1] = brentq(shoulder, grid[k], grid[k + 1], xtol=1e-15)
    w = wrist_centre(robot, q)
    s = analyse(robot, q)
    print(
        f"   shoulder θ2 = {deg(q[1])}: wrist centre {math.hypot(w[0], w[1]):.6f} m from axis 1 "
        f"(= d3 = {d3} m, the closest it can get), kinds {s.kinds}"
    )

    print("\n2. Maps (singular curves bisected to 1e-12 rad)")
    for joints, name in (((1, 2), "theta2_theta3"), ((3, 4), "theta4_theta5")):
        start = time.perf_counter()
        smap = singularity_map(robot, joints, resolution=400, q_fixed=qn)
        elapsed = time.perf_counter() - start
        write_png(singularity_map_figure(smap), out / f"{name}.png", force=True)
        smap.save_json(out / f"{name}.json", force=True)
        ic = smap.values["inverse_condition"]
        print(
            f"   {smap.joint_names[0]} × {smap.joint_names[1]}: 400 × 400 in {elapsed:.2f} s, "
            f"{len(smap.curves)} singular curve(s), inverse condition median {np.median(ic):.3f}, "
            f"max {ic.max():.3f} -> {out / (name + '.png')}"
        )

    print("\n3. The whole joint space (200 000 configurations uniform in the limits, seed 0)")
    d = distribution(robot, samples=200_000, seed=0, near_tol=0.01)
    p = d.percentiles
    print(
        f"   inverse condition σ_min/σ_max: median {p['inverse_condition']['50']:.4f}, "
        f"95th percentile {p['inverse_condition']['95']:.4f}, "
        f"max {p['inverse_condition']['100']:.4f}"
    )
    print(
        f"   manipulability: median {p['manipulability']['50']:.4f}, "
        f"max {p['manipulability']['100']:.4f}"
    )
    print(f"   {100 * d.fraction_near:.2f} % of configurations have σ_min/σ_max < 0.01")
    near_wrist = float(
        np.mean(
            np.abs(
                np.sin(
                    np.random.default_rng(0).uniform(robot.lower, robot.upper, size=(200_000, 6))[
                        :, 4
                    ]
                )
            )
            < 0.05
        )
    )
    print(
        f"   for comparison, |sin θ5| < 0.05 (near the wrist singularity) for "
        f"{100 * near_wrist:.2f} % of the same samples"
    )

    print("\n4. From the nominal pose")
    found = nearest_singularity(robot, qn)
    print(
        f"   nearest singular configuration found: {np.degrees(found.q).round(4).tolist()} deg, "
        f"{found.distance:.4f} rad away, kinds {found.report.kinds}"
    )
    vel, force = ellipsoids(robot, qn, task="position")
    print(
        f"   velocity ellipsoid radii (position task) {np.round(vel.radii, 4).tolist()} "
        f"m/s per rad/s; force ellipsoid radii {np.round(force.radii, 4).tolist()} N per N·m"
    )
    print(
        f"   the tool moves slowest (and pushes hardest) along "
        f"{np.round(vel.axes[:, -1], 4).tolist()}"
    )


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/puma560_singularities"))
