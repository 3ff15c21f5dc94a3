#include "stp/io/GeodeticTransform.hpp"

#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <sstream>

#include "CrsTransforms.hpp"
#include "GdalSession.hpp"
#include "stp/Error.hpp"

namespace stp {

const char* toString(HeightReference reference) {
  switch (reference) {
    case HeightReference::kDem:
      return "dem";
    case HeightReference::kEgm96:
      return "egm96";
    case HeightReference::kEllipsoid:
      return "ellipsoid";
  }
  return "unknown";
}

class GeodeticTransform::Impl {
 public:
  HeightReference target = HeightReference::kDem;
  io::TransformPtr horizontal{nullptr, &io::destroyTransform};
  io::TransformPtr vertical{nullptr, &io::destroyTransform};  // 3D, only for kEgm96 / kEllipsoid
  std::string label;
  std::string verticalDatum;
  std::string crsName;
};

GeodeticTransform::GeodeticTransform(const GridGeometry& geometry, HeightReference target,
                                     const std::string& demVerticalCrs)
    : impl_(std::make_unique<Impl>()) {
  io::GdalErrorCapture errors;
  impl_->target = target;
  if (geometry.crsWkt().empty())
    throw GeoreferenceError("exports need the DEM's CRS to compute WGS 84 coordinates; the grid has none");
  OGRSpatialReference dem = io::spatialReference(geometry.crsWkt(), "DEM CRS");
  OGRSpatialReference horizontal = dem;
  std::optional<OGRSpatialReference> vertical;
  if (dem.IsCompound()) {
    horizontal.StripVertical();
    if (const char* v = dem.GetAttrValue("COMPD_CS|VERT_CS"); v != nullptr)
      impl_->verticalDatum = v;
    else
      impl_->verticalDatum = io::nameOf(dem);
  }
  if (!demVerticalCrs.empty()) {
    OGRSpatialReference v = io::spatialReference(demVerticalCrs, "DEM vertical datum");
    if (!v.IsVertical())
      throw GeoreferenceError("DEM vertical datum: '" + demVerticalCrs + "' is not a vertical CRS");
    vertical = v;
    impl_->verticalDatum =
        io::nameOf(v) + (io::authorityOf(v).empty() ? "" : " (" + io::authorityOf(v) + ")");
  }
  impl_->crsName = io::nameOf(horizontal);

  OGRSpatialReference wgs84 = io::spatialReference("EPSG:4326", "WGS 84");
  impl_->horizontal = io::strictTransform(horizontal, wgs84, "horizontal");

  if (target == HeightReference::kDem) {
    impl_->label = impl_->verticalDatum.empty() ? "DEM heights (vertical datum not declared by the DEM)"
                                                : "DEM heights, " + impl_->verticalDatum;
  } else {
    const bool egm96 = target == HeightReference::kEgm96;
    OGRSpatialReference to = io::spatialReference(egm96 ? "EPSG:4326+5773" : "EPSG:4979", "target");
    impl_->label = egm96 ? "EGM96 height (EPSG:5773)" : "WGS 84 ellipsoidal height (EPSG:4979)";
    OGRSpatialReference from = dem;
    if (vertical) {
      from.Clear();
      if (from.SetCompoundCS((io::nameOf(horizontal) + " + " + io::nameOf(*vertical)).c_str(), &horizontal,
                             &*vertical) != OGRERR_NONE)
        throw GeoreferenceError("cannot combine the DEM CRS with the vertical datum '" + demVerticalCrs +
                                "'");
      from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    } else if (!dem.IsCompound()) {
      throw GeoreferenceError(
          std::string("heights in ") + toString(target) +
          " need the DEM's vertical datum, which the file does not declare: name it (e.g. EPSG:5728 for the "
          "LN02 "
          "heights of swissALTI3D in LV03, EPSG:5729 for LHN95) or keep the DEM's heights");
    }
    impl_->vertical = io::strictTransform(from, to, "heights to " + impl_->label);
    // Try it once: PROJ may accept an operation whose grid is missing and fail only per point.
    double px = geometry.centreX();
    double py = geometry.centreY();
    double pz = 0.0;
    int ok = FALSE;
    CPLErrorReset();
    if (!impl_->vertical->Transform(1, &px, &py, &pz, nullptr, &ok) || !ok || !std::isfinite(pz)) {
      throw GeoreferenceError("heights to " + impl_->label + ": PROJ cannot convert from " +
                              io::nameOf(from) + " at the DEM centre: " +
                              errors.lastMessage("no message from PROJ") + io::missingGridHint(from, to));
    }
  }
}

GeodeticTransform::~GeodeticTransform() = default;
GeodeticTransform::GeodeticTransform(GeodeticTransform&&) noexcept = default;
GeodeticTransform& GeodeticTransform::operator=(GeodeticTransform&&) noexcept = default;

GeodeticPoint GeodeticTransform::toWgs84(double x, double y, double z) const {
  io::GdalErrorCapture errors;
  double lon = x;
  double lat = y;
  int ok = FALSE;
  if (!impl_->horizontal->Transform(1, &lon, &lat, nullptr, nullptr, &ok) || !ok || !std::isfinite(lon) ||
      !std::isfinite(lat)) {
    std::ostringstream where;
    where.precision(12);
    where << "(" << x << ", " << y << ")";
    throw GeoreferenceError("cannot transform " + where.str() + " to WGS 84: " + errors.lastMessage());
  }
  double height = z;
  if (impl_->vertical) {
    double vx = x;
    double vy = y;
    if (!impl_->vertical->Transform(1, &vx, &vy, &height, nullptr, &ok) || !ok || !std::isfinite(height)) {
      std::ostringstream where;
      where.precision(12);
      where << "(" << x << ", " << y << ", " << z << ")";
      throw GeoreferenceError("cannot convert the height at " + where.str() + " to " + impl_->label + ": " +
                              errors.lastMessage());
    }
  }
  return {lon, lat, height};
}

HeightReference GeodeticTransform::target() const { return impl_->target; }
const std::string& GeodeticTransform::heightLabel() const { return impl_->label; }
const std::string& GeodeticTransform::demVerticalDatum() const { return impl_->verticalDatum; }
const std::string& GeodeticTransform::demCrsName() const { return impl_->crsName; }

std::optional<double> GeodeticTransform::egm96Undulation(double longitude, double latitude) {
  io::GdalErrorCapture errors;
  OGRSpatialReference from = io::spatialReference("EPSG:4326+5773", "EGM96");
  OGRSpatialReference to = io::spatialReference("EPSG:4979", "WGS 84 3D");
  OGRCoordinateTransformationOptions options;
  options.SetBallparkAllowed(false);
  io::TransformPtr t(OGRCreateCoordinateTransformation(&from, &to, options), &io::destroyTransform);
  if (!t) return std::nullopt;
  double x = longitude;
  double y = latitude;
  double z = 0.0;
  int ok = FALSE;
  if (!t->Transform(1, &x, &y, &z, nullptr, &ok) || !ok || !std::isfinite(z)) return std::nullopt;
  return z;
}

}  // namespace stp
