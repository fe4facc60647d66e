"""PUMA 560 vs UR5 vs Panda: how far they reach, how much space they cover, where each is best.

Run: ``python studies/workspace_comparison.py [OUTPUT_FOLDER] [--quick]``
(default ``out/workspace_comparison``; ``--quick`` uses 10× fewer samples).

The three built-in D-H arms, each moved so that its shoulder (where joint 2's axis meets joint
1's) is at the origin, so reach and height are measured from the shoulder as data sheets do.
The frames compared are the catalog tool frames: the PUMA's wrist centre (frame {6}), the UR5's
and the Panda's flanges.

1. Reach and volume: 10 M configurations each into a 2 cm voxel map (volume with its
   convergence, hull, extents, manipulability).
2. Dexterity: a 5 cm reachability index over 100 equal-area approach directions (50 M
   configurations each): the dexterous volume (every direction reached) and how the index is
   distributed.
3. Where each arm is best: the maps folded into side views (distance from axis 1 × height above
   the shoulder; the arms are nearly symmetric about axis 1), and per cell the arm with the
   highest reachability index (ties within 0.02 broken by the mean manipulability), and the arm
   with the highest mean manipulability.
4. Self-collision: the share of each joint space in collision with the generated collision
   proxies, and the volume left (5 cm, 500 000 configurations); the Panda's meshes from
   example-robot-data for comparison.

Writes a JSON summary and PNG figures into the output folder.
"""

from __future__ import annotations

import dataclasses
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

import manip
from manip.description import catalog
from manip.model.robot import Robot
from manip.render import figures as plots
from manip.spatial import translation
from manip.workspace import WorkspaceResult, compute_workspace

ARMS = (("PUMA 560", "puma560"), ("UR5", "ur5"), ("Panda", "panda"))

#: Side-view bins [m]: distance from axis 1 and height above the shoulder.
RHO_EDGES = np.arange(0.0, 1.0001, 0.05)
Z_EDGES = np.arange(-1.0, 1.1001, 0.05)


def shoulder_height(name: str) -> float:
    """Height of joint 2's origin above the base at the zero configuration [m]."""
    import pinocchio as pin

    robot = manip.load(name)
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, pin.neutral(robot.model))
    return float(data.oMi[2].translation[2])


def at_shoulder(name: str) -> Robot:
    """The catalog arm with its base transform lowered so that the shoulder is the origin."""
    entry = catalog.arm(name)
    h = shoulder_height(name)
    table = dataclasses.replace(entry.table, base=translation([0.0, 0.0, -h]) @ entry.table.base)
    return manip.from_dh(table, configurations=entry.configurations, source=name)


def side_view(res: WorkspaceResult, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Mean of a per-cell map over the occupied cells in each (distance, height) bin."""
    cells = res.voxel_centres()
    values = res.quantity(name)[res.occupied]
    rho = np.hypot(cells[:, 0], cells[:, 1])
    z = cells[:, 2]
    total, _, _ = np.histogram2d(rho, z, [RHO_EDGES, Z_EDGES], weights=values)
    count, _, _ = np.histogram2d(rho, z, [RHO_EDGES, Z_EDGES])
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = total / count
    mean[count == 0] = np.nan
    return mean.T, count.T  # image[j, i]: height j, distance i


def ring_volume() -> np.ndarray:
    """Volume of revolution of each side-view bin about axis 1 [m³], ``image[j, i]``."""
    r0, r1 = RHO_EDGES[:-1], RHO_EDGES[1:]
    dz = np.diff(Z_EDGES)
    return np.outer(dz, math.pi * (r1**2 - r0**2))


def weighted_quartiles(values: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """25th, 50th and 75th percentiles of ``values`` weighted by ``weights``."""
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    cumulative /= cumulative[-1]
    return values[order][np.searchsorted(cumulative, [0.25, 0.5, 0.75])]


def table_row(cells: list[str], widths: list[int]) -> str:
    return "  " + " ".join(
        c.rjust(w) if k else c.ljust(w) for k, (c, w) in enumerate(zip(cells, widths))
    )


def save(fig: object, path: Path) -> None:
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=110)  # type: ignore[attr-defined]
    plt.close(fig)  # type: ignore[arg-type]


def main(out: Path, quick: bool = False) -> None:
    out.mkdir(parents=True, exist_ok=True)
    scale = 10 if quick else 1
    n_map, n_reach, n_coll = 10_000_000 // scale, 50_000_000 // scale, 500_000 // scale
    robots = {label: at_shoulder(name) for label, name in ARMS}
    summary: dict[str, dict[str, object]] = {label: {} for label, _ in ARMS}

    print(f"1. Reach and volume: {n_map:,} configurations each, 2 cm voxels, seed 0")
    maps: dict[str, WorkspaceResult] = {}
    for label, robot in robots.items():
        start = time.perf_counter()
        maps[label] = compute_workspace(robot, samples=n_map, resolution=0.02)
        maps[label].timing["wall"] = time.perf_counter() - start
    widths = [9, 9, 9, 13, 10, 10, 9, 11, 9, 8]
    print(
        table_row(
            [
                "arm",
                "reach",
                "min",
                "height",
                "volume",
                "hull",
                "fill",
                "Δ N/2→N",
                "mean w",
                "time",
            ],
            widths,
        )
    )
    print(table_row(["", "[m]", "[m]", "[m]", "[m³]", "[m³]", "", "", "[m³]", "[s]"], widths))
    for label, res in maps.items():
        ext = res.extents
        fill = res.volume / (4 / 3 * math.pi * res.max_reach**3)
        conv = res.convergence
        mean_w = res.to_dict()["summary"]["manipulability_mean_mean"]
        print(
            table_row(
                [
                    label,
                    f"{res.max_reach:.3f}",
                    f"{res.min_reach:.3f}",
                    f"{ext['z_min']:+.2f}…{ext['z_max']:+.2f}",
                    f"{res.volume:.3f}",
                    f"{res.hull_volume:.3f}",
                    f"{fill:.2f}",
                    f"{conv.samples_change:+.1%}" if conv and conv.samples_change else "-",
                    f"{mean_w:.4f}",
                    f"{res.timing['wall']:.1f}",
                ],
                widths,
            )
        )
        summary[label].update(
            {
                "max_reach": res.max_reach,
                "min_reach": res.min_reach,
                "extents": res.extents,
                "volume": res.volume,
                "hull_volume": res.hull_volume,
                "fill_of_reach_sphere": fill,
                "samples_change": conv.samples_change if conv else None,
                "resolution_change": conv.resolution_change if conv else None,
                "manipulability_mean": mean_w,
            }
        )
    print(
        "   fill = volume / (4/3 π reach³). Δ N/2→N: change of the volume over the last doubling"
        " of the samples.\n   mean w: manipulability √det(J Jᵀ) of the full 6 × n Jacobian,"
        " averaged over the voxels (same units for all three)."
    )

    print(f"\n2. Dexterity: {n_reach:,} configurations each, 5 cm voxels, 100 approach directions")
    reach: dict[str, WorkspaceResult] = {}
    for label, robot in robots.items():
        reach[label] = compute_workspace(
            robot, samples=n_reach, resolution=0.05, orientation_bins=100, manipulability=False
        )
    widths = [9, 11, 12, 12, 12, 14]
    print(
        table_row(
            ["arm", "volume", "dexterous", "index ≥ 0.9", "mean index", "index N/2→N"], widths
        )
    )
    print(table_row(["", "[m³]", "[m³]", "[m³]", "", ""], widths))
    for label, res in reach.items():
        occ = res.occupied
        index = res.reachability[occ]
        high = int(np.count_nonzero(index >= 0.9)) * res.grid.cell
        rows = res.convergence.by_samples if res.convergence else []
        trend = (
            f"{rows[-2].mean_index:.3f}→{rows[-1].mean_index:.3f}"
            if len(rows) >= 2 and rows[-1].mean_index is not None
            else "-"
        )
        print(
            table_row(
                [
                    label,
                    f"{res.volume:.3f}",
                    f"{res.dexterous_volume:.3f}",
                    f"{high:.3f}",
                    f"{float(index.mean()):.3f}",
                    trend,
                ],
                widths,
            )
        )
        summary[label].update(
            {
                "dexterous_volume": res.dexterous_volume,
                "volume_index_at_least_0.9": high,
                "mean_reachability_index": float(index.mean()),
                "orientation_bins": res.orientation,
            }
        )
    print(
        "   dexterous: every one of the 100 approach-direction cells (≈ 20° a side) reached in"
        " the voxel.\n   The index still rises with samples (last column): the dexterous"
        " volumes are lower bounds."
    )

    print("\n3. Where each arm is best (side view: distance from axis 1 × height above shoulder)")
    labels = [label for label, _ in ARMS]
    index_views = [side_view(reach[k], "reachability")[0] for k in labels]
    manip_views = [side_view(maps[k], "manipulability_mean")[0] for k in labels]
    stack_i = np.stack([np.nan_to_num(v, nan=-1.0) for v in index_views])
    stack_w = np.stack([np.nan_to_num(v, nan=0.0) for v in manip_views])
    w_scale = max(float(stack_w.max()), 1e-12)
    score = np.floor(stack_i * 50) + stack_w / w_scale * 0.5  # index to 0.02, then manipulability
    best = np.argmax(score, axis=0)
    best[np.all(stack_i < 0, axis=0)] = -1
    ring = ring_volume()
    extent = (RHO_EDGES[0], RHO_EDGES[-1], Z_EDGES[0], Z_EDGES[-1])
    best_w = np.argmax(np.where(stack_i >= 0, stack_w, -1.0), axis=0)
    best_w[np.all(stack_i < 0, axis=0)] = -1
    for title, winner, key in (
        ("highest reachability index (then manipulability)", best, "best_index"),
        ("highest mean manipulability", best_w, "best_manipulability"),
    ):
        print(f"   {title}:")
        for k, label in enumerate(labels):
            mask = winner == k
            volume = float(ring[mask].sum())
            summary[label][f"{key}_volume"] = volume
            if not mask.any():
                print(f"     {label:9s} nowhere")
                continue
            j, i = np.nonzero(mask)
            weight = ring[mask]  # medians weighted by the volume each side-view cell stands for
            rho_c = 0.5 * (RHO_EDGES[i] + RHO_EDGES[i + 1])
            z_c = 0.5 * (Z_EDGES[j] + Z_EDGES[j + 1])
            rq = weighted_quartiles(rho_c, weight)
            zq = weighted_quartiles(z_c, weight)
            print(
                f"     {label:9s} {volume:6.3f} m³ of revolution, distance {rq[1]:.2f} m "
                f"({rq[0]:.2f}…{rq[2]:.2f}), height {zq[1]:+.2f} m ({zq[0]:+.2f}…{zq[2]:+.2f})"
            )
    print("     (medians, quartiles in brackets)")
    only = []
    for k, label in enumerate(labels):
        reached = stack_i[k] >= 0
        others = np.any(np.delete(stack_i, k, axis=0) >= 0, axis=0)
        only.append(float(ring[reached & ~others].sum()))
        summary[label]["only_this_arm_reaches"] = only[-1]
    print(
        "   reached by this arm alone: "
        + ", ".join(f"{label} {v:.3f} m³" for label, v in zip(labels, only))
    )
    save(
        plots.workspace_profiles_figure(labels, index_views, extent, "mean reachability index"),
        out / "side_reachability.png",
    )
    save(
        plots.workspace_profiles_figure(
            labels, manip_views, extent, "mean manipulability", vmin=None, vmax=None
        ),
        out / "side_manipulability.png",
    )
    save(
        plots.best_of_figure(
            labels, best, extent, "highest reachability index (then manipulability)"
        ),
        out / "best_arm.png",
    )
    save(
        plots.best_of_figure(labels, best_w, extent, "highest mean manipulability"),
        out / "best_arm_manipulability.png",
    )

    print(
        f"\n4. Self-collision with the collision proxies (5 cm, ≈ {n_coll:,} kept configurations)"
    )
    widths = [22, 10, 12, 12, 10]
    print(table_row(["arm (geometry)", "colliding", "volume", "free volume", "kept"], widths))
    cases = [(label, manip.load(name), "D-H proxies") for label, name in ARMS]
    cases.append(("Panda", manip.load("erd:panda", tool_frame="panda_link8"), "meshes"))
    for label, robot, geometry in cases:
        n = n_coll if geometry != "meshes" else max(n_coll // 2, 1000)
        common = {"resolution": 0.05, "manipulability": False, "convergence": False}
        pilot = compute_workspace(robot, samples=20_000, self_collision=True, seed=1, **common)
        share = pilot.rejected["self_collision"] / pilot.samples
        # Draw enough that the filtered run keeps about as many samples as the full one: the
        # same density, so the volumes differ by what collides, not by undersampling.
        full = compute_workspace(robot, samples=n, **common)
        free = compute_workspace(
            robot, samples=round(n / max(1.0 - share, 0.05)), self_collision=True, **common
        )
        share = free.rejected["self_collision"] / free.samples
        print(
            table_row(
                [
                    f"{label} ({geometry})",
                    f"{share:.1%}",
                    f"{full.volume:.3f}",
                    f"{free.volume:.3f}",
                    f"{free.volume / full.volume:.1%}",
                ],
                widths,
            )
        )
        key = geometry.replace(" ", "_").replace("-", "")
        summary[label][f"self_collision_share_{key}"] = share
        summary[label][f"free_volume_fraction_{key}"] = free.volume / full.volume
    print(
        "   Catalog arms in their own base frames (the PUMA's is at the shoulder); the meshes"
        " Panda's frame is its flange.\n   The generated D-H proxies are built to touch only"
        " where the real arm would (catalog UR5 and Panda within 4 points of their meshes'"
        " shares);\n   the PUMA's stops exclude every self-collision of its geometry."
    )

    save(
        plots.manipulability_histogram_figure([maps[k] for k in labels]), out / "manipulability.png"
    )
    save(plots.workspace_convergence_figure([maps[k] for k in labels]), out / "convergence.png")
    for label in labels:
        slug = label.lower().replace(" ", "")
        save(
            plots.workspace_sections_figure(reach[label], "reachability"), out / f"{slug}_reach.png"
        )
        save(plots.workspace_points_figure(maps[label]), out / f"{slug}_points.png")
    (out / "summary.json").write_text(
        json.dumps(
            {
                "arms": summary,
                "maps": {k: maps[k].to_dict() for k in labels},
                "reachability": {k: reach[k].to_dict() for k in labels},
            },
            indent=1,
            default=float,
        )
        + "\n",
        encoding="utf-8",
    )
    print(f"\nfigures and summary.json in {out}/")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    main(Path(args[0]) if args else Path("out/workspace_comparison"), quick="--quick" in sys.argv)
