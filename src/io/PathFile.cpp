// path.json: the lossless record of a planned path (PathFile.hpp).

#include "stp/io/PathFile.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "Json.hpp"
#include "stp/Error.hpp"
#include "stp/io/MissionExport.hpp"

namespace stp {
namespace {

using util::Json;

// Files above this are refused before they are read: a path of some 200 000 segments.
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;
// Rounding the planner's limits may leave in a segment: relative for the curvature, [rad] for angles.
constexpr double kLimitSlack = 1e-9;

struct Named {
  const char* name;
  int value;
};

constexpr Named kKinds[] = {{"left_arc", static_cast<int>(DubinsSegmentKind::kLeftArc)},
                            {"right_arc", static_cast<int>(DubinsSegmentKind::kRightArc)},
                            {"straight", static_cast<int>(DubinsSegmentKind::kStraight)},
                            {"helix", static_cast<int>(DubinsSegmentKind::kHelix)}};

const char* kindName(DubinsSegmentKind kind) {
  for (const Named& k : kKinds)
    if (k.value == static_cast<int>(kind)) return k.name;
  return "unknown";
}

/// An error's message without its code's prefix, to be wrapped in another error.
std::string messageOf(const Error& e) {
  const std::string what = e.what();
  const std::string prefix = std::string(toString(e.code())) + ": ";
  return what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
}

// --- Consistency shared by the writer and the reader ----------------------------------------

/// A field (as `path.segments[3].length`) and what is wrong with it.
struct Problem {
  std::string field;
  std::string what;
};

/// The first value of a complete record that is out of its domain or inconsistent with the
/// others (the path's joins are FlightPath::fromSegments' business).
std::optional<Problem> recordProblem(const PlannedPathRecord& r) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (r.dem.cols < 1) return Problem{"dem.cols", "the grid needs at least one column"};
  if (r.dem.rows < 1) return Problem{"dem.rows", "the grid needs at least one row"};
  if (!positive(r.dem.cellSize)) return Problem{"dem.cell_size", "must be positive"};
  if (r.dem.reprojection) {
    if (r.dem.reprojection->targetCrs.empty()) return Problem{"dem.reprojection.target_crs", "is empty"};
    if (!positive(r.dem.reprojection->resolution))
      return Problem{"dem.reprojection.resolution", "must be positive"};
    if (r.dem.reprojection->resolution != r.dem.cellSize)
      return Problem{"dem.reprojection.resolution", "is not the grid's cell size"};
  }
  try {
    SurfaceParameters band = r.band;
    band.threads = 1;
    band.validate();
  } catch (const InvalidArgumentError& e) {
    return Problem{"band", messageOf(e)};
  }
  if (!positive(r.limits.turnRadius)) return Problem{"limits.turn_radius", "must be positive"};
  if (!(std::isfinite(r.trackingMargin) && r.trackingMargin >= 0.0))
    return Problem{"planning.tracking_margin", "must be finite and >= 0"};
  if (r.windEnvelope) {
    try {
      (void)deriveWindAwareLimits(*r.windEnvelope);
    } catch (const Error& e) {
      return Problem{"planning.wind_envelope", messageOf(e)};
    }
  }
  for (const auto& [angle, field] : {std::pair{r.limits.maxClimbAngle, "limits.max_climb_angle"},
                                     std::pair{r.limits.maxDescentAngle, "limits.max_descent_angle"}}) {
    if (!(angle > 0.0 && angle < kPi / 2.0)) return Problem{field, "must lie in (0, pi/2) rad"};
  }
  for (const auto& [loiter, name] :
       {std::pair{&r.start, "start_loiter"}, std::pair{&r.goal, "goal_loiter"}}) {
    if (!positive(loiter->radius)) return Problem{std::string(name) + ".radius", "must be positive"};
  }
  const double maxCurvature = (1.0 / r.limits.turnRadius) * (1.0 + kLimitSlack);
  for (std::size_t i = 0; i < r.path.segmentCount(); ++i) {
    const DubinsSegment& s = r.path.segments()[i];
    const std::string field = "path.segments[" + std::to_string(i) + "]";
    if (std::abs(s.curvature) > maxCurvature)
      return Problem{field + ".curvature", "turns tighter than limits.turn_radius"};
    if (s.flightPathAngle > r.limits.maxClimbAngle + kLimitSlack)
      return Problem{field + ".flight_path_angle", "climbs more steeply than limits.max_climb_angle"};
    if (s.flightPathAngle < -r.limits.maxDescentAngle - kLimitSlack)
      return Problem{field + ".flight_path_angle", "descends more steeply than limits.max_descent_angle"};
  }
  return std::nullopt;
}

// --- Writing ----------------------------------------------------------------------------------

/// `value` for the field `field`; InvalidArgumentError when JSON cannot carry it.
Json finite(double value, const std::string& field) {
  if (!std::isfinite(value))
    throw InvalidArgumentError("pathJson: " + field + " is not finite (JSON has no NaN or infinity)");
  return Json(value);
}

Json stateJson(const DubinsState& s, const std::string& field) {
  return {{"x", finite(s.x, field + ".x")},
          {"y", finite(s.y, field + ".y")},
          {"z", finite(s.z, field + ".z")},
          {"heading", finite(s.heading, field + ".heading")}};
}

Json loiterJson(const Loiter& l, const std::string& field) {
  return {{"centre_x", finite(l.centreX, field + ".centre_x")},
          {"centre_y", finite(l.centreY, field + ".centre_y")},
          {"altitude", finite(l.altitude, field + ".altitude")},
          {"radius", finite(l.radius, field + ".radius")},
          {"direction", toString(l.direction)}};
}

/// How the path was planned beyond its limits: the tracking margin and the wind envelope (null
/// for still-air limits).
Json planningJson(const PlannedPathRecord& r) {
  Json envelope = nullptr;
  if (r.windEnvelope) {
    const std::string field = "planning.wind_envelope";
    const AircraftParameters& a = r.windEnvelope->aircraft;
    envelope = {{"airspeed", finite(a.airspeed, field + ".airspeed")},
                {"max_bank", finite(a.maxBank, field + ".max_bank")},
                {"max_climb_angle", finite(a.maxClimbAngle, field + ".max_climb_angle")},
                {"max_descent_angle", finite(a.maxDescentAngle, field + ".max_descent_angle")},
                {"max_wind_speed", finite(r.windEnvelope->maxWindSpeed, field + ".max_wind_speed")},
                {"control_reserve", finite(r.windEnvelope->controlReserve, field + ".control_reserve")}};
  }
  return {{"tracking_margin", finite(r.trackingMargin, "planning.tracking_margin")},
          {"wind_envelope", std::move(envelope)}};
}

// --- Reading ----------------------------------------------------------------------------------

/// Reads one parsed document, naming the source and the field in every error.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw UnsupportedFormatError("'" + source_ + "': " + (field.empty() ? "" : field + ": ") + what);
  }

  /// `json` as an object holding exactly `keys` (a missing or an unknown one is an error).
  const Json& object(const Json& json, const std::string& field,
                     std::initializer_list<const char*> keys) const {
    if (!json.is_object()) fail(field, std::string("expected an object, got ") + json.type_name());
    for (const char* key : keys)
      if (!json.contains(key)) fail(join(field, key), "missing");
    for (const auto& item : json.items()) {
      bool known = false;
      for (const char* key : keys) known = known || item.key() == key;
      if (!known)
        fail(join(field, item.key()), "not a field of " + std::string(kPathFileFormat) + " version " +
                                          std::to_string(kPathFileVersion));
    }
    return json;
  }

  double number(const Json& parent, const std::string& field, const char* key) const {
    const Json& v = parent.at(key);
    if (!v.is_number()) fail(join(field, key), std::string("expected a number, got ") + describe(v));
    const double value = v.get<double>();
    if (!std::isfinite(value)) fail(join(field, key), "not a finite number");
    return value;
  }

  std::ptrdiff_t integer(const Json& parent, const std::string& field, const char* key) const {
    const Json& v = parent.at(key);
    if (!v.is_number_integer())
      fail(join(field, key), std::string("expected an integer, got ") + describe(v));
    // Far beyond any grid or version, and safe to convert.
    constexpr std::int64_t kLargest = std::int64_t{1} << 40;
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(kLargest))
      fail(join(field, key), "out of range");
    const auto n = v.get<std::int64_t>();
    if (n < -kLargest || n > kLargest) fail(join(field, key), "out of range");
    return static_cast<std::ptrdiff_t>(n);
  }

  std::string text(const Json& parent, const std::string& field, const char* key) const {
    const Json& v = parent.at(key);
    if (!v.is_string()) fail(join(field, key), std::string("expected a string, got ") + describe(v));
    return v.get<std::string>();
  }

  /// One of `names` (given as name and value pairs).
  template <typename Enum, std::size_t N>
  Enum choice(const Json& parent, const std::string& field, const char* key,
              const std::pair<const char*, Enum> (&names)[N]) const {
    const std::string value = text(parent, field, key);
    std::string known;
    for (const auto& [name, e] : names) {
      if (value == name) return e;
      known += (known.empty() ? "" : ", ") + std::string(name);
    }
    fail(join(field, key), "'" + value + "' is none of " + known);
  }

  DubinsState state(const Json& json, const std::string& field) const {
    const Json& o = object(json, field, {"x", "y", "z", "heading"});
    return {number(o, field, "x"), number(o, field, "y"), number(o, field, "z"), number(o, field, "heading")};
  }

  Loiter loiter(const Json& json, const std::string& field) const {
    const Json& o = object(json, field, {"centre_x", "centre_y", "altitude", "radius", "direction"});
    Loiter l;
    l.centreX = number(o, field, "centre_x");
    l.centreY = number(o, field, "centre_y");
    l.altitude = number(o, field, "altitude");
    l.radius = number(o, field, "radius");
    l.direction = choice(o, field, "direction", kDirections);
    return l;
  }

  DubinsSegment segment(const Json& json, const std::string& field) const {
    const Json& o = object(json, field, {"kind", "start", "length", "curvature", "flight_path_angle"});
    DubinsSegment s;
    const std::string kind = text(o, field, "kind");
    bool known = false;
    for (const Named& k : kKinds) {
      if (kind == k.name) {
        s.kind = static_cast<DubinsSegmentKind>(k.value);
        known = true;
      }
    }
    if (!known) fail(join(field, "kind"), "'" + kind + "' is none of left_arc, right_arc, straight, helix");
    s.start = state(o.at("start"), join(field, "start"));
    s.length = number(o, field, "length");
    s.curvature = number(o, field, "curvature");
    s.flightPathAngle = number(o, field, "flight_path_angle");
    return s;
  }

  static constexpr std::pair<const char*, LoiterDirection> kDirections[] = {
      {"ccw", LoiterDirection::kCounterClockwise}, {"cw", LoiterDirection::kClockwise}};
  static constexpr std::pair<const char*, MapEdge> kMapEdges[] = {{"forbid", MapEdge::kForbid},
                                                                  {"ignore", MapEdge::kIgnore}};
  static constexpr std::pair<const char*, TerrainModel> kTerrains[] = {{"bilinear", TerrainModel::kBilinear},
                                                                       {"samples", TerrainModel::kSamples}};
  static constexpr std::pair<const char*, LoiterTest> kLoiterTests[] = {{"ring", LoiterTest::kRing},
                                                                        {"disk", LoiterTest::kDisk}};

 private:
  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  static std::string describe(const Json& v) {
    return v.is_string() ? "the string " + v.dump() : std::string(v.type_name());
  }

  std::string source_;
};

/// Parses JSON text, refusing duplicate keys in an object (the last one would silently win).
Json parseStrict(const std::string& text, const Reader& reader) {
  std::vector<std::set<std::string>> keys;
  const auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end && !keys.empty()) keys.pop_back();
    if (event == Event::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
      reader.fail("", "the key '" + parsed.get<std::string>() + "' appears twice in one object");
    return true;
  };
  try {
    return Json::parse(text, callback);
  } catch (const nlohmann::json::exception& e) {
    reader.fail("", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

std::string pathJson(const PlannedPathRecord& record) {
  const FlightPath& path = record.path;
  if (path.empty()) throw InvalidArgumentError("pathJson: the path is empty (it has no start state)");
  // Every number must be finite before anything else is asked of it.
  Json segments = Json::array();
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    const DubinsSegment& s = path.segments()[i];
    const std::string field = "path.segments[" + std::to_string(i) + "]";
    segments.push_back({{"kind", kindName(s.kind)},
                        {"start", stateJson(s.start, field + ".start")},
                        {"length", finite(s.length, field + ".length")},
                        {"curvature", finite(s.curvature, field + ".curvature")},
                        {"flight_path_angle", finite(s.flightPathAngle, field + ".flight_path_angle")}});
  }
  const PlannedDem& dem = record.dem;
  const SurfaceParameters& band = record.band;
  const DubinsAirplaneLimits& limits = record.limits;
  Json demJson{{"file", dem.file},
               {"crs_name", dem.crsName},
               {"cols", dem.cols},
               {"rows", dem.rows},
               {"origin_x", finite(dem.originX, "dem.origin_x")},
               {"origin_y", finite(dem.originY, "dem.origin_y")},
               {"cell_size", finite(dem.cellSize, "dem.cell_size")}};
  if (dem.reprojection) {
    demJson["reprojection"] = {
        {"target_crs", dem.reprojection->targetCrs},
        {"resolution", finite(dem.reprojection->resolution, "dem.reprojection.resolution")}};
  }
  Json json{{"format", kPathFileFormat},
            {"version", dem.reprojection ? kPathFileReprojectedVersion : kPathFileVersion},
            {"dem", std::move(demJson)},
            {"band",
             {{"min_clearance", finite(band.minClearance, "band.min_clearance")},
              {"max_clearance", finite(band.maxClearance, "band.max_clearance")},
              {"loiter_radius", finite(band.loiterRadius, "band.loiter_radius")},
              {"map_edge", toString(band.mapEdge)},
              {"terrain", toString(band.terrain)},
              {"loiter_test", toString(band.loiterTest)}}},
            {"limits",
             {{"turn_radius", finite(limits.turnRadius, "limits.turn_radius")},
              {"max_climb_angle", finite(limits.maxClimbAngle, "limits.max_climb_angle")},
              {"max_descent_angle", finite(limits.maxDescentAngle, "limits.max_descent_angle")}}},
            {"planning", planningJson(record)},
            {"start_loiter", loiterJson(record.start, "start_loiter")},
            {"goal_loiter", loiterJson(record.goal, "goal_loiter")},
            {"path",
             {{"length", finite(path.length(), "path.length")},
              {"start", stateJson(path.startState(), "path.start")},
              {"end", stateJson(path.endState(), "path.end")},
              {"segments", std::move(segments)}}}};
  // What the reader would refuse is refused here, so every file written reads back.
  if (const auto problem = recordProblem(record))
    throw InvalidArgumentError("pathJson: " + problem->field + ": " + problem->what);
  try {
    (void)FlightPath::fromSegments(path.startState(), path.segments(), path.endState());
  } catch (const InvalidArgumentError& e) {
    throw InvalidArgumentError("pathJson: path: the segments would not read back: " + messageOf(e));
  }
  return util::jsonText(json);
}

PlannedPathRecord parsePathJson(const std::string& text, const std::string& source) {
  const Reader reader(source);
  const Json root = parseStrict(text, reader);
  if (!root.is_object()) reader.fail("", std::string("expected a JSON object, got ") + root.type_name());
  // The format and version first: a later version may have fields this reader does not know.
  const std::string notOurs = std::string("not an ") + kPathFileFormat + " file";
  if (!root.contains("format")) reader.fail("format", "missing: " + notOurs);
  if (root.at("format") != kPathFileFormat) reader.fail("format", root.at("format").dump() + ", " + notOurs);
  if (!root.contains("version")) reader.fail("version", "missing");
  const std::ptrdiff_t version = reader.integer(root, "", "version");
  if (version != kPathFileVersion && version != kPathFileReprojectedVersion)
    reader.fail("version", std::to_string(version) + " is not supported (this reader reads versions " +
                               std::to_string(kPathFileVersion) + " and " +
                               std::to_string(kPathFileReprojectedVersion) + ")");
  const bool reprojected = version == kPathFileReprojectedVersion;
  reader.object(
      root, "",
      {"format", "version", "dem", "band", "limits", "planning", "start_loiter", "goal_loiter", "path"});

  PlannedPathRecord record;
  const Json& dem =
      reprojected ? reader.object(root.at("dem"), "dem",
                                  {"file", "crs_name", "cols", "rows", "origin_x", "origin_y", "cell_size",
                                   "reprojection"})
                  : reader.object(root.at("dem"), "dem",
                                  {"file", "crs_name", "cols", "rows", "origin_x", "origin_y", "cell_size"});
  record.dem.file = reader.text(dem, "dem", "file");
  record.dem.crsName = reader.text(dem, "dem", "crs_name");
  record.dem.cols = reader.integer(dem, "dem", "cols");
  record.dem.rows = reader.integer(dem, "dem", "rows");
  record.dem.originX = reader.number(dem, "dem", "origin_x");
  record.dem.originY = reader.number(dem, "dem", "origin_y");
  record.dem.cellSize = reader.number(dem, "dem", "cell_size");
  if (reprojected) {
    const Json& reprojection =
        reader.object(dem.at("reprojection"), "dem.reprojection", {"target_crs", "resolution"});
    record.dem.reprojection = ReprojectOptions{reader.text(reprojection, "dem.reprojection", "target_crs"),
                                               reader.number(reprojection, "dem.reprojection", "resolution")};
  }

  const Json& band = reader.object(
      root.at("band"), "band",
      {"min_clearance", "max_clearance", "loiter_radius", "map_edge", "terrain", "loiter_test"});
  record.band.minClearance = reader.number(band, "band", "min_clearance");
  record.band.maxClearance = reader.number(band, "band", "max_clearance");
  record.band.loiterRadius = reader.number(band, "band", "loiter_radius");
  record.band.mapEdge = reader.choice(band, "band", "map_edge", Reader::kMapEdges);
  record.band.terrain = reader.choice(band, "band", "terrain", Reader::kTerrains);
  record.band.loiterTest = reader.choice(band, "band", "loiter_test", Reader::kLoiterTests);

  const Json& limits =
      reader.object(root.at("limits"), "limits", {"turn_radius", "max_climb_angle", "max_descent_angle"});
  record.limits.turnRadius = reader.number(limits, "limits", "turn_radius");
  record.limits.maxClimbAngle = reader.number(limits, "limits", "max_climb_angle");
  record.limits.maxDescentAngle = reader.number(limits, "limits", "max_descent_angle");

  const Json& planning = reader.object(root.at("planning"), "planning", {"tracking_margin", "wind_envelope"});
  record.trackingMargin = reader.number(planning, "planning", "tracking_margin");
  if (!planning.at("wind_envelope").is_null()) {
    const std::string field = "planning.wind_envelope";
    const Json& w = reader.object(planning.at("wind_envelope"), field,
                                  {"airspeed", "max_bank", "max_climb_angle", "max_descent_angle",
                                   "max_wind_speed", "control_reserve"});
    WindEnvelope envelope;
    envelope.aircraft.airspeed = reader.number(w, field, "airspeed");
    envelope.aircraft.maxBank = reader.number(w, field, "max_bank");
    envelope.aircraft.maxClimbAngle = reader.number(w, field, "max_climb_angle");
    envelope.aircraft.maxDescentAngle = reader.number(w, field, "max_descent_angle");
    envelope.maxWindSpeed = reader.number(w, field, "max_wind_speed");
    envelope.controlReserve = reader.number(w, field, "control_reserve");
    record.windEnvelope = envelope;
  }

  record.start = reader.loiter(root.at("start_loiter"), "start_loiter");
  record.goal = reader.loiter(root.at("goal_loiter"), "goal_loiter");

  const Json& path = reader.object(root.at("path"), "path", {"length", "start", "end", "segments"});
  const double length = reader.number(path, "path", "length");
  const DubinsState start = reader.state(path.at("start"), "path.start");
  const DubinsState end = reader.state(path.at("end"), "path.end");
  const Json& segmentsJson = path.at("segments");
  if (!segmentsJson.is_array())
    reader.fail("path.segments", std::string("expected an array, got ") + segmentsJson.type_name());
  std::vector<DubinsSegment> segments;
  segments.reserve(segmentsJson.size());
  for (std::size_t i = 0; i < segmentsJson.size(); ++i)
    segments.push_back(reader.segment(segmentsJson[i], "path.segments[" + std::to_string(i) + "]"));
  try {
    record.path = FlightPath::fromSegments(start, std::move(segments), end);
  } catch (const InvalidArgumentError& e) {
    reader.fail("path", messageOf(e));
  }
  if (record.path.length() != length) reader.fail("path.length", "is not the sum of the segment lengths");
  if (const auto problem = recordProblem(record)) reader.fail(problem->field, problem->what);
  return record;
}

void writePathFile(const std::string& file, const PlannedPathRecord& record) {
  writeTextFile(file, pathJson(record));
}

PlannedPathRecord readPathFile(const std::string& file) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    throw IoError("'" + file + "': is a folder, not a path file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("'" + file + "': cannot open: " + std::strerror(errno));
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (!error && size > kMaxFileBytes)
    throw ResourceLimitError("'" + file + "': " + std::to_string(size) +
                             " bytes; a path file may have at most " + std::to_string(kMaxFileBytes));
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw ResourceLimitError("'" + file + "': more than " + std::to_string(kMaxFileBytes) +
                               " bytes; too large for a path file");
  }
  if (in.bad()) throw IoError("'" + file + "': reading failed");
  return parsePathJson(text, file);
}

}  // namespace stp
