"""SafePlanner and PlanResult: the path equals the one `stp plan` writes, the any-time callback,
cancellation from another thread and flat memory (the GIL: test_gil.py)."""

import json
import math
import threading
import time

import numpy as np
import pytest

import safe_terrain_planner as stp
from conftest import DEMO_GOAL, DEMO_START, plan_like_the_cli

KINDS = {
    "left_arc": stp.DubinsSegmentKind.LEFT_ARC,
    "right_arc": stp.DubinsSegmentKind.RIGHT_ARC,
    "straight": stp.DubinsSegmentKind.STRAIGHT,
    "helix": stp.DubinsSegmentKind.HELIX,
}


@pytest.fixture(scope="module")
def demo_band(demo_dem_path):
    return stp.SafetyMap(stp.read_elevation_grid(demo_dem_path))


def close(a, b, rel=1e-12):
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def segment_state(segment, s):
    """DubinsSegment's state at s, written out from its definition (paper Eq. 2)."""
    start = segment["start"]
    g, k = segment["flight_path_angle"], segment["curvature"]
    h = s * math.cos(g)
    z = start["z"] + s * math.sin(g)
    if k == 0.0:
        return start["x"] + h * math.cos(start["heading"]), start["y"] + h * math.sin(start["heading"]), z
    heading = start["heading"] + k * h
    r = 1.0 / k
    return (start["x"] + r * (math.sin(heading) - math.sin(start["heading"])),
            start["y"] - r * (math.cos(heading) - math.cos(start["heading"])), z)


def test_the_path_is_the_one_stp_plan_writes(demo_band, cli_plan_dir):
    written = json.loads((cli_plan_dir / "path.json").read_text())
    planner, start, result = plan_like_the_cli(demo_band)
    goal = planner.make_loiter(*DEMO_GOAL)
    assert result.status == stp.PlanStatus.SOLVED and result.solved
    assert result.audit.passed and result.audit.violations == []

    path = result.path
    assert close(path.length, written["path"]["length"]) and close(result.length, path.length)
    segments = written["path"]["segments"]
    assert path.segment_count == len(segments) > 0
    for mine, theirs in zip(path.segments, segments):
        assert mine.kind == KINDS[theirs["kind"]]
        for field in ("x", "y", "z", "heading"):
            assert close(getattr(mine.start, field), theirs["start"][field]), field
        assert close(mine.length, theirs["length"])
        assert close(mine.curvature, theirs["curvature"])
        assert close(mine.flight_path_angle, theirs["flight_path_angle"])
    for key, loiter in (("start_loiter", start), ("goal_loiter", result.goal)):
        assert close(written[key]["centre_x"], loiter.centre_x) and close(written[key]["altitude"], loiter.altitude)
        assert written[key]["direction"] == ("cw" if loiter.direction == stp.LoiterDirection.CW else "ccw")

    # Dense samples of the exact path against the written segments.
    s = np.linspace(0.0, path.length, 997)
    states = path.states_at(s)
    for i in range(len(s)):
        index = path.segment_index_at(s[i])
        x, y, z = segment_state(segments[index], s[i] - path.segment_start(index))
        assert close(states.x[i], x) and close(states.y[i], y) and close(states.z[i], z)
        assert states.curvature[i] == segments[index]["curvature"]
        assert states.flight_path_angle[i] == segments[index]["flight_path_angle"]
    samples = path.sample(10.0)
    assert samples.s[0] == 0.0 and samples.s[-1] == path.length
    assert np.all(np.diff(samples.s) > 0.0) and np.all(np.diff(samples.s) <= 10.0 + 1e-9)
    assert samples.segment.dtype == np.int64 and samples.segment[-1] == path.segment_count - 1
    first = path.start_state
    assert (samples.x[0], samples.y[0], samples.z[0], samples.heading[0]) == tuple(first)

    # The rest of the result.
    assert result.planner == "rrtstar" and result.iterations is not None
    assert isinstance(result.start, stp.Loiter) and result.start.centre_x == start.centre_x
    assert result.goal.centre_x == goal.centre_x
    assert 0.0 < result.time_to_first_solution <= result.planning_time
    assert result.improvements >= 1
    assert result.audit.min_lower_margin > 0.0 and result.audit.min_upper_margin > 0.0
    assert isinstance(result.diagnostics.message, str)
    assert result.diagnostics.horizontal_distance == pytest.approx(math.dist(DEMO_START, DEMO_GOAL), abs=1e-6)


def small_problem():
    """A valley 2 km long on which the planner finds its first path at once."""
    dem = stp.make_terrain(stp.GridGeometry(0.0, 2000.0, 10.0, 60, 200), stp.VValley(side_slope=math.radians(10)))
    band = stp.SafetyMap(dem)
    planner = stp.SafePlanner(band)
    start = stp.nearest_valid_loiter(band, 300.0, 1700.0, stp.LoiterDirection.CW)
    goal = stp.nearest_valid_loiter(band, 300.0, 300.0)
    return planner, start, goal


def test_the_callback_sees_every_improvement(demo_band):
    planner = stp.SafePlanner(demo_band, options=stp.PlannerOptions(seed=2))
    start = planner.make_loiter(*DEMO_START)
    goal = planner.make_loiter(*DEMO_GOAL)
    seen = []

    def on_improved(path, length):
        assert isinstance(path, stp.FlightPath) and path.length == length
        seen.append(length)

    result = planner.plan(start, goal, stp.PlanBudget(seconds=60.0, max_iterations=400),
                          on_improved_solution=on_improved)
    assert result.solved
    assert len(seen) == result.improvements >= 1
    assert all(b < a for a, b in zip(seen, seen[1:]))
    assert seen[-1] == result.length


def test_an_exception_in_the_callback_stops_planning_and_is_raised(demo_band):
    planner = stp.SafePlanner(demo_band)
    start, goal = planner.make_loiter(*DEMO_START), planner.make_loiter(*DEMO_GOAL)

    class Enough(Exception):
        pass

    def on_improved(path, length):
        raise Enough(length)

    began = time.monotonic()
    with pytest.raises(Enough):
        planner.plan(start, goal, stp.PlanBudget(seconds=30.0), on_improved_solution=on_improved)
    assert time.monotonic() - began < 10.0  # cancelled, not run to the 30 s budget


def test_cancellation_from_another_python_thread(demo_band):
    planner = stp.SafePlanner(demo_band)
    start, goal = planner.make_loiter(*DEMO_START), planner.make_loiter(*DEMO_GOAL)
    token = stp.CancellationToken()
    timer = threading.Timer(0.3, token.cancel)
    timer.start()
    result = planner.plan(start, goal, stp.PlanBudget(seconds=60.0), cancellation=token)
    timer.join()
    assert token.cancelled
    assert result.status in (stp.PlanStatus.SOLVED, stp.PlanStatus.CANCELLED)
    assert 0.25 <= result.planning_time < 5.0  # the timer started just before plan()
    # A token cancelled before the query stops it at once.
    result = planner.plan(start, goal, stp.PlanBudget(seconds=60.0), cancellation=token)
    assert result.status == stp.PlanStatus.CANCELLED and result.planning_time < 1.0 and not result.solved


def test_ctrl_c_cancels_planning_and_raises_keyboard_interrupt(demo_band):
    import _thread

    planner = stp.SafePlanner(demo_band)
    start, goal = planner.make_loiter(*DEMO_START), planner.make_loiter(*DEMO_GOAL)
    timer = threading.Timer(0.3, _thread.interrupt_main)  # as SIGINT would
    began = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        planner.plan(start, goal, stp.PlanBudget(seconds=30.0))
    timer.join()
    assert 0.3 <= time.monotonic() - began < 5.0


def test_replanning_from_a_state_on_the_path():
    planner, start, goal = small_problem()
    first = planner.plan(start, goal, stp.PlanBudget(seconds=5.0, max_iterations=50))
    assert first.solved
    state = first.path.state_at(first.path.length / 3.0)
    again = planner.plan(state, first.goal, stp.PlanBudget(seconds=5.0, max_iterations=50))
    assert again.solved and isinstance(again.start, stp.DubinsState) and again.start == state
    assert again.path.start_state.x == pytest.approx(state.x, abs=1e-6)


def test_planner_options_and_refusals():
    planner, start, goal = small_problem()
    assert stp.SafePlanner.available_planners() == ["rrtstar", "rrtstar-unseeded", "rrtconnect", "rrt"]
    for name in stp.SafePlanner.available_planners():
        options = stp.PlannerOptions(planner=name, seed=4)
        assert options.planner == name
        other = stp.SafePlanner(stp.SafetyMap(stp.make_terrain(
            stp.GridGeometry(0.0, 2000.0, 10.0, 60, 200), stp.VValley(side_slope=math.radians(10)))),
            options=options)
        result = other.plan(start, goal, stp.PlanBudget(seconds=10.0, max_iterations=200))
        assert result.solved and result.planner == name, name
    with pytest.raises(stp.InvalidArgumentError, match="unknown planner 'bit'"):
        stp.PlannerOptions(planner="bit")
    with pytest.raises(stp.InvalidArgumentError):
        planner.plan(start, goal, stp.PlanBudget(seconds=0.0))
    with pytest.raises(stp.InvalidArgumentError):
        stp.SafePlanner(planner_map(planner), stp.DubinsAirplaneLimits(turn_radius=100.0))
    # An unsafe goal is a status, not an exception.
    unsafe = stp.Loiter(goal.centre_x, goal.centre_y, goal.altitude + 500.0, goal.radius)
    result = planner.plan(start, unsafe, stp.PlanBudget(seconds=1.0))
    assert result.status == stp.PlanStatus.INVALID_GOAL and result.iterations is None
    assert result.diagnostics.message


def planner_map(planner):
    return stp.SafetyMap(stp.make_terrain(stp.GridGeometry(0.0, 2000.0, 10.0, 60, 200),
                                          stp.VValley(side_slope=math.radians(10))))


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_planning_a_thousand_times_leaves_resident_memory_flat():
    planner, start, goal = small_problem()
    budget = stp.PlanBudget(seconds=5.0, max_iterations=20)
    for _ in range(50):  # allocator pools, OMPL's and numpy's first-use allocations settle first
        planner.plan(start, goal, budget).path.sample(50.0)
    before = resident_bytes()
    for _ in range(1000):
        result = planner.plan(start, goal, budget)
        assert result.solved
        result.path.sample(50.0)
    growth = resident_bytes() - before
    # The bound: 4 MiB over 1000 plans (4 KiB a plan) tells a leak of any path or result apart.
    assert growth < 4 * 1024 * 1024, growth


def test_outcomes_and_diagnostics(demo_band):
    planner = stp.SafePlanner(demo_band, options=stp.PlannerOptions(planner="rrtstar-unseeded", seed=1))
    start, goal = planner.make_loiter(*DEMO_START), planner.make_loiter(*DEMO_GOAL)
    assert stp.place_loiter(demo_band, *DEMO_START).altitude == start.altitude
    result = planner.plan(start, goal, stp.PlanBudget(seconds=10.0, max_iterations=3))
    assert result.status == stp.PlanStatus.NO_SOLUTION_WITHIN_BUDGET and not result.solved
    d = result.diagnostics
    assert isinstance(d, stp.PlanDiagnostics)
    assert d.tree_states >= 1 and d.closest_approach is not None and d.closest_approach > 0.0 and result.path.empty
    assert d.altitude_change == pytest.approx(goal.altitude - start.altitude, abs=1e-9)
    assert isinstance(d.direct_climb_within_limit, bool)
    low = stp.Loiter(start.centre_x, start.centre_y, start.altitude - 300.0, start.radius)
    refused = planner.plan(low, goal, stp.PlanBudget(seconds=1.0))
    assert refused.status == stp.PlanStatus.INVALID_START and refused.iterations is None
    assert stp.PlanStatus.REJECTED_BY_AUDIT.name == "REJECTED_BY_AUDIT"  # a bug; never seen in a test


def test_first_solution_and_the_tuning_options():
    planner, start, goal = small_problem()
    first = planner.plan(start, goal, stp.PlanBudget(seconds=10.0, stop_at_first_solution=True))
    assert first.solved and first.improvements == 1 and first.planning_time < 5.0
    assert isinstance(first.audit, stp.AuditReport) and first.audit.samples > 100
    options = stp.PlannerOptions(goal_bias=0.2, range=300.0, circle_states=8,
                                 medium_altitude=stp.MediumAltitudeMode.SUB_OPTIMAL)
    assert (options.goal_bias, options.range, options.circle_states) == (0.2, 300.0, 8)
    tuned = stp.SafePlanner(planner_map(planner), options=options)
    assert tuned.options.medium_altitude == stp.MediumAltitudeMode.SUB_OPTIMAL
    result = tuned.plan(start, goal, stp.PlanBudget(seconds=10.0, max_iterations=100))
    assert result.solved
    with pytest.raises(stp.InvalidArgumentError):
        stp.SafePlanner(planner_map(planner), options=stp.PlannerOptions(circle_states=0))


# A wind-aware query on the demo DEM: 15 m/s, wind up to 6 m/s, 20 % control reserve, a 5 m tracking
# margin (centres valid in the shrunk band with the derived 80.3 m loiter radius).
WIND_START = (2600855.0, 1198285.0)
WIND_GOAL = (2603315.0, 1195165.0)
WIND_ARGS = ["--airspeed", 15, "--wind-max", 6, "--control-reserve", 0.2, "--tracking-margin", 5]


@pytest.fixture(scope="module")
def cli_wind_plan_dir(demo_dem_path, stp_cli, out_dir):
    folder = out_dir / "plan_wind"
    stp_cli("plan", demo_dem_path, "--start", "%r,%r,ccw" % WIND_START, "--goal", "%r,%r" % WIND_GOAL,
            "--seed", 3, "--iterations", 300, "--budget", 60, *WIND_ARGS, "--out", folder)
    return folder


def test_a_wind_aware_plan_is_the_one_stp_plan_writes(demo_dem_path, cli_wind_plan_dir):
    envelope = stp.WindEnvelope(aircraft=stp.AircraftParameters(airspeed=15.0), max_wind_speed=6.0,
                                control_reserve=0.2)
    derived = stp.derive_wind_aware_limits(envelope)
    assert isinstance(derived, stp.WindAwareLimits)
    dem = stp.read_elevation_grid(demo_dem_path)
    # As stp plan does: the derived turn radius and angles, the loiter radius at least the turn radius.
    band = stp.SafetyMap(dem, stp.SurfaceParameters(loiter_radius=max(derived.loiter_radius,
                                                                       derived.limits.turn_radius)))
    options = stp.PlannerOptions(seed=3, tracking_margin=5.0, wind_envelope=envelope)
    planner = stp.SafePlanner(band, derived.limits, options)
    start = planner.make_loiter(*WIND_START, stp.LoiterDirection.CCW)
    goal = planner.make_loiter(*WIND_GOAL)
    result = planner.plan(start, goal, stp.PlanBudget(seconds=60.0, max_iterations=300))
    assert result.solved

    # path.json byte for byte: every double of every segment, the loiters, the band, the margin and
    # the envelope as the C++ tool wrote them.
    record = stp.PlannedPathRecord()
    record.path, record.start, record.goal = result.path, start, result.goal
    record.limits, record.band = derived.limits, band.parameters
    record.dem = stp.PlannedDem.of(demo_dem_path, dem.geometry, stp.GeodeticTransform(dem.geometry).dem_crs_name)
    record.tracking_margin, record.wind_envelope = 5.0, envelope
    written = (cli_wind_plan_dir / "path.json").read_text()
    assert stp.path_json(record) == written
    back = stp.read_path_file(str(cli_wind_plan_dir / "path.json"))
    assert back.tracking_margin == 5.0 and back.wind_envelope is not None
    assert (back.wind_envelope.max_wind_speed, back.wind_envelope.control_reserve) == (6.0, 0.2)
    s = np.linspace(0.0, result.path.length, 401)
    mine, theirs = result.path.states_at(s), back.path.states_at(s)
    for field in ("x", "y", "z", "heading", "curvature", "flight_path_angle"):
        assert np.allclose(getattr(mine, field), getattr(theirs, field), rtol=1e-12, atol=1e-12), field

    # The derived limits are the ones the tool reports.
    summary = json.loads((cli_wind_plan_dir / "summary.json").read_text())["wind_aware_limits"]
    assert derived.limits.turn_radius == summary["turn_radius_m"] == result.goal.radius
    assert derived.loiter_radius == summary["loiter_radius_m"]
    assert math.degrees(derived.limits.max_climb_angle) == pytest.approx(summary["max_climb_deg"], rel=1e-12)
    assert math.degrees(derived.limits.max_descent_angle) == pytest.approx(summary["max_descent_deg"], rel=1e-12)
    assert derived.max_ground_speed == summary["max_ground_speed_mps"] == 21.0
    # (V + W)^2 / (g tan(bank)) for the aircraft less its reserve: tan(bank) times 0.8.
    planned = envelope.planned_aircraft()
    assert math.tan(planned.max_bank) == pytest.approx(0.8 * math.tan(envelope.aircraft.max_bank), rel=1e-12)
    assert derived.limits.turn_radius == pytest.approx(21.0 ** 2 / (9.80665 * math.tan(planned.max_bank)), rel=1e-12)
    assert derived.envelope.max_wind_speed == 6.0
    reported = planner.wind_aware_limits
    assert reported is not None and reported.limits.turn_radius == derived.limits.turn_radius
    assert planner.options.tracking_margin == 5.0 and planner.options.wind_envelope is not None

    # The band planned in is the map shrunk by the margin; the audit measures the whole band.
    assert result.audit.min_lower_margin >= 5.0 and result.audit.min_upper_margin >= 5.0
    shrunk = band.shrunk_by(5.0)
    inner = planner.planning_map
    assert planner.map.valid_loiter_count == band.valid_loiter_count > inner.valid_loiter_count
    for layer in ("min_surface_layer", "max_surface_layer", "loiter_floor_layer", "loiter_ceiling_layer",
                  "loiter_altitude_layer", "valid_loiter_mask"):
        assert np.array_equal(getattr(inner, layer), getattr(shrunk, layer), equal_nan=layer != "valid_loiter_mask")
    known = ~np.isnan(band.min_surface_layer)
    assert np.all(inner.min_surface_layer[known].astype(np.float64) >= band.min_surface_layer[known] + 5.0)
    assert np.all(inner.max_surface_layer[known].astype(np.float64) <= band.max_surface_layer[known] - 5.0)
    with pytest.raises(stp.InvalidArgumentError):
        band.shrunk_by(-1.0)


def test_wind_aware_refusals_raise_invalid_argument(demo_dem_path, stp_cli):
    at_airspeed = stp.WindEnvelope(aircraft=stp.AircraftParameters(airspeed=12.0), max_wind_speed=12.0)
    with pytest.raises(stp.InvalidArgumentError) as info:
        stp.derive_wind_aware_limits(at_airspeed)
    assert isinstance(info.value, ValueError) and info.value.code == "invalid-argument"
    assert "wind bound 12.00 m/s must be below the airspeed 12.00 m/s" in str(info.value)
    # The tool refuses the same envelope with the same message (exit status 3: bad input).
    refused = stp_cli.completed("plan", demo_dem_path, "--start", "%r,%r" % DEMO_START, "--goal", "%r,%r" % DEMO_GOAL,
                                "--airspeed", 12, "--wind-max", 12, exit_codes=(3,))
    assert str(info.value) in refused.stderr, refused.stderr
    band = stp.SafetyMap(stp.make_terrain(stp.GridGeometry(0.0, 2000.0, 10.0, 60, 200),
                                          stp.VValley(side_slope=math.radians(10))))
    with pytest.raises(stp.InvalidArgumentError):
        stp.SafePlanner(band, stp.DubinsAirplaneLimits(), stp.PlannerOptions(wind_envelope=at_airspeed))
    # Limits less conservative than the derived ones, a reserve of 1, a negative margin.
    calm = stp.WindEnvelope(max_wind_speed=5.0)
    with pytest.raises(stp.InvalidArgumentError):
        stp.SafePlanner(band, stp.DubinsAirplaneLimits(), stp.PlannerOptions(wind_envelope=calm))
    with pytest.raises(stp.InvalidArgumentError):
        stp.derive_wind_aware_limits(stp.WindEnvelope(control_reserve=1.0))
    with pytest.raises(stp.InvalidArgumentError):
        stp.SafePlanner(band, options=stp.PlannerOptions(tracking_margin=-1.0))
    without = stp.SafePlanner(band)
    assert without.wind_aware_limits is None and without.options.wind_envelope is None
    assert without.planning_map.valid_loiter_count == without.map.valid_loiter_count
