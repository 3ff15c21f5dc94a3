#include "stp/safety/LoiterPlacement.hpp"

#include <cmath>
#include <string>

#include "detail/Format.hpp"

namespace stp {
namespace {

using detail::fixedDecimals;

constexpr double kCentreTolerance = 1e-6;  // [m] a loiter centre must be a cell centre

std::string describeNearest(const std::optional<Loiter>& l) {
  return l ? "; the nearest valid centre is (" + fixedDecimals(l->centreX) + ", " +
                 fixedDecimals(l->centreY) + ")"
           : std::string("; the map has no valid loiter centre");
}

}  // namespace

Loiter loiterAboutCell(const SafetyMap& map, CellIndex cell, LoiterDirection direction) {
  const GridGeometry& g = map.geometry();
  if (cell.col < 0 || cell.row < 0 || cell.col >= g.cols() || cell.row >= g.rows() ||
      map.validLoiterMask()(cell.col, cell.row) == 0) {
    throw InvalidArgumentError("the cell (" + std::to_string(cell.col) + ", " + std::to_string(cell.row) +
                               ") is not a valid loiter centre");
  }
  return {g.cellCentreX(cell.col), g.cellCentreY(cell.row), map.loiterAltitudeLayer()(cell.col, cell.row),
          map.parameters().loiterRadius, direction};
}

std::optional<Loiter> nearestValidLoiter(const SafetyMap& map, double x, double y,
                                         LoiterDirection direction) {
  const auto cell = map.nearestValidLoiterCell(x, y);
  if (!cell) return std::nullopt;
  return loiterAboutCell(map, *cell, direction);
}

Loiter placeLoiter(const SafetyMap& map, double x, double y, LoiterDirection direction) {
  if (!std::isfinite(x) || !std::isfinite(y)) throw InvalidArgumentError("loiter centre must be finite");
  const std::string where = "(" + fixedDecimals(x) + ", " + fixedDecimals(y) + ")";
  const auto cell = map.geometry().cellAt(x, y);
  if (!cell) {
    const auto n = nearestValidLoiter(map, x, y, direction);
    throw LoiterPlacementError("loiter centre " + where + " is off the map" + describeNearest(n),
                               LoiterRefusal::kOffMap, n);
  }
  if (map.validLoiterMask()(cell->col, cell->row) != 0) return loiterAboutCell(map, *cell, direction);
  const double floor = map.loiterFloorLayer()(cell->col, cell->row);
  const double ceiling = map.loiterCeilingLayer()(cell->col, cell->row);
  const auto n = nearestValidLoiter(map, x, y, direction);
  if (std::isnan(floor) || std::isnan(ceiling)) {
    throw LoiterPlacementError("the loiter circle about " + where +
                                   " reaches unknown terrain (the map edge or a nodata hole)" +
                                   describeNearest(n),
                               LoiterRefusal::kUnknownTerrain, n);
  }
  throw LoiterPlacementError("the loiter circle about " + where +
                                 " does not fit in the band: its floor H- is " + fixedDecimals(floor) +
                                 " m and its ceiling H+ " + fixedDecimals(ceiling) + " m" +
                                 describeNearest(n),
                             LoiterRefusal::kBandTooNarrow, n);
}

std::optional<std::string> loiterProblem(const TerrainBand& band, const Loiter& l) {
  const SafetyMap& m = band.map();
  if (!std::isfinite(l.centreX) || !std::isfinite(l.centreY) || !std::isfinite(l.altitude)) {
    return std::string("its centre or altitude is not finite");
  }
  if (!(std::abs(l.radius - m.parameters().loiterRadius) <= 1e-9 * m.parameters().loiterRadius)) {
    return "its radius " + fixedDecimals(l.radius, 2) + " m is not the map's loiter radius " +
           fixedDecimals(m.parameters().loiterRadius, 2) + " m";
  }
  const auto cell = m.geometry().cellAt(l.centreX, l.centreY);
  if (!cell) return std::string("its centre is off the map");
  if (std::abs(m.geometry().cellCentreX(cell->col) - l.centreX) > kCentreTolerance ||
      std::abs(m.geometry().cellCentreY(cell->row) - l.centreY) > kCentreTolerance) {
    return std::string("its centre is not a cell centre (build it with stp::placeLoiter)");
  }
  if (m.validLoiterMask()(cell->col, cell->row) == 0)
    return std::string("its centre is not a valid loiter centre");
  const double floor = m.loiterFloorLayer()(cell->col, cell->row);
  const double ceiling = m.loiterCeilingLayer()(cell->col, cell->row);
  if (!(l.altitude > floor && l.altitude < ceiling)) {
    return "its altitude " + fixedDecimals(l.altitude) + " m is outside the safe range (" +
           fixedDecimals(floor) + ", " + fixedDecimals(ceiling) + ") m";
  }
  const DubinsPath orbit = l.orbitFrom(0.0);
  if (!band.certifier().certify(orbit, orbit.maxVerticalSlope()).safe) {
    return std::string(
        "its circle leaves the band between D- and D+ (the map's loiter test is weaker than "
        "the band; use LoiterTest::kRing)");
  }
  return std::nullopt;
}

}  // namespace stp
