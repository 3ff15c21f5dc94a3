#pragma once

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/sim/Aircraft.hpp"

namespace stp {

/// What wind-aware limits are derived from: the aircraft and a bound on the steady wind.
struct WindEnvelope {
  /// The aircraft: its airspeed V, bank limit phi_max and air-relative climb and descent angles
  /// are used (the time constants are not).
  AircraftParameters aircraft;
  /// W [m/s]: the strongest steady horizontal wind, from any direction, that every path must be
  /// flyable in; 0 <= W < V cos(gamma_a) (gamma_a: the steeper of the air-relative climb and descent
  /// angles), so the aircraft can make ground in every direction even in its steepest climb.
  double maxWindSpeed = 0.0;
  /// r in [0, 1): the share of the aircraft's authority the limits leave to guidance, for its
  /// corrections (the roll lag at a turn's entry, gusts, the altitude loop): the limits are
  /// derived for an aircraft whose tan(bank limit) and climb and sink rates are (1 - r) times this
  /// one's. 0: the kinematic limits, which the aircraft can hold only with nothing left to correct.
  /// 0.2 is what the flight benchmark measured enough for the default aircraft in 1 m/s gusts
  /// (with PlannerOptions::trackingMargin's recommendation); the default stays 0 so that an
  /// envelope alone gives the bare kinematic limits, (V + W)^2 / (g tan(bank)) and the climb and
  /// sink rates over the worst-case ground speed V + W.
  double controlReserve = 0.0;

  /// The aircraft the limits are derived for: this one with (1 - r) of its tan(bank limit) and of
  /// its climb and sink rates (sin of the angles); the same aircraft at r = 0.
  AircraftParameters plannedAircraft() const;
};

/// Ground-frame limits that an aircraft flying at airspeed V can hold in every steady wind up to W
/// from any direction, and what they were derived from (for the report).
///
/// Model (the one of Aircraft.hpp): the aircraft flies at airspeed V through an air mass that
/// moves with the wind w (|w| <= W, horizontal); at the air-relative flight-path angle gamma its
/// horizontal air speed is V_h = V cos(gamma) and its climb rate V sin(gamma); a coordinated turn at
/// bank phi turns its air-relative heading psi at psi' = g tan(phi) / V. The Dubins path is a
/// ground track: horizontal curvature kappa of the ground track, flight-path angle gamma_g over 3D
/// arc length (dz / dl = tan(gamma_g) per horizontal metre).
///
/// Turn radius. The horizontal ground velocity is u = V_h (cos psi, sin psi) + w, and with w
/// constant u' = V_h psi' (-sin psi, cos psi), so the ground-track curvature is
///   kappa = (u x u') / |u|^3 = psi' V_h (V_h + w_a) / |u|^3,
/// with w_a the wind component along the air heading. The naive bank atan(|u|^2 kappa / g) is
/// not enough in a crosswind: the crab angle makes the required heading rate
/// psi' = kappa |u|^3 / (V_h (V_h + w_a)) larger than kappa |u|^2 / V_h by |u| / (V_h + w_a) >= 1.
/// Writing w_a = W cos(theta), |u|^2 = V_h^2 + 2 V_h W cos(theta) + W^2, the logarithmic
/// derivative of |u|^3 / (V_h + W cos theta) in cos(theta) has the sign of
/// 2 V_h^2 + V_h W cos(theta) - W^2, which is positive on [-1, 1] when W < V_h: the requirement
/// is largest in a pure tailwind, where it is exactly kappa (V_h + W)^2 / V_h. Hence
///   tan(phi) = V psi' / g <= kappa (V_h + W)^2 V / (g V_h) = kappa h(c) / g,
///   h(c) = V^2 c + 2 V W + W^2 / c,  c = cos(gamma),
/// and the bank stays within phi_max for every wind direction when
///   R = 1 / kappa >= max over gamma of h(cos gamma) / (g tan(phi_max)).
/// h(1) - h(c) = (1 - c) (V^2 - W^2 / c) >= 0 whenever W^2 <= c V^2, which W < V c (required, see
/// WindEnvelope) implies; so the level turn is the worst case and
///   R = (V + W)^2 / (g tan(phi_max)),
/// tight in a level tailwind turn, the still-air V^2 / (g tan(phi_max)) at W = 0. (A model whose
/// heading rate is g tan(phi) / (V cos gamma) needs (V_h + W)^2 <= (V + W)^2: R covers it too.)
///
/// Climb and descent. A ground gradient tan(gamma_g) flown at horizontal ground speed u needs the
/// climb rate u tan(gamma_g), and u <= V_h + W (tailwind). At the aircraft's largest climb rate
/// V sin(gamma_a), V_h = V cos(gamma_a), so the steepest ground gradient flyable in every wind is
///   tan(gamma_g) = V sin(gamma_a) / (V cos(gamma_a) + W)
/// for every gradient up to it and every wind direction: a required climb rate h' above
/// V sin(gamma_a) would mean V_h < V cos(gamma_a), so h' = u tan(gamma_g) <= (V_h + W) tan(gamma_g)
/// < V sin(gamma_a), a contradiction. The same bound keeps every flown angle within gamma_a, which
/// the turn-radius bound above assumed. Likewise for descent with the sink rate. At W = 0,
/// gamma_g = gamma_a exactly.
///
/// Loiter radius. A loiter is a level turn flown on a ground-fixed circle, so it must be at least
/// the level requirement (V + W)^2 / (g tan(phi_max)); the planner also requires the loiter radius
/// to be at least the turn radius (the loiter circle is joined tangentially and flown as a Dubins
/// arc). The rule: the safety layers' loiter radius is the derived turn radius (a larger one is
/// also flyable).
///
/// Everything above holds for WindEnvelope::plannedAircraft(), the aircraft less its control
/// reserve; the real aircraft then has r of its bank (in tan) and climb rate to spare on the
/// tightest, steepest path in the strongest wind.
///
/// Not covered (the simulator and the tracking margin are for these): gusts beyond W, vertical
/// wind, the roll and climb-rate responses, airspeed error.
struct WindAwareLimits {
  WindEnvelope envelope;        ///< the inputs
  DubinsAirplaneLimits limits;  ///< ground-frame limits for the Dubins space: R [m], gamma_g [rad]
  double loiterRadius = 0.0;    ///< [m] the safety layers' loiter radius (SurfaceParameters::loiterRadius)

  /// V + W [m/s]: the largest horizontal ground speed.
  double maxGroundSpeed() const { return envelope.aircraft.airspeed + envelope.maxWindSpeed; }
};

/// Derives the wind-aware limits (see WindAwareLimits). Throws InvalidArgumentError for an
/// out-of-domain aircraft (AircraftParameters::validate: e.g. a bank outside (0, pi/2) or a
/// non-positive airspeed), a negative or non-finite wind bound, or a wind bound at or above the
/// airspeed (or above V cos(gamma_a), where the aircraft could not make ground against it in its
/// steepest climb or descent), or a control reserve outside [0, 1).
WindAwareLimits deriveWindAwareLimits(const WindEnvelope& envelope);

}  // namespace stp
