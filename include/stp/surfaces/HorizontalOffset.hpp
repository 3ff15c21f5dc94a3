#pragma once

#include "stp/grid/Grid.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp {

/// Horizontal offset surfaces for loiter radius R [m] (paper Eq. loiter_position_surface), over
/// the cells of the loiter test (the disk of centres within R, or the ring of cells a circle of
/// radius R passes over with their bilinear neighbours):
///   loiter floor   H-(m) = max of D- over the test cells about m,
///   loiter ceiling H+(m) = min of D+ over the test cells about m.
/// With MapEdge::kForbid the result is NaN wherever a test cell is off the map or NaN in the
/// input; with kIgnore those cells are skipped (NaN only when none is left).
/// Throws InvalidArgumentError for a non-finite or non-positive radius or threads < 1, and
/// ResourceLimitError when the radius spans more than 1024 cells.
FloatGrid computeLoiterFloor(const FloatGrid& minSurface, double loiterRadius,
                             MapEdge mapEdge = MapEdge::kForbid, LoiterTest test = LoiterTest::kRing,
                             int threads = 1);

/// See computeLoiterFloor; the minimum of the maximum-clearance surface D+.
FloatGrid computeLoiterCeiling(const FloatGrid& maxSurface, double loiterRadius,
                               MapEdge mapEdge = MapEdge::kForbid, LoiterTest test = LoiterTest::kRing,
                               int threads = 1);

}  // namespace stp
