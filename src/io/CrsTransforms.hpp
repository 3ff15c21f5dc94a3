#pragma once

// Private to src/io: CRSs and transformations between them through OGR/PROJ, as the geodetic
// transform and the reprojection of DEMs use them.

#include <ogr_spatialref.h>

#include <memory>
#include <string>

namespace stp::io {

void destroyTransform(OGRCoordinateTransformation* t);

/// A transformation, or none: TransformPtr{nullptr, &destroyTransform}.
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, void (*)(OGRCoordinateTransformation*)>;

/// A CRS given as "EPSG:2056", PROJ or WKT text, with longitude (easting) as x whatever the
/// authority's axis order. Throws GeoreferenceError naming `what` when GDAL cannot resolve it.
OGRSpatialReference spatialReference(const std::string& definition, const std::string& what);

/// The CRS's name, "unnamed CRS" when it has none.
std::string nameOf(const OGRSpatialReference& srs);

/// "EPSG:2056", or empty when the CRS has no authority code.
std::string authorityOf(const OGRSpatialReference& srs);

/// Why PROJ may have no transformation between two CRSs on this machine, and how to find out.
std::string missingGridHint(const OGRSpatialReference& from, const OGRSpatialReference& to);

/// A transformation that never falls back to a ballpark (no-op) operation. Throws
/// GeoreferenceError naming `what` when PROJ has no other.
TransformPtr strictTransform(const OGRSpatialReference& from, const OGRSpatialReference& to,
                             const std::string& what);

}  // namespace stp::io
