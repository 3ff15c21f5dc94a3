"""DubinsAirplane, DubinsPath, FlightPath and Loiter against the C++ library run in its own process
(DubinsReference.cpp) and against closed forms."""

import math
import os
import subprocess

import numpy as np
import pytest

import safe_terrain_planner as stp


def close(a, b, rel=1e-12):
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def random_pairs(count, seed):
    rng = np.random.default_rng(seed)
    pairs = []
    for i in range(count):
        x, y = rng.uniform(-500, 500, 2)
        a = stp.DubinsState(x, y, rng.uniform(900, 1100), rng.uniform(-math.pi, math.pi))
        # Low, medium and high altitude changes: up to many turns of climb.
        reach = [50.0, 300.0, 2000.0][i % 3]
        b = stp.DubinsState(a.x + rng.uniform(-reach, reach), a.y + rng.uniform(-reach, reach),
                            a.z + rng.uniform(-1, 1) * [20.0, 60.0, 400.0][i % 3], rng.uniform(-4, 4))
        pairs.append((a, b))
    return pairs


def test_distance_solve_and_states_equal_the_cpp_library():
    reference = os.environ.get("STP_DUBINS_REFERENCE")
    if not reference:
        pytest.skip("STP_DUBINS_REFERENCE is not set (the ctest sets it)")
    limits = stp.DubinsAirplaneLimits(turn_radius=50.0, max_climb_angle=0.2, max_descent_angle=0.15)
    airplane = stp.DubinsAirplane(limits)
    pairs = random_pairs(150, seed=11)
    text = "%r %r %r\n" % (limits.turn_radius, limits.max_climb_angle, limits.max_descent_angle)
    text += "".join("%r %r %r %r %r %r %r %r\n" % (*a, *b) for a, b in pairs)
    done = subprocess.run([reference], input=text, capture_output=True, text=True, check=True)
    lines = done.stdout.splitlines()
    assert len(lines) == 13 * len(pairs)
    cases = set()
    for i, (a, b) in enumerate(pairs):
        head = lines[13 * i].split()
        solution = airplane.solve(a, b)
        path = solution.path
        assert close(airplane.distance(a, b), float(head[0]))
        assert close(path.length, float(head[1]))
        assert int(solution.altitude_case) == int(head[2]) and solution.helix_turns == int(head[3])
        assert len(path.segments) == int(head[4])
        cases.add(solution.altitude_case)
        rows = np.array([[float(v) for v in line.split()] for line in lines[13 * i + 1:13 * i + 12]])
        states = path.states_at(rows[:, 0])
        for column, values in enumerate([states.x, states.y, states.z, states.heading, states.curvature,
                                         states.flight_path_angle], start=1):
            assert np.allclose(values, rows[:, column], rtol=1e-12, atol=1e-12), (i, column)
        assert states.segment is None
        # The compact plan: the C++ library's, field for field and bit for bit.
        plan = airplane.plan(a, b)
        assert isinstance(plan, stp.DubinsAirplanePlan)
        assert all(isinstance(piece, stp.DubinsAirplanePlanPiece) for piece in plan.pieces)
        fields = lines[13 * i + 12].split()
        count = int(fields[0])
        assert len(plan.pieces) == count and len(fields) == 8 + 4 * count
        assert (plan.horizontal_length, plan.dz, plan.length, plan.distance) == tuple(map(float, fields[1:5]))
        assert int(plan.altitude_case) == int(fields[5]) and plan.altitude_case == solution.altitude_case
        assert plan.medium_fallback == (fields[6] == "1") and plan.helix_turns == int(fields[7])
        for k, piece in enumerate(plan.pieces):
            turn, helix, length, radius = fields[8 + 4 * k:12 + 4 * k]
            assert (piece.turn, piece.helix, piece.length, piece.radius) == (
                int(turn), helix == "1", float(length), float(radius))
        # solve() is path_of(plan()): the same segments exactly.
        rebuilt = airplane.path_of(plan, a, b)
        assert rebuilt.path.length == path.length and rebuilt.altitude_case == solution.altitude_case
        assert [(s.kind, s.length, s.curvature, tuple(s.start)) for s in rebuilt.path.segments] == [
            (s.kind, s.length, s.curvature, tuple(s.start)) for s in path.segments]
    assert cases == {stp.AltitudeCase.LOW, stp.AltitudeCase.MEDIUM, stp.AltitudeCase.HIGH}
    assert airplane.medium_mode == stp.MediumAltitudeMode.OPTIMAL
    assert airplane.word_search == stp.PlanarWordSearch.CLASSIFIED
    with pytest.raises(stp.InvalidArgumentError):
        airplane.path_of(airplane.plan(*pairs[0]), *pairs[1])  # a plan for another pair


def test_closed_forms():
    airplane = stp.DubinsAirplane()  # R 66.67 m, 8.6 deg
    level = airplane.solve(stp.DubinsState(0, 0, 100, 0), stp.DubinsState(1000, 0, 100, 0)).path
    assert level.length == pytest.approx(1000.0, abs=1e-9)
    states = level.states_at(np.array([0.0, 250.0, 1000.0]))
    assert np.allclose(states.x, [0.0, 250.0, 1000.0], atol=1e-9) and np.all(states.curvature == 0.0)
    # A gentle straight climb: the 3D length of the line, flown at a constant angle.
    climb = airplane.solve(stp.DubinsState(0, 0, 100, 0), stp.DubinsState(1000, 0, 150, 0))
    assert climb.altitude_case == stp.AltitudeCase.LOW
    assert climb.path.length == pytest.approx(math.hypot(1000.0, 50.0), rel=1e-12)
    assert climb.path.flight_path_angle_at(500.0) == pytest.approx(math.atan2(50.0, 1000.0), rel=1e-12)
    # A U-turn to the left: half a circle of the turn radius.
    r = airplane.limits.turn_radius
    uturn = airplane.solve(stp.DubinsState(0, 0, 100, 0), stp.DubinsState(0, 2 * r, 100, -math.pi)).path
    assert uturn.length == pytest.approx(math.pi * r, rel=1e-12)
    assert uturn.curvature_at(1.0) == pytest.approx(1.0 / r, rel=1e-12)
    # (Dubins words may keep rounding slivers of 1e-14 m; to_flight_path() leaves them out.)
    assert [seg.kind for seg in uturn.segments if seg.length > 1e-9] == [stp.DubinsSegmentKind.LEFT_ARC]
    assert [seg.kind for seg in uturn.to_flight_path().segments] == [stp.DubinsSegmentKind.LEFT_ARC]
    assert airplane.planar_distance(stp.DubinsState(0, 0, 0, 0), stp.DubinsState(1000, 0, 500, 0)) == pytest.approx(1000.0)
    with pytest.raises(stp.InvalidArgumentError):
        airplane.distance(stp.DubinsState(float("nan"), 0, 0, 0), stp.DubinsState())
    with pytest.raises(stp.InvalidArgumentError):
        level.state_at(level.length + 1.0)
    with pytest.raises(stp.InvalidArgumentError):
        stp.DubinsAirplane(stp.DubinsAirplaneLimits(max_climb_angle=2.0))


def test_a_dubins_path_as_a_flight_path_and_its_samples():
    airplane = stp.DubinsAirplane(stp.DubinsAirplaneLimits(turn_radius=50.0))
    leg = airplane.solve(stp.DubinsState(0, 0, 100, 0.3), stp.DubinsState(400, 300, 160, 2.0)).path
    flight = leg.to_flight_path()
    assert flight.length == pytest.approx(leg.length, abs=1e-9) and not flight.empty
    assert flight.start_state == leg.start_state
    samples = leg.sample(7.0)
    assert isinstance(samples.x, np.ndarray) and len(samples) == len(samples.s)
    assert samples.s[-1] == flight.length
    boundaries = [flight.segment_start(i) for i in range(flight.segment_count)]
    assert set(boundaries) <= set(samples.s.tolist())
    segment = samples.segment
    assert segment is not None
    for i in range(0, len(samples), 9):
        state = flight.state_at(samples.s[i])
        assert (samples.x[i], samples.y[i], samples.z[i], samples.heading[i]) == tuple(state)
        assert samples.curvature[i] == flight.curvature_at(samples.s[i])
        assert segment[i] == flight.segment_index_at(samples.s[i])
    # Joining a second leg that starts where the first ends.
    second = airplane.solve(leg.end_state, stp.DubinsState(800, 0, 160, 0.0)).path
    flight.append(second)
    assert flight.length == pytest.approx(leg.length + second.length, abs=1e-9)
    with pytest.raises(stp.InvalidArgumentError):
        flight.append(leg)  # does not start at the end
    with pytest.raises(stp.InvalidArgumentError):
        stp.FlightPath().sample(10.0)


def test_loiter_states():
    loiter = stp.Loiter(100.0, 200.0, 1500.0, 50.0, stp.LoiterDirection.CW)
    assert loiter.curvature == -1.0 / 50.0
    east = loiter.state_at(0.0)
    assert (east.x, east.y, east.z) == (150.0, 200.0, 1500.0)
    assert east.heading == pytest.approx(-math.pi / 2.0, abs=1e-15)  # clockwise: heading south at the east point
    states = loiter.discretize(8)
    assert len(states) == 8
    assert all(math.hypot(s.x - 100.0, s.y - 200.0) == pytest.approx(50.0, abs=1e-12) for s in states)
    with pytest.raises(stp.InvalidArgumentError):
        loiter.discretize(0)
    assert "cw" in repr(loiter) and "DubinsState(x=150" in repr(east)


def test_medium_altitude_modes_and_word_searches():
    limits = stp.DubinsAirplaneLimits(turn_radius=50.0)
    optimal = stp.DubinsAirplane(limits)
    paper = stp.DubinsAirplane(limits, stp.MediumAltitudeMode.SUB_OPTIMAL, stp.PlanarWordSearch.EXHAUSTIVE)
    exhaustive = stp.DubinsAirplane(limits, word_search=stp.PlanarWordSearch.EXHAUSTIVE)
    medium = 0
    for a, b in random_pairs(60, seed=4):
        assert exhaustive.planar_distance(a, b) == pytest.approx(optimal.planar_distance(a, b), rel=1e-12)
        solution = optimal.solve(a, b)
        assert isinstance(solution, stp.DubinsAirplaneSolution) and isinstance(solution.medium_fallback, bool)
        if solution.altitude_case == stp.AltitudeCase.MEDIUM:
            medium += 1
            assert paper.distance(a, b) >= optimal.distance(a, b) - 1e-9
        for segment in solution.path.segments:
            assert segment.horizontal_length == pytest.approx(segment.length * math.cos(segment.flight_path_angle))
        flight = solution.path.to_flight_path()
        slope = max(abs(math.sin(s.flight_path_angle)) for s in flight.segments)
        assert flight.max_vertical_slope() == pytest.approx(slope, abs=1e-15)
    assert medium > 0
    classified = stp.DubinsAirplane(limits, word_search=stp.PlanarWordSearch.CLASSIFIED,
                                    medium_mode=stp.MediumAltitudeMode.OPTIMAL)
    a, b = random_pairs(1, seed=8)[0]
    assert classified.distance(a, b) == optimal.distance(a, b)


def test_chord_waypoints_stay_within_the_tolerance():
    airplane = stp.DubinsAirplane(stp.DubinsAirplaneLimits(turn_radius=50.0))
    path = airplane.solve(stp.DubinsState(0, 0, 100, 0.3), stp.DubinsState(400, 300, 160, 2.0)).path.to_flight_path()
    waypoints = stp.chord_waypoints(path, 1.0)
    assert all(isinstance(w, stp.PathSample) for w in waypoints)
    assert waypoints[0].s == 0.0 and waypoints[-1].s == path.length
    assert isinstance(path.sample(10.0), stp.PathSamples)
    for a, b in zip(waypoints, waypoints[1:]):
        mid = path.state_at(0.5 * (a.s + b.s))
        chord = np.array([(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2])
        assert np.linalg.norm(chord - [mid.x, mid.y, mid.z]) <= 1.0 + 1e-9
