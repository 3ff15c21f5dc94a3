#pragma once

#include <memory>
#include <optional>
#include <string>

#include "stp/grid/GridGeometry.hpp"

/// From the DEM's projected CRS to WGS 84 longitude / latitude for the exports, with the heights
/// in an explicit, labelled vertical reference. PROJ does the work through GDAL inside the
/// library; nothing of either leaks into this header.
namespace stp {

/// Which heights an export carries.
enum class HeightReference {
  /// The DEM's own heights, unchanged: orthometric heights in the DEM's vertical datum (for
  /// swissALTI3D: LN02). The planner's band is computed in these.
  kDem,
  /// Heights above the EGM96 geoid (EPSG:5773): the "AMSL" most autopilots use.
  kEgm96,
  /// Heights above the WGS 84 ellipsoid (EPSG:4979): raw GNSS heights, RFC 7946 GeoJSON.
  kEllipsoid,
};

/// "dem", "egm96" or "ellipsoid".
const char* toString(HeightReference reference);

/// A WGS 84 position: longitude and latitude [deg], height [m] in the transform's reference.
struct GeodeticPoint {
  double longitude = 0.0;
  double latitude = 0.0;
  double height = 0.0;
};

/// Transforms (x, y, z) of the DEM's CRS and vertical datum to WGS 84 (lon, lat) and a height in
/// the chosen reference. Operations PROJ marks as "ballpark" (a no-op standing in for a missing
/// datum shift or geoid grid) are refused: a height conversion that PROJ cannot do properly with
/// the grids on this machine throws at construction instead of silently returning the input.
/// Not thread-safe (one instance per thread).
class GeodeticTransform {
 public:
  /// `geometry` gives the DEM's horizontal CRS (its WKT) and a probe point (its centre) at which
  /// the whole conversion is tried once. `demVerticalCrs` names the DEM's vertical datum ("EPSG:5728"
  /// for LN02, any definition GDAL accepts); empty takes it from a compound CRS in the file, or
  /// leaves it undeclared, which is fine for kDem and refused for kEgm96 and kEllipsoid.
  /// Throws GeoreferenceError when the CRS is missing or not resolvable, the vertical definition is
  /// not a vertical CRS, the DEM's vertical datum is undeclared for a conversion, or PROJ has no
  /// non-ballpark operation that works here (the message names what is missing).
  GeodeticTransform(const GridGeometry& geometry, HeightReference target,
                    const std::string& demVerticalCrs = {});
  ~GeodeticTransform();
  GeodeticTransform(GeodeticTransform&&) noexcept;
  GeodeticTransform& operator=(GeodeticTransform&&) noexcept;

  /// (x, y) [m, DEM CRS], z [m, DEM vertical datum] to WGS 84. Throws GeoreferenceError when
  /// PROJ fails for this point (e.g. outside a grid's extent).
  GeodeticPoint toWgs84(double x, double y, double z) const;

  HeightReference target() const;
  /// What the output heights are, for file labels: e.g. "EGM96 height (EPSG:5773)", "WGS 84
  /// ellipsoidal height (EPSG:4979)", "DEM heights, LN02 height" or "DEM heights (vertical datum
  /// not declared by the DEM)".
  const std::string& heightLabel() const;
  /// The DEM's vertical datum as declared (a name), or empty when undeclared.
  const std::string& demVerticalDatum() const;
  /// Name of the horizontal CRS of the DEM, e.g. "CH1903 / LV03".
  const std::string& demCrsName() const;

  /// EGM96 geoid undulation N [m] (ellipsoidal minus EGM96 height) at a WGS 84 position, from
  /// PROJ's EGM96 grid; nullopt when the grid is not installed.
  static std::optional<double> egm96Undulation(double longitude, double latitude);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stp
