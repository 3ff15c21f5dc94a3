"""PathTracker, and simulate_flight against `stp simulate` (flight.csv byte for byte)."""

import math
from typing import Any, Dict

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
    short: Dict[str, Any] = dict(goal_loiter_turns=0.0, max_duration=150.0)  # past the slope change at 1.5 km
    log = stp.simulate_flight(record.path, record.goal, wind=wind, options=stp.FlightSimulationOptions(**short))
    for field, value in [("steps_per_guidance_update", 5), ("curvature_preview", 0.0), ("slope_preview", 0.0),
                         ("measured_ground_velocity", False)]:
        changed: Dict[str, Any] = {field: value}
        options = stp.FlightSimulationOptions(**short, **changed)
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


def test_the_simulator_pieces_fly_simulate_flights_flight_bit_for_bit(record):
    """PathTracker, PathGuidance, FixedWingModel and WindModel stepped from Python, as simulate_flight
    steps them (previews off, an explicit initial state), give its log exactly."""
    aircraft = stp.AircraftParameters()
    wind = stp.steady_wind_with_gusts(stp.wind_coming_from(4.0, 1.0), 0.8, 7)
    guidance_options = stp.PathGuidanceOptions(period=6.0, damping=0.9, altitude_gain=0.4)
    p = record.path.start_state
    initial = stp.AircraftState(position=[p.x + 3.0, p.y - 2.0, p.z + 1.5], heading=p.heading + 0.05,
                                airspeed=15.5, bank=0.02, climb_rate=0.1)
    dt = 0.02
    options = stp.FlightSimulationOptions(step=dt, max_duration=6.0, curvature_preview=0.0, slope_preview=0.0,
                                          guidance=guidance_options, initial_state=initial)
    assert options.initial_state is not None and options.guidance.period == 6.0
    log = stp.simulate_flight(record.path, record.goal, aircraft, wind, options)
    assert not log.summary.completed and len(log) == 301

    tracker = stp.PathTracker(record.path, record.goal, stp.PathTrackerOptions(airspeed=aircraft.airspeed))
    guidance = stp.PathGuidance(aircraft, guidance_options)
    assert guidance.options.damping == 0.9 and guidance.aircraft.airspeed == aircraft.airspeed
    model = stp.FixedWingModel(aircraft)
    air = stp.WindModel(wind)
    assert air.parameters.seed == 7 and model.parameters.max_bank == aircraft.max_bank
    steady = air.steady()
    assert np.array_equal(steady, [*wind.horizontal, 0.0])
    state = initial
    for k in range(len(log)):
        update = tracker.update(*state.position)
        here = air.velocity()
        assert np.array_equal(here, steady + air.gust()) and air.time == pytest.approx(k * dt, abs=1e-9)
        out = guidance.compute(state, update, steady, stp.FixedWingModel.ground_velocity(state, here))
        assert isinstance(out, stp.GuidanceOutput)
        row = (log.x[k], log.y[k], log.z[k], log.heading[k], log.airspeed[k], log.bank[k], log.climb_rate[k],
               log.bank_command[k], log.climb_rate_command[k], log.bank_saturated[k], log.climb_saturated[k],
               log.cross_track_error[k], log.wind_x[k], log.wind_z[k])
        mine = (*state.position, state.heading, state.airspeed, state.bank, state.climb_rate, out.command.bank,
                out.command.climb_rate, out.bank_saturated, out.climb_saturated, update.cross_track_error,
                here[0], here[2])
        assert row == mine, k
        assert out.bank_saturated == (abs(out.unsaturated_bank) > aircraft.max_bank)
        assert out.track_error_bound == pytest.approx(0.9 * 6.0 * out.ground_speed, rel=1e-12)
        assert math.isfinite(out.bearing) and math.isfinite(out.course) and math.isfinite(out.unsaturated_climb)
        state = model.step(state, out.command, here, dt)
        air.advance(dt)


def test_aircraft_state_model_and_guidance_defaults():
    state = stp.AircraftState(airspeed=15.0, climb_rate=1.5, heading=0.5)
    assert state.flight_path_angle() == math.asin(0.1)
    assert np.allclose(state.air_velocity(), [15.0 * math.cos(math.asin(0.1)) * math.cos(0.5),
                                              15.0 * math.cos(math.asin(0.1)) * math.sin(0.5), 1.5], atol=1e-12)
    assert np.array_equal(stp.AircraftState().position, [0.0, 0.0, 0.0])
    aircraft = stp.AircraftParameters()
    model = stp.FixedWingModel(aircraft)
    assert (model.min_airspeed, model.max_airspeed) == pytest.approx((12.0, 19.5), abs=1e-12)
    clamped = model.saturated(stp.AircraftCommand(bank=1.2, airspeed=30.0, climb_rate=9.0), 15.0)
    assert clamped.bank == aircraft.max_bank and clamped.airspeed == model.max_airspeed
    assert clamped.climb_rate == aircraft.max_climb_rate(15.0) == 15.0 * math.sin(aircraft.max_climb_angle)
    sinking = model.saturated(stp.AircraftCommand(climb_rate=-9.0), 13.0)
    assert sinking.climb_rate == -aircraft.max_sink_rate(13.0) == -13.0 * math.sin(aircraft.max_descent_angle)
    banded = stp.FixedWingModel(aircraft, 10.0, 25.0)
    assert (banded.min_airspeed, banded.max_airspeed) == (10.0, 25.0)
    with pytest.raises(stp.InvalidArgumentError):
        model.validate_state(stp.AircraftState(bank=1.0))
    with pytest.raises(stp.InvalidArgumentError):
        stp.FixedWingModel(aircraft, 16.0, 25.0)  # above the cruise airspeed
    with pytest.raises(stp.InvalidArgumentError):
        stp.PathGuidance(aircraft, stp.PathGuidanceOptions(period=0.0))
    with pytest.raises(stp.InvalidArgumentError):
        stp.WindModel(stp.WindParameters()).advance(0.0)
    command = stp.AircraftCommand()
    assert (command.bank, command.airspeed, command.climb_rate) == (0.0, 15.0, 0.0)
    defaults = stp.PathGuidanceOptions()
    assert (defaults.period, defaults.damping, defaults.altitude_gain) == (7.0, 0.8, 0.5)


def test_guidance_and_initial_state_options_take_effect(record):
    short = stp.FlightSimulationOptions(max_duration=20.0)
    log = stp.simulate_flight(record.path, record.goal, options=short)
    p = record.path.start_state
    assert (log.x[0], log.y[0], log.z[0]) == (p.x, p.y, p.z)  # the default start: on the path, in trim
    slow = stp.simulate_flight(record.path, record.goal, options=stp.FlightSimulationOptions(
        max_duration=20.0, guidance=stp.PathGuidanceOptions(period=12.0)))
    assert not np.array_equal(slow.y, log.y)
    offset = stp.AircraftState(position=[p.x, p.y, p.z + 10.0], heading=p.heading, airspeed=15.0)
    above = stp.simulate_flight(record.path, record.goal, options=stp.FlightSimulationOptions(
        max_duration=20.0, initial_state=offset))
    assert above.z[0] == p.z + 10.0 and above.vertical_error[0] == pytest.approx(10.0, abs=1e-9)
    assert abs(above.vertical_error[-1]) < 2.0  # the altitude loop brought it back
    with pytest.raises(stp.InvalidArgumentError):
        stp.simulate_flight(record.path, record.goal, options=stp.FlightSimulationOptions(
            initial_state=stp.AircraftState(position=[p.x, p.y, p.z], bank=1.5)))
