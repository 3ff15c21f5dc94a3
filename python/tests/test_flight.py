"""PathTracker, and simulate_flight against `stp simulate` (flight.csv byte for byte)."""

import math

import numpy as np
import pytest

import safe_terrain_planner as stp


@pytest.fixture(scope="module")
def record(cli_plan_dir):
    return stp.read_path_file(str(cli_plan_dir / "path.json"))


def test_the_tracker_finds_the_reference_and_the_offsets(record):
    path = record.path
    tracker = stp.PathTracker(path, record.goal, stp.PathTrackerOptions(airspeed=17.0))
    assert tracker.has_goal_loiter and tracker.goal_loiter.centre_x == record.goal.centre_x
    assert tracker.min_turn_radius == pytest.approx(66.67, rel=1e-9)
    for s in np.linspace(0.0, path.length, 41):
        p = path.state_at(s)
        left = (-math.sin(p.heading), math.cos(p.heading))
        u = tracker.track(p.x + 3.0 * left[0], p.y + 3.0 * left[1], p.z + 2.0, s)
        assert u.reference.arc_length == pytest.approx(s, abs=1e-6)
        assert u.cross_track_error == pytest.approx(3.0, abs=1e-6)
        assert u.altitude_error == pytest.approx(2.0, abs=1e-6)
        assert np.allclose(u.reference.velocity, 17.0 * np.array(u.reference.tangent), atol=1e-12)
        assert np.allclose(u.reference.position, [p.x, p.y, p.z], atol=1e-6)
    # update() carries the progress; past the end the reference circles the goal loiter.
    tracker.set_progress(0.0)
    for s in np.arange(0.0, path.length + 500.0, 20.0):
        if s > path.length:
            break
        p = path.state_at(s)
        tracker.update(p.x, p.y, p.z)
        assert tracker.progress == pytest.approx(s, abs=1e-6)
    ahead = tracker.reference_at(path.length + 100.0)
    assert ahead.on_goal_loiter and ahead.curvature == pytest.approx(record.goal.curvature, rel=1e-12)
    with pytest.raises(stp.InvalidArgumentError):
        tracker.reference_at(-1.0)
    with pytest.raises(stp.InvalidArgumentError):
        stp.PathTracker(path, options=stp.PathTrackerOptions(forward_window=1000.0))
    plain = stp.PathTracker(path)
    assert not plain.has_goal_loiter and plain.reference_at(path.length).at_path_end


def test_simulate_flight_equals_stp_simulate(record, cli_plan_dir, stp_cli, out_dir):
    folder = out_dir / "simulate"
    # Exit status 1: the flown track left the band (the path runs along its edges), still a flight.
    status, text = stp_cli.with_status("simulate", cli_plan_dir, "--wind-speed", 4, "--wind-from-deg", 250,
                                       "--gust-sigma", 0.8, "--seed", 5, "--loiter-turns", 1, "--out", folder,
                                       exit_codes=(0, 1))
    band = stp.SafetyMap(stp.read_elevation_grid(record.dem.file), record.band)
    wind = stp.steady_wind_with_gusts(stp.wind_coming_from(4.0, stp.heading_from_yaw(250.0 * math.pi / 180.0)),
                                      0.8, 5)
    assert wind.horizontal.shape == (2,) and wind.seed == 5
    options = stp.FlightSimulationOptions(step=1.0 / 50.0, goal_loiter_turns=1.0)
    log = stp.simulate_flight(record.path, record.goal, stp.AircraftParameters(), wind, options)
    assert stp.flight_csv(log, band) == (folder / "flight.csv").read_text()
    assert log.summary.completed and len(log) == len(log.time) == len(log.x)
    assert log.time[0] == 0.0 and np.all(np.diff(log.time) > 0.0)
    assert log.on_goal_loiter.dtype == np.bool_ and log.on_goal_loiter[-1] and not log.on_goal_loiter[0]
    assert np.max(np.abs(log.cross_track_error[~log.on_goal_loiter])) == pytest.approx(
        log.summary.max_cross_track_on_path, abs=1e-12)
    report = stp.audit_flight_in_band(band, log)
    assert report.samples == len(log)
    assert report.stayed_in_band == (status == 0) == ("stayed in the band all the way" in text)
    if not report.stayed_in_band:
        assert "%d samples outside" % report.samples_outside in text


def test_simulation_refusals(record):
    with pytest.raises(stp.InvalidArgumentError):
        stp.simulate_flight(record.path, record.goal, wind=stp.steady_wind_with_gusts((20.0, 0.0), 0.0, 1))
    with pytest.raises(stp.InvalidArgumentError):
        stp.simulate_flight(record.path, record.goal, options=stp.FlightSimulationOptions(step=0.5))
    with pytest.raises(stp.InvalidArgumentError):
        stp.AircraftParameters(max_bank=2.0).validate()
    assert stp.yaw_from_heading(0.0) == pytest.approx(math.pi / 2.0)
    assert stp.normalize_heading(math.pi) == -math.pi
