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


def test_the_log_columns_and_the_summary_agree(record, cli_plan_dir):
    band = stp.SafetyMap(stp.read_elevation_grid(record.dem.file), record.band)
    wind = stp.steady_wind_with_gusts(stp.wind_blowing_towards(3.0, 0.5), 0.8, 9)
    assert wind.vertical == 0.0 and wind.horizontal_gusts.sigma == 0.8
    assert wind.vertical_gusts.sigma == pytest.approx(0.8 / 1.6) and wind.vertical_gusts.correlation_time == 3.3
    assert wind.horizontal_gusts.correlation_time == 13.5
    wind.validate()
    aircraft = stp.AircraftParameters()
    assert (aircraft.roll_time_constant, aircraft.airspeed_time_constant, aircraft.climb_rate_time_constant) == (
        0.5, 2.0, 1.0)
    log = stp.simulate_flight(record.path, record.goal, aircraft, wind,
                              stp.FlightSimulationOptions(goal_loiter_turns=0.5))
    summary = log.summary
    assert isinstance(log, stp.FlightLog) and isinstance(summary, stp.FlightSummary)
    on_path = ~log.on_goal_loiter
    assert summary.max_vertical_on_path == pytest.approx(np.max(np.abs(log.vertical_error[on_path])), abs=1e-12)
    assert summary.max_cross_track_on_loiter == pytest.approx(
        np.max(np.abs(log.cross_track_error[log.on_goal_loiter])), abs=1e-12)
    assert summary.max_vertical_on_loiter == pytest.approx(np.max(np.abs(log.vertical_error[log.on_goal_loiter])),
                                                           abs=1e-12)
    assert summary.max_abs_bank == pytest.approx(np.max(np.abs(log.bank)), abs=1e-12)
    assert summary.max_abs_bank <= aircraft.max_bank
    assert np.all(np.abs(log.bank_command) <= aircraft.max_bank + 1e-12)
    assert summary.bank_saturated_samples == int(np.sum(log.bank_saturated))
    assert summary.climb_saturated_samples == int(np.sum(log.climb_saturated))
    assert np.all(log.climb_rate_command <= log.airspeed * math.sin(aircraft.max_climb_angle) + 1e-9)
    assert np.all(log.climb_rate <= log.airspeed)
    assert summary.path_end_time == pytest.approx(log.time[np.argmax(log.on_goal_loiter)], abs=0.021)
    assert log.time[-1] <= summary.duration <= log.time[-1] + 0.021
    # The reference point lies on the path, the vertical error is measured from it.
    for i in range(0, len(log), 97):
        if on_path[i]:
            p = record.path.state_at(log.arc_length[i])
            assert math.dist((p.x, p.y, p.z), (log.reference_x[i], log.reference_y[i], log.reference_z[i])) < 1e-6
            assert log.vertical_error[i] == pytest.approx(log.z[i] - log.reference_z[i], abs=1e-9)
    assert np.max(np.abs(log.along_track_error[on_path])) < 1.0
    steady = np.array([3.0 * math.cos(0.5), 3.0 * math.sin(0.5)])
    assert np.allclose([log.wind_x.mean(), log.wind_y.mean()], steady, atol=0.8)
    assert abs(log.wind_z.mean()) < 0.5
    report = stp.audit_flight_in_band(band, log)
    assert isinstance(report, stp.FlightBandReport)
    assert (report.worst_excursion == 0.0) == report.stayed_in_band and report.worst_excursion >= 0.0


def test_the_simulation_options_take_effect(record):
    wind = stp.steady_wind_with_gusts((2.0, 1.0), 1.0, 3)
    short = dict(goal_loiter_turns=0.0, max_duration=150.0)  # past the slope change at 1.5 km
    log = stp.simulate_flight(record.path, record.goal, wind=wind, options=stp.FlightSimulationOptions(**short))
    for field, value in [("steps_per_guidance_update", 5), ("curvature_preview", 0.0), ("slope_preview", 0.0),
                         ("measured_ground_velocity", False)]:
        options = stp.FlightSimulationOptions(**short, **{field: value})
        assert getattr(options, field) == value
        other = stp.simulate_flight(record.path, record.goal, wind=wind, options=options)
        assert len(other) == len(log), field
        assert not (np.array_equal(other.y, log.y) and np.array_equal(other.z, log.z)), field
    cut = stp.simulate_flight(record.path, record.goal, options=stp.FlightSimulationOptions(max_duration=10.0))
    assert not cut.summary.completed and cut.summary.duration <= 10.0 + 0.021
    gusty = stp.WindParameters()
    gusty.horizontal_gusts = stp.GustParameters(sigma=1.0, correlation_time=5.0)
    gusty.vertical = 0.2
    assert stp.simulate_flight(record.path, record.goal, wind=gusty,
                               options=stp.FlightSimulationOptions(max_duration=5.0)).wind_z.mean() == pytest.approx(0.2)
    assert np.allclose(stp.wind_coming_from(3.0, math.pi), [3.0, 0.0], atol=1e-12)  # a westerly blows east


def test_tracker_queries(record):
    options = stp.PathTrackerOptions(blend_length=20.0, backward_window=5.0)
    assert (options.blend_length, options.backward_window, options.forward_window) == (20.0, 5.0, 100.0)
    tracker = stp.PathTracker(record.path, record.goal, options)
    r = record.goal.radius
    for s in np.linspace(0.0, record.path.length, 23):
        p = record.path.state_at(s)
        u = tracker.track(p.x, p.y, p.z, s)
        assert isinstance(u, stp.TrackingUpdate) and isinstance(u.reference, stp.TrackingReference)
        assert tracker.closest_arc_length(p.x, p.y, p.z, s) == u.reference.arc_length
        assert tracker.blended_curvature_at(s) == tracker.reference_at(s).curvature
        assert u.reference.segment_curvature in (0.0, pytest.approx(1.0 / r), pytest.approx(-1.0 / r))
        assert abs(u.along_track_error) < 1e-6
