"""Plans a safe path over a DEM and draws, with matplotlib, the valid loiter map over the hillshade with
the path (as paper Fig. 7) and the path's altitude profile between D- and D+ (as paper Fig. 10b).

    python3 python/examples/plan_and_plot.py data/demo_alpine.tif --out pictures/
    python3 python/examples/plan_and_plot.py DEM --start X,Y --goal X,Y --seed 1 --iterations 2000

Writes loiter_map.png and profile.png into --out (nothing is shown). Start and goal default to the demo
DEM's; other DEMs need --start and --goal [m, the DEM's CRS] (an unsafe centre moves to the nearest
valid one).
"""

import argparse
import math
import pathlib
from typing import List, Optional, Tuple

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import numpy.typing as npt  # noqa: E402

import safe_terrain_planner as stp  # noqa: E402


def hillshade(heights: npt.NDArray[np.float32], cell_size: float, azimuth_deg: float = 315.0,
              altitude_deg: float = 45.0) -> npt.NDArray[np.float64]:
    """Lambertian shading of the terrain lit from the north-west, in [0, 1] (NaN stays NaN)."""
    dz_drow, dz_dcol = np.gradient(heights.astype(np.float64), cell_size)
    dz_dx, dz_dy = dz_dcol, -dz_drow  # rows run south, y north
    slope = np.arctan(np.hypot(dz_dx, dz_dy))
    aspect = np.arctan2(-dz_dx, -dz_dy)  # the downhill direction, compass-style
    azimuth, altitude = math.radians(azimuth_deg), math.radians(altitude_deg)
    shade = np.sin(altitude) * np.cos(slope) + np.cos(altitude) * np.sin(slope) * np.cos(azimuth - aspect)
    clipped: npt.NDArray[np.float64] = np.clip(shade, 0.0, 1.0)
    return clipped


def loiter(planner: stp.SafePlanner, centre: str, direction: stp.LoiterDirection) -> stp.Loiter:
    """The safe loiter about "X,Y" [m], or the nearest valid one when that centre is unsafe."""
    x, y = (float(v) for v in centre.split(","))
    try:
        return planner.make_loiter(x, y, direction)
    except stp.LoiterPlacementError as error:
        if error.nearest_valid is None:
            raise
        return error.nearest_valid


def circle(l: stp.Loiter) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    phi = np.linspace(0.0, 2.0 * math.pi, 181)
    return l.centre_x + l.radius * np.cos(phi), l.centre_y + l.radius * np.sin(phi)


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n\n")[0])
    parser.add_argument("dem")
    parser.add_argument("--out", default=".")
    parser.add_argument("--start", default="2600855,1198315", help="X,Y [m]")
    parser.add_argument("--goal", default="2603335,1195145", help="X,Y [m]")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--iterations", type=int, default=2000, help="planner iterations (repeatable)")
    parser.add_argument("--budget", type=float, default=30.0, help="seconds")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    dem = stp.read_elevation_grid(args.dem)
    band = stp.SafetyMap(dem)
    planner = stp.SafePlanner(band, stp.DubinsAirplaneLimits(), stp.PlannerOptions(seed=args.seed))
    start = loiter(planner, args.start, stp.LoiterDirection.CCW)
    goal = loiter(planner, args.goal, stp.LoiterDirection.CCW)
    result = planner.plan(start, goal, stp.PlanBudget(seconds=args.budget, max_iterations=args.iterations))
    print("status: %s, %.0f m, valid loiter centres %.1f %%" % (
        result.status.name.lower(), result.length, 100.0 * band.valid_loiter_share))
    if not result.solved:
        print(result.diagnostics.message)
        return 1

    g = dem.geometry
    west, south, east, north = g.bounds
    km = 1000.0
    extent = [0.0, (east - west) / km, 0.0, (north - south) / km]
    samples = result.path.sample(5.0)

    # The valid loiter map over the hillshade, with the path (paper Fig. 7).
    fig, ax = plt.subplots(figsize=(7.0, 6.2), dpi=110)
    ax.imshow(hillshade(dem.heights, g.cell_size), cmap="gray", vmin=-0.4, vmax=1.0, extent=extent,
              interpolation="bilinear")
    valid = np.where(band.valid_loiter_mask == 1, 1.0, np.nan)  # NaN: not drawn
    ax.imshow(valid, cmap="summer", alpha=0.45, extent=extent, interpolation="nearest")
    ax.plot((samples.x - west) / km, (samples.y - south) / km, color="crimson", linewidth=1.8, label="planned path")
    for l, name in ((start, "start"), (result.goal, "goal")):
        cx, cy = circle(l)
        ax.plot((cx - west) / km, (cy - south) / km, color="navy", linewidth=1.2)
        ax.annotate(name, ((l.centre_x - west) / km, (l.centre_y - south) / km), color="navy",
                    xytext=(6, 6), textcoords="offset points")
    ax.set_xlabel("east [km]")
    ax.set_ylabel("north [km]")
    ax.set_title("valid loiter centres (green) and a safe path, %.2f km" % (result.length / km))
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(out / "loiter_map.png")
    plt.close(fig)

    # The altitude profile between D- and D+ with the terrain below (paper Fig. 10b).
    terrain = dem.height_at_points(samples.x, samples.y)
    lower = band.min_surface_at(samples.x, samples.y)
    upper = band.max_surface_at(samples.x, samples.y)
    fig, ax = plt.subplots(figsize=(7.0, 3.2), dpi=110)
    s = samples.s / km
    ax.fill_between(s, terrain.min() - 50.0, terrain, color="saddlebrown", alpha=0.35, label="terrain below")
    ax.fill_between(s, lower, upper, color="seagreen", alpha=0.25, label="band D- .. D+")
    ax.plot(s, samples.z, color="crimson", label="path")
    ax.set_xlabel("along the path [km]")
    ax.set_ylabel("height [m]")
    ax.legend(loc="lower right", fontsize="small")
    fig.tight_layout()
    fig.savefig(out / "profile.png")
    plt.close(fig)
    print("wrote %s and %s" % (out / "loiter_map.png", out / "profile.png"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
