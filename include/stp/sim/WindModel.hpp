#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace stp {

/// One axis' gusts: a first-order Gauss-Markov process (an Ornstein-Uhlenbeck process),
///     dg = -g / tau dt + sigma sqrt(2 / tau) dW,
/// stationary with mean 0, standard deviation sigma and autocorrelation exp(-|t| / tau). It is the
/// Dryden model's longitudinal component exactly (spectrum 2 sigma^2 tau / (1 + (tau omega)^2),
/// tau = L / V for a turbulence length scale L flown through at airspeed V) and a first-order
/// approximation of its lateral and vertical components.
struct GustParameters {
  double sigma = 0.0;  ///< standard deviation of the gust on this axis [m/s], >= 0 (0: no gusts)
  /// tau [s], > 0: how long a gust lasts (the autocorrelation falls to 1/e after tau).
  double correlationTime = 13.5;
};

/// The air mass's velocity over the ground: a steady wind, an optional steady vertical component,
/// and seeded gusts on each axis. Frame: the map frame of stp/Heading.hpp (x east, y north, z up).
/// Units: m/s, s.
///
/// Direction convention: every vector here is the velocity of the air, so it points where the wind
/// blows TOWARDS (an east wind, blowing from the east, is (-w, 0)). Aviation and weather reports give
/// the direction the wind comes FROM as a compass bearing: use windComingFrom(speed,
/// headingFromYaw(bearing)) for them (headingFromYaw in stp/Heading.hpp).
///
/// Default gust correlation times: the Dryden low-altitude length scales (MIL-F-8785C, h in feet:
/// L_u = L_v = h / (0.177 + 0.000823 h)^1.2, L_w = h) at the band's floor, 50 m (164 ft) above the
/// terrain, where the clearance matters most: L_u = 202 m and L_w = 50 m, flown at the 15 m/s cruise
/// airspeed, give tau = L / V = 13.5 s horizontally and 3.3 s vertically. The same model's intensity
/// ratio there, sigma_u / sigma_w = 1 / (0.177 + 0.000823 h)^0.4 = 1.6, is the one to use for a
/// Dryden-like vertical sigma. Both sigmas default to 0 (steady wind only).
struct WindParameters {
  Eigen::Vector2d horizontal = Eigen::Vector2d::Zero();  ///< steady wind, the air's velocity [m/s]
  double vertical = 0.0;                                 ///< steady vertical air velocity [m/s], + up
  GustParameters horizontalGusts{0.0, 13.5};  ///< on x and on y, independent, the same sigma and tau
  GustParameters verticalGusts{0.0, 3.3};     ///< on z
  std::uint64_t seed = 1;                     ///< the gusts' seed: the same seed, the same gusts

  /// Throws InvalidArgumentError for a non-finite component, a negative or non-finite sigma, or a
  /// correlation time that is not finite and positive; the message names the parameter.
  void validate() const;
};

/// A steady horizontal wind `steady` [m/s] (the air's velocity) with Dryden-like gusts of
/// horizontal standard deviation `gustSigma` [m/s] and vertical gustSigma / 1.6 (the Dryden
/// intensity ratio at the band's floor, see WindParameters), the default correlation times, and
/// the gusts' `seed`. What `stp simulate --gust-sigma` and the flight benchmark fly.
inline WindParameters steadyWindWithGusts(const Eigen::Vector2d& steady, double gustSigma,
                                          std::uint64_t seed) {
  WindParameters wind;
  wind.horizontal = steady;
  wind.horizontalGusts.sigma = gustSigma;
  wind.verticalGusts.sigma = gustSigma / 1.6;
  wind.seed = seed;
  return wind;
}

/// The horizontal wind [m/s] of `speed` [m/s] (finite, >= 0) blowing TOWARDS `heading` [rad]
/// (the project's heading: from +x, counter-clockwise; finite). Throws InvalidArgumentError.
Eigen::Vector2d windBlowingTowards(double speed, double heading);

/// The horizontal wind [m/s] of `speed` [m/s] (finite, >= 0) coming FROM `heading` [rad] (the
/// project's heading: from +x, counter-clockwise; finite), i.e. blowing towards heading + pi: a
/// westerly (from the west, heading pi) blows towards +x. Throws InvalidArgumentError.
Eigen::Vector2d windComingFrom(double speed, double heading);

/// The wind over time, deterministic for its seed: velocity() at the current time, advance(dt) to
/// move on. The gusts start in their stationary distribution (each axis N(0, sigma^2) at time 0)
/// and are advanced with the exact discretisation of the Gauss-Markov process over any step dt,
///     g_{k+1} = a g_k + sigma sqrt(1 - a^2) n_k,   a = exp(-dt / tau),   n_k ~ N(0, 1),
/// so their statistics do not depend on the step. The normal deviates come from SplitMix64 and the
/// Marsaglia polar method (not std::normal_distribution, whose algorithm differs between standard
/// libraries), one independent stream per axis: switching the vertical gusts on or off leaves the
/// horizontal ones unchanged. A simulator holds velocity() over its integration step (a zero-order
/// hold of the gust samples): sample the wind, step the aircraft by dt, then advance(dt).
class WindModel {
 public:
  /// Throws InvalidArgumentError for invalid parameters (WindParameters::validate).
  explicit WindModel(const WindParameters& parameters);

  const WindParameters& parameters() const { return parameters_; }
  /// Time since construction [s]: the sum of the advanced steps.
  double time() const { return time_; }
  /// The steady part [m/s]: (horizontal, vertical).
  Eigen::Vector3d steady() const;
  /// The gusts at the current time [m/s], per axis.
  Eigen::Vector3d gust() const { return {gust_[0], gust_[1], gust_[2]}; }
  /// The air's velocity over the ground at the current time [m/s]: steady() + gust().
  Eigen::Vector3d velocity() const { return steady() + gust(); }

  /// Moves the wind on by `dt` [s] (finite, > 0); throws InvalidArgumentError otherwise.
  void advance(double dt);

 private:
  /// A seeded stream of standard normal deviates (SplitMix64 + polar method), two per draw.
  struct NormalStream {
    std::uint64_t state = 0;
    double spare = 0.0;
    bool hasSpare = false;
  };
  static double nextNormal(NormalStream& stream);

  WindParameters parameters_;
  std::array<NormalStream, 3> streams_{};
  std::array<double, 3> gust_{};
  double time_ = 0.0;
};

}  // namespace stp
