"""The long calls release the GIL: a second Python thread keeps running while the safety layers are
computed, shrunk and written, a terrain is made, the sampled exports are written and a plan runs. The
measure is the longest stall of the other thread during the call: about the whole call when the GIL is
held (the control below: a loop in C++ that holds it), a small part of it when released."""

import numpy as np

import safe_terrain_planner as stp
from conftest import DEMO_GOAL, DEMO_START, longest_stall


def released(call, min_duration=0.1, attempts=3):
    """call()'s result, once the other thread ran through at least half of a call: a call that holds the
    GIL never lets it; a loaded machine may stall the thread now and then, hence a few attempts."""
    seen = []
    for _ in range(attempts):
        result, duration, gap = longest_stall(call)
        assert duration >= min_duration, "the call is too short to tell (%.3f s)" % duration
        if gap < 0.5 * duration:
            return result
        seen.append((round(gap, 3), round(duration, 3)))
    raise AssertionError("the other thread stalled (s of the call's s): %s" % seen)


def test_surfaces_terrain_and_layer_files_release_the_gil(out_dir):
    wkt = stp.crs_wkt_from_definition("EPSG:2056")
    geometry = stp.GridGeometry(2600000.0, 1215000.0, 10.0, 1500, 1500, wkt)
    dem = released(lambda: stp.make_terrain(geometry, stp.AlpineTerrain(seed=2)))
    band = released(lambda: stp.SafetyMap(dem))
    assert band.valid_loiter_count > 0
    shrunk = released(lambda: band.shrunk_by(5.0), min_duration=0.05)
    assert shrunk.valid_loiter_count < band.valid_loiter_count
    files = released(lambda: stp.write_safety_layers(band, str(out_dir / "gil_layers")))
    assert len(files) == 6


def test_sampled_exports_and_planning_release_the_gil(demo_dem_path):
    dem = stp.read_elevation_grid(demo_dem_path)
    band = stp.SafetyMap(dem)
    planner = stp.SafePlanner(band)
    start, goal = planner.make_loiter(*DEMO_START), planner.make_loiter(*DEMO_GOAL)
    # RRT* refines until the budget ends; plan() wakes every 50 ms for Ctrl-C, briefly.
    result = released(lambda: planner.plan(start, goal, stp.PlanBudget(seconds=0.4)), min_duration=0.35)
    assert result.solved
    # The control: states_at loops in C++ holding the GIL, and the measure sees the other thread stall
    # for about all of it.
    arc = np.linspace(0.0, result.path.length, 1_000_000)
    _, duration, gap = longest_stall(lambda: result.path.states_at(arc))
    assert duration >= 0.1 and gap >= 0.9 * duration, (gap, duration)
    mission = stp.MissionDescription()
    mission.path, mission.start, mission.goal = result.path, start, result.goal
    transform = stp.GeodeticTransform(dem.geometry)
    step = 0.04  # [m]: some 100 000 samples of a 4 km path
    for export in (lambda: stp.path_csv(result.path, step), lambda: stp.path_kml(mission, transform, step),
                   lambda: stp.path_geojson(mission, transform, step)):
        assert len(released(export)) > 1_000_000
