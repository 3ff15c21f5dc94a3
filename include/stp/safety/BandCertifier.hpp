#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "stp/Error.hpp"
#include "stp/grid/Grid.hpp"

namespace stp {

/// Proves that a continuous path stays strictly inside the altitude band
/// lower(x, y) < z < upper(x, y) of two bilinear layers (D- and D+), or finds where it may not.
///
/// Why not points: a check of isolated samples misses a one-cell spike between two samples. Here
/// the path is cut into intervals [a, b]. With f(s) the margin to a layer (z - lower or upper - z)
/// and Lf a Lipschitz bound of f along the path, every s in [a, b] has
///   f(s) >= (f(a) + f(b) - Lf (b - a)) / 2,
/// so the interval is certified when that bound is positive; otherwise it is halved. Lf is
/// |dz/ds| + G |dp/ds| <= maxVerticalSlope + G, where G bounds the layer's gradient over the
/// bilinear patches that the interval's horizontal reach (a disk of radius (b - a) / 2 about the
/// middle sample, since |dp/ds| <= 1) can touch. G per patch is precomputed: on a bilinear patch
/// between centres, |dD/dx| <= max(|D10 - D00|, |D11 - D01|) / g and likewise for y.
///
/// Guarantee: when certify() says safe, every point of the path (not only the samples) is
/// strictly inside the band of the bilinearly interpolated layers, up to floating-point
/// rounding of the layer values; an unknown (NaN) layer value anywhere the path can reach is
/// never certified. Conservative: an interval still uncertified at `resolution` length fails,
/// so a path that grazes the band's edge within about Lf * resolution / 2 is refused.
///
/// Immutable after construction; certify() allocates nothing and may run on many threads.
class BandCertifier {
 public:
  /// Outcome of one certification.
  struct Result {
    bool safe = false;
    /// Arc length [m] of the first sample found outside the band (or where refinement gave up).
    double failureArcLength = 0.0;
    /// Certified lower bound [m] of min over s of (z - lower) and of (upper - z); only
    /// meaningful when safe (0 otherwise).
    double minLowerMargin = 0.0;
    double minUpperMargin = 0.0;
    std::size_t samples = 0;  ///< layer evaluations spent
  };

  /// `lower` and `upper` must share one geometry and outlive the certifier (it keeps references;
  /// temporaries are refused at compile time). `resolution` [m] is the shortest interval the
  /// certifier refines to before it gives up (fails closed). Throws InvalidArgumentError.
  BandCertifier(const FloatGrid& lower, const FloatGrid& upper, double resolution = 1e-3)
      : lower_(lower),
        upper_(upper),
        resolution_(resolution),
        lowerGradient_(patchGradientBounds(lower)),
        upperGradient_(patchGradientBounds(upper)) {
    if (lower.geometry() != upper.geometry()) {
      throw InvalidArgumentError("BandCertifier: the lower and upper layers have different grids");
    }
    if (!std::isfinite(resolution) || resolution <= 0.0) {
      throw InvalidArgumentError("BandCertifier: resolution must be finite and positive [m]");
    }
  }

  BandCertifier(FloatGrid&&, const FloatGrid&, double = 1e-3) = delete;
  BandCertifier(const FloatGrid&, FloatGrid&&, double = 1e-3) = delete;
  BandCertifier(FloatGrid&&, FloatGrid&&, double = 1e-3) = delete;

  const GridGeometry& geometry() const { return lower_.geometry(); }

  /// Whether (x, y, z) [m] is strictly inside the band; false off the map or next to unknown values.
  bool isInside(double x, double y, double z) const {
    const auto lo = sampleBilinear(lower_, x, y);
    const auto hi = sampleBilinear(upper_, x, y);
    return lo && hi && z > *lo && z < *hi;
  }

  /// Certifies a path. `Path` provides `double length() const` and `stateAt(double s) const`
  /// returning a value with members x, y, z [m]; `maxVerticalSlope` bounds |dz/ds| along it
  /// (sin of the steepest flight-path angle; the horizontal speed |dp/ds| must be <= 1, as for
  /// arc-length-parameterised paths). Throws InvalidArgumentError for a negative or non-finite slope.
  template <typename Path>
  Result certify(const Path& path, double maxVerticalSlope) const {
    if (!std::isfinite(maxVerticalSlope) || maxVerticalSlope < 0.0) {
      throw InvalidArgumentError("BandCertifier: maxVerticalSlope must be finite and >= 0");
    }
    Result result;
    result.minLowerMargin = std::numeric_limits<double>::infinity();
    result.minUpperMargin = std::numeric_limits<double>::infinity();
    const double total = path.length();
    if (!std::isfinite(total) || total < 0.0) return fail(result, 0.0);
    // Coarse intervals reach at most half a cell either side of their middle sample.
    const double coarse = geometry().cellSize();
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(total / coarse)));
    Margins left;
    if (!evaluate(path.stateAt(0.0), left, result)) return fail(result, 0.0);
    for (std::size_t i = 0; i < pieces; ++i) {
      const double a = total * static_cast<double>(i) / static_cast<double>(pieces);
      const double b =
          i + 1 == pieces ? total : total * static_cast<double>(i + 1) / static_cast<double>(pieces);
      Margins right;
      if (!evaluate(path.stateAt(b), right, result)) return fail(result, b);
      double failure = 0.0;
      if (!certifyInterval(path, maxVerticalSlope, a, b, left, right, result, failure, 0)) {
        return fail(result, failure);
      }
      left = right;
    }
    result.safe = true;
    return result;
  }

 private:
  struct Margins {
    double lower = 0.0;  // z - lower(x, y)
    double upper = 0.0;  // upper(x, y) - z
    double x = 0.0;
    double y = 0.0;
  };

  static Result fail(Result result, double s) {
    result.safe = false;
    result.failureArcLength = s;
    result.minLowerMargin = 0.0;
    result.minUpperMargin = 0.0;
    return result;
  }

  template <typename State>
  bool evaluate(const State& state, Margins& margins, Result& result) const {
    ++result.samples;
    const auto lo = sampleBilinear(lower_, state.x, state.y);
    const auto hi = sampleBilinear(upper_, state.x, state.y);
    if (!lo || !hi) return false;
    margins = {state.z - *lo, *hi - state.z, state.x, state.y};
    return margins.lower > 0.0 && margins.upper > 0.0;
  }

  template <typename Path>
  bool certifyInterval(const Path& path, double slope, double a, double b, const Margins& left,
                       const Margins& right, Result& result, double& failure, int depth) const {
    const double width = b - a;
    const double middle = 0.5 * (a + b);
    Margins centre;
    if (!evaluate(path.stateAt(middle), centre, result)) {
      failure = middle;
      return false;
    }
    // Each half [a, m] and [m, b] reaches at most width / 4 beyond its middle; bound the gradient
    // over the disk of radius width / 2 about the centre sample, which covers both halves.
    const double reach = 0.5 * width;
    const double lowerLipschitz = slope + gradientBound(lowerGradient_, centre.x, centre.y, reach);
    const double upperLipschitz = slope + gradientBound(upperGradient_, centre.x, centre.y, reach);
    const double half = 0.5 * width;
    const double lowerBoundLeft = 0.5 * (left.lower + centre.lower - lowerLipschitz * half);
    const double lowerBoundRight = 0.5 * (centre.lower + right.lower - lowerLipschitz * half);
    const double upperBoundLeft = 0.5 * (left.upper + centre.upper - upperLipschitz * half);
    const double upperBoundRight = 0.5 * (centre.upper + right.upper - upperLipschitz * half);
    const bool leftDone = lowerBoundLeft > 0.0 && upperBoundLeft > 0.0;
    const bool rightDone = lowerBoundRight > 0.0 && upperBoundRight > 0.0;
    if (leftDone) {
      result.minLowerMargin = std::min(result.minLowerMargin, lowerBoundLeft);
      result.minUpperMargin = std::min(result.minUpperMargin, upperBoundLeft);
    }
    if (rightDone) {
      result.minLowerMargin = std::min(result.minLowerMargin, lowerBoundRight);
      result.minUpperMargin = std::min(result.minUpperMargin, upperBoundRight);
    }
    if (leftDone && rightDone) return true;
    if (half < resolution_ || depth > 60) {
      failure = middle;
      return false;
    }
    if (!leftDone && !certifyInterval(path, slope, a, middle, left, centre, result, failure, depth + 1)) {
      return false;
    }
    return rightDone || certifyInterval(path, slope, middle, b, centre, right, result, failure, depth + 1);
  }

  /// Largest patch gradient bound over the patches that points within `reach` [m] of (x, y) use.
  double gradientBound(const FloatGrid& bounds, double x, double y, double reach) const {
    const GridGeometry& g = geometry();
    const double reachCells = reach / g.cellSize();
    const auto lastCol = static_cast<double>(std::max<std::ptrdiff_t>(g.cols() - 2, 0));
    const auto lastRow = static_cast<double>(std::max<std::ptrdiff_t>(g.rows() - 2, 0));
    const double fc = g.fractionalCol(x);
    const double fr = g.fractionalRow(y);
    const auto c0 = static_cast<std::ptrdiff_t>(std::clamp(std::floor(fc - reachCells), 0.0, lastCol));
    const auto c1 = static_cast<std::ptrdiff_t>(std::clamp(std::floor(fc + reachCells), 0.0, lastCol));
    const auto r0 = static_cast<std::ptrdiff_t>(std::clamp(std::floor(fr - reachCells), 0.0, lastRow));
    const auto r1 = static_cast<std::ptrdiff_t>(std::clamp(std::floor(fr + reachCells), 0.0, lastRow));
    double worst = 0.0;
    for (std::ptrdiff_t r = r0; r <= r1; ++r) {
      for (std::ptrdiff_t c = c0; c <= c1; ++c) {
        const double v = bounds(c, r);
        if (!(v <= worst)) {
          // An unknown (NaN) patch means "no bound": return at once. (Keeping it in `worst`
          // lost it to the next finite cell, since !(v <= NaN) holds, and let a path cross a
          // patch with an unknown corner between its samples.)
          if (std::isnan(v)) return std::numeric_limits<double>::infinity();
          worst = v;
        }
      }
    }
    return worst;
  }

  /// Per patch (c, r) .. (c + 1, r + 1) of cell centres: a bound of the bilinear gradient norm.
  /// Stored at (c, r); the last row and column are unused (a 1-wide grid has no patches: its
  /// interpolation is constant along that axis, bound 0 there).
  static FloatGrid patchGradientBounds(const FloatGrid& layer) {
    const GridGeometry& g = layer.geometry();
    FloatGrid bounds(g, 0.0f);
    const double inverse = 1.0 / g.cellSize();
    const std::ptrdiff_t patchCols = std::max<std::ptrdiff_t>(g.cols() - 1, 1);
    const std::ptrdiff_t patchRows = std::max<std::ptrdiff_t>(g.rows() - 1, 1);
    for (std::ptrdiff_t r = 0; r < patchRows; ++r) {
      const std::ptrdiff_t r1 = std::min(r + 1, g.rows() - 1);
      for (std::ptrdiff_t c = 0; c < patchCols; ++c) {
        const std::ptrdiff_t c1 = std::min(c + 1, g.cols() - 1);
        const double d00 = layer(c, r);
        const double d10 = layer(c1, r);
        const double d01 = layer(c, r1);
        const double d11 = layer(c1, r1);
        // A patch with an unknown corner has no bound. Tested explicitly: std::max(finite, NaN)
        // returns the finite value, so a NaN in the second argument vanished from the bound and a
        // path could clip such a patch between its samples.
        if (std::isnan(d00) || std::isnan(d10) || std::isnan(d01) || std::isnan(d11)) {
          bounds(c, r) = std::numeric_limits<float>::quiet_NaN();
          continue;
        }
        const double ax = std::max(std::abs(d10 - d00), std::abs(d11 - d01)) * inverse;
        const double ay = std::max(std::abs(d01 - d00), std::abs(d11 - d10)) * inverse;
        // Rounded up to float so the stored bound never falls below the true one.
        const double norm = std::sqrt(ax * ax + ay * ay);
        float stored = static_cast<float>(norm);
        if (static_cast<double>(stored) < norm)
          stored = std::nextafter(stored, std::numeric_limits<float>::infinity());
        bounds(c, r) = stored;
      }
    }
    return bounds;
  }

  const FloatGrid& lower_;
  const FloatGrid& upper_;
  double resolution_;
  FloatGrid lowerGradient_;
  FloatGrid upperGradient_;
};

}  // namespace stp
