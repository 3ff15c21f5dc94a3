#include "CrsTransforms.hpp"

#include <sstream>

#include "stp/Error.hpp"

namespace stp::io {

OGRSpatialReference spatialReference(const std::string& definition, const std::string& what) {
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(definition.c_str()) != OGRERR_NONE)
    throw GeoreferenceError(what + ": GDAL cannot resolve the CRS '" + definition + "'");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

std::string nameOf(const OGRSpatialReference& srs) {
  const char* name = srs.GetName();
  return name != nullptr ? std::string(name) : std::string("unnamed CRS");
}

std::string authorityOf(const OGRSpatialReference& srs) {
  const char* code = srs.GetAuthorityCode(nullptr);
  const char* name = srs.GetAuthorityName(nullptr);
  if (code == nullptr || name == nullptr) return {};
  return std::string(name) + ":" + code;
}

void destroyTransform(OGRCoordinateTransformation* t) { OGRCoordinateTransformation::DestroyCT(t); }

namespace {

/// A CRS as projinfo accepts it: its code, "EPSG:h+v" for a compound of two coded parts, else its name.
std::string codeOf(const OGRSpatialReference& srs) {
  if (!authorityOf(srs).empty()) return authorityOf(srs);
  if (srs.IsCompound()) {
    const char* h = srs.GetAuthorityCode("COMPD_CS|PROJCS");
    const char* v = srs.GetAuthorityCode("COMPD_CS|VERT_CS");
    if (h != nullptr && v != nullptr) return std::string("EPSG:") + h + "+" + v;
  }
  return "'" + nameOf(srs) + "'";
}

}  // namespace

std::string missingGridHint(const OGRSpatialReference& from, const OGRSpatialReference& to) {
  std::ostringstream hint;
  hint << " (the geoid or datum grid it needs is probably not installed; `projinfo -s " << codeOf(from)
       << " -t " << codeOf(to)
       << " --spatial-test intersects` names it; grids come from https://cdn.proj.org, into a PROJ data "
          "folder, "
          "or with PROJ_NETWORK=ON)";
  return hint.str();
}

TransformPtr strictTransform(const OGRSpatialReference& from, const OGRSpatialReference& to,
                             const std::string& what) {
  OGRCoordinateTransformationOptions options;
  options.SetBallparkAllowed(false);
  OGRCoordinateTransformation* t = OGRCreateCoordinateTransformation(&from, &to, options);
  if (t == nullptr) {
    // GDAL's own message repeats both CRSs as WKT; ours names them.
    throw GeoreferenceError(what + ": PROJ has no transformation from " + nameOf(from) + " to " + nameOf(to) +
                            " on this machine other than a ballpark (no-op) one, which is refused" +
                            missingGridHint(from, to));
  }
  return TransformPtr(t, &destroyTransform);
}

}  // namespace stp::io
