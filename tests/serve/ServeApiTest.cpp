// stp serve's HTTP API against a server on a free loopback port, with cpp-httplib's client and raw
// sockets: every route, every error status, concurrency, cancellation, the plan lease, request
// limits and path traversal; and the downloaded files against what the library writes.

// First: the server's header brings Eigen, whose headers name a parameter _res, which <resolv.h>
// (included by httplib.h) defines as a macro.
#include "serve/PlanServer.hpp"

#include <arpa/inet.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/safety/MissionWaypoints.hpp"

namespace {

using Json = nlohmann::json;
using stp::cli::serve::PlanServer;
using stp::cli::serve::ServeLimits;

const std::string kDem = std::string(STP_TEST_DATA_DIR) + "/demo_alpine.tif";
// Valid loiter centres of the demo DEM (the CLI tests plan between them).
constexpr double kStartX = 2600855.0, kStartY = 1198315.0;
constexpr double kGoalX = 2603335.0, kGoalY = 1195145.0;
// A cell centre that is not a valid loiter centre.
constexpr double kInvalidX = 2604255.0, kInvalidY = 1197495.0;

/// The settings `stp serve DEMO OPTIONS` resolves its command line to.
stp::cli::PlanRequest serveSettings(const std::string& options = "") {
  CLI::App app;
  stp::cli::PlanRequest settings;
  stp::cli::PlanningArgs args;
  stp::cli::declarePlanningOptions(app, settings, args);
  stp::cli::declareExportOptions(app, settings.output, args);
  app.parse(options, false);
  stp::cli::resolvePlanningOptions(args, settings);
  settings.dem = kDem;
  return settings;
}

// The options the lead found the page snapping to centres the planner refused with.
const std::string kWindAndMargin = "--wind-max 8 --control-reserve 0.2 --tracking-margin 8";

/// A planner as the server's: over `map` (not owned) with the settings' limits and options.
stp::SafePlanner plannerLike(const stp::SafetyMap& map, const stp::cli::PlanRequest& settings) {
  return stp::SafePlanner(std::shared_ptr<const stp::SafetyMap>(&map, [](const stp::SafetyMap*) {}),
                          settings.limits, settings.options);
}

/// A server on the demo DEM on a free loopback port, serving on its own thread.
class TestServer {
 public:
  explicit TestServer(ServeLimits limits = {}, const stp::cli::PlanRequest& settings = serveSettings()) {
    server_ = std::make_unique<PlanServer>(settings, limits);
    port_ = server_->bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_->run(); });
  }
  ~TestServer() {
    server_->stop();
    thread_.join();
  }
  int port() const { return port_; }
  const stp::SafetyMap& map() const { return server_->map(); }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(10, 0);
    return c;
  }

 private:
  std::unique_ptr<PlanServer> server_;
  int port_ = 0;
  std::thread thread_;
};

/// Sends `request` as it is on a new connection and returns the whole answer (status line first).
std::string rawRequest(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval timeout{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return "connect failed";
  }
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may close early (an oversized body): read its answer
    sent += static_cast<std::size_t>(n);
  }
  std::string answer;
  char buffer[4096];
  // Until the answer is complete: after an error httplib may keep the connection open a while.
  for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) {
    answer.append(buffer, static_cast<std::size_t>(n));
    const std::size_t end = answer.find("\r\n\r\n");
    const std::size_t length = answer.find("Content-Length: ");
    if (end != std::string::npos && length != std::string::npos && length < end &&
        answer.size() >= end + 4 + std::stoul(answer.substr(length + 16)))
      break;
  }
  ::close(fd);
  return answer;
}

int rawStatus(const std::string& answer) {
  return answer.rfind("HTTP/1.1 ", 0) == 0 ? std::stoi(answer.substr(9, 3)) : -1;
}

Json json(const httplib::Result& result) { return Json::parse(result->body); }

/// What the valid-loiter overlay shows, pixel by pixel (one pixel per cell of the demo DEM).
struct OverlayCounts {
  std::size_t pixels = 0;
  std::size_t accepted = 0;    ///< green: the planner accepts the centre
  std::size_t marginOnly = 0;  ///< amber: valid in the band, refused for the tracking margin
  std::size_t refused = 0;     ///< red
};

/// Classifies the overlay's pixels by their tint over the grey hillshade: green raises green
/// over red by about 56, amber lowers it by about 25, red by about 56.
OverlayCounts countOverlay(const std::string& png) {
  GDALAllRegister();
  const std::string path = "/vsimem/serve_test_overlay.png";
  VSIFCloseL(VSIFileFromMemBuffer(path.c_str(), reinterpret_cast<GByte*>(const_cast<char*>(png.data())),
                                  static_cast<vsi_l_offset>(png.size()), FALSE));
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  OverlayCounts counts;
  if (ds == nullptr) {
    ADD_FAILURE() << "GDAL cannot read the overlay";
    VSIUnlink(path.c_str());
    return counts;
  }
  const int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
  std::vector<std::uint8_t> red(static_cast<std::size_t>(w) * h), green(red.size());
  EXPECT_EQ(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w, h, red.data(), w, h, GDT_Byte, 0, 0),
            CE_None);
  EXPECT_EQ(GDALRasterIO(GDALGetRasterBand(ds, 2), GF_Read, 0, 0, w, h, green.data(), w, h, GDT_Byte, 0, 0),
            CE_None);
  GDALClose(ds);
  VSIUnlink(path.c_str());
  for (std::size_t i = 0; i < red.size(); ++i) {
    const int lift = int{green[i]} - int{red[i]};
    ++counts.pixels;
    if (lift > 40) {
      ++counts.accepted;
    } else if (lift > -40) {
      ++counts.marginOnly;
    } else {
      ++counts.refused;
    }
  }
  return counts;
}

std::string planBody(double sx, double sy, double gx, double gy, double budget) {
  return Json{{"start", {{"x", sx}, {"y", sy}, {"direction", "ccw"}}},
              {"goal", {{"x", gx}, {"y", gy}}},
              {"budget_s", budget}}
      .dump();
}

/// Polls the plan until it is done (at most `limit` seconds) and returns its last answer.
Json waitForPlan(httplib::Client& client, long id, double limit = 10.0) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const auto result = client.Get("/api/plans/" + std::to_string(id));
    EXPECT_TRUE(result);
    if (!result) return {};
    Json answer = json(result);
    if (answer["state"] == "done") return answer;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit)
      return answer;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

TEST(ServeApi, MapDescribesTheDemTheBandAndTheLimits) {
  TestServer server;
  auto client = server.client();
  const auto result = client.Get("/api/map");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200);
  EXPECT_EQ(result->get_header_value("Content-Type"), "application/json");
  const Json map = json(result);
  const stp::GridGeometry& g = server.map().geometry();
  EXPECT_EQ(map["cols"], g.cols());
  EXPECT_EQ(map["rows"], g.rows());
  EXPECT_EQ(map["cell_size_m"], g.cellSize());
  EXPECT_TRUE(map["reprojection"].is_null());  // the demo DEM is read as it is
  EXPECT_EQ(map["bounds"]["min_x"], g.bounds().minX);
  EXPECT_EQ(map["bounds"]["max_y"], g.bounds().maxY);
  EXPECT_EQ(map["crs"], "CH1903+ / LV95");
  EXPECT_EQ(map["band"]["min_clearance_m"], server.map().parameters().minClearance);
  EXPECT_EQ(map["valid_loiter_share"], server.map().validLoiterShare());
  EXPECT_EQ(map["limits"]["max_running_plans"], ServeLimits{}.maxRunningPlans);
  EXPECT_EQ(map["files"].size(), 6u);
  EXPECT_EQ(map["tracking_margin_m"], 0.0);
  EXPECT_TRUE(map["wind_aware_limits"].is_null());
  EXPECT_EQ(map["valid_loiter_share_without_margin"], server.map().validLoiterShare());
}

TEST(ServeApi, MapReportsTheTrackingMarginAndTheWindAwareLimits) {
  const stp::cli::PlanRequest settings = serveSettings(kWindAndMargin);
  ASSERT_TRUE(settings.windAware);
  TestServer server({}, settings);
  const stp::SafePlanner planner = plannerLike(server.map(), settings);
  const Json map = json(server.client().Get("/api/map"));
  EXPECT_EQ(map["tracking_margin_m"], 8.0);
  EXPECT_EQ(map["valid_loiter_share"], planner.planningMap().validLoiterShare());
  EXPECT_EQ(map["valid_loiter_share_without_margin"], server.map().validLoiterShare());
  EXPECT_LT(planner.planningMap().validLoiterShare(), server.map().validLoiterShare());
  const Json& wind = map["wind_aware_limits"];
  EXPECT_EQ(wind["max_wind_mps"], 8.0);
  EXPECT_EQ(wind["control_reserve"], 0.2);
  EXPECT_EQ(wind["turn_radius_m"], settings.windAware->limits.turnRadius);
  EXPECT_EQ(wind["loiter_radius_m"], settings.windAware->loiterRadius);
  // The band and the aircraft the planner uses are the wind-aware ones.
  EXPECT_EQ(map["band"]["loiter_radius_m"], server.map().parameters().loiterRadius);
  EXPECT_GE(server.map().parameters().loiterRadius, settings.windAware->loiterRadius);
  EXPECT_EQ(map["aircraft"]["turn_radius_m"], planner.limits().turnRadius);
  EXPECT_DOUBLE_EQ(map["aircraft"]["max_climb_deg"].get<double>(),
                   settings.windAware->limits.maxClimbAngle * 180.0 / stp::kPi);
}

TEST(ServeApi, WithATrackingMarginPointsAndSnapsAreThePlannersOwn) {
  const stp::cli::PlanRequest settings = serveSettings(kWindAndMargin);
  TestServer server({}, settings);
  const stp::SafePlanner planner = plannerLike(server.map(), settings);
  const stp::GridGeometry& g = server.map().geometry();
  // The cells the margin makes invalid: valid in the band, not in the band shrunk by 8 m.
  std::vector<stp::CellIndex> marginOnly;
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r)
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c)
      if (server.map().validLoiterMask()(c, r) != 0 && planner.planningMap().validLoiterMask()(c, r) == 0)
        marginOnly.push_back({c, r});
  ASSERT_GT(marginOnly.size(), 20u);
  auto client = server.client();
  std::vector<Json> snapped;
  for (std::size_t i = 0; i < marginOnly.size(); i += marginOnly.size() / 20) {
    const double x = g.cellCentreX(marginOnly[i].col), y = g.cellCentreY(marginOnly[i].row);
    const Json point = json(client.Get("/api/point?x=" + std::to_string(x) + "&y=" + std::to_string(y)));
    EXPECT_FALSE(point["valid"]) << x << ", " << y;
    EXPECT_TRUE(point["valid_without_tracking_margin"]);
    EXPECT_EQ(point["message"].get<std::string>().rfind(
                  "valid in the band but not in the band shrunk by the tracking margin of 8 m", 0),
              0u)
        << point["message"];
    EXPECT_EQ(point["shrunk_band"]["loiter_floor_m"],
              planner.planningMap().loiterFloorLayer()(marginOnly[i].col, marginOnly[i].row));
    try {
      (void)planner.makeLoiter(x, y, stp::LoiterDirection::kCounterClockwise);
      ADD_FAILURE() << "the planner accepts (" << x << ", " << y << ")";
    } catch (const stp::LoiterPlacementError& e) {
      EXPECT_EQ(point["reason"], stp::toString(e.reason()));
      ASSERT_TRUE(e.nearestValid());
      EXPECT_EQ(point["nearest_valid"]["x"], e.nearestValid()->centreX);
      EXPECT_EQ(point["nearest_valid"]["y"], e.nearestValid()->centreY);
      EXPECT_EQ(point["nearest_valid"]["altitude"], e.nearestValid()->altitude);
    }
    snapped.push_back(point["nearest_valid"]);
  }
  // Every point of a coarse grid over the map: valid exactly where the planner places a loiter.
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < 15; ++j) {
      const double x = g.bounds().minX + (i + 0.5) * g.bounds().width() / 15;
      const double y = g.bounds().minY + (j + 0.5) * g.bounds().height() / 15;
      const Json point = json(client.Get("/api/point?x=" + std::to_string(x) + "&y=" + std::to_string(y)));
      EXPECT_EQ(point["valid"], planner.planningMap().isValidLoiterCentre(x, y)) << x << ", " << y;
    }
  }
  // A plan between two snapped centres, as the page sends them (no snap): accepted as they are.
  ASSERT_GE(snapped.size(), 2u);
  const Json& a = snapped.front();
  const Json& b = snapped.back();
  const auto posted =
      client.Post("/api/plans", planBody(a["x"], a["y"], b["x"], b["y"], 0.2), "application/json");
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const Json done = waitForPlan(client, json(posted)["id"]);
  EXPECT_EQ(done["summary"]["start"]["x"], a["x"]);
  EXPECT_EQ(done["summary"]["start"]["altitude"], a["altitude"]);
  EXPECT_EQ(done["summary"]["goal"]["y"], b["y"]);
  EXPECT_EQ(done["summary"]["tracking_margin_m"], 8.0);
}

TEST(ServeApi, TheOverlayShowsTheCentresThePlannerAccepts) {
  const stp::cli::PlanRequest settings = serveSettings(kWindAndMargin);
  TestServer server({}, settings);
  const stp::SafePlanner planner = plannerLike(server.map(), settings);
  const OverlayCounts margin = countOverlay(server.client().Get("/api/layers/valid.png")->body);
  const auto cells =
      static_cast<std::size_t>(server.map().geometry().cols() * server.map().geometry().rows());
  ASSERT_EQ(margin.pixels, cells);  // one pixel per cell
  EXPECT_EQ(margin.accepted, planner.planningMap().validLoiterCount());
  EXPECT_EQ(margin.marginOnly, server.map().validLoiterCount() - planner.planningMap().validLoiterCount());
  EXPECT_GT(margin.marginOnly, 0u);
  EXPECT_EQ(margin.refused, cells - server.map().validLoiterCount());

  TestServer plain;  // no margin: green where the band's loiters are valid, nothing amber
  const OverlayCounts none = countOverlay(plain.client().Get("/api/layers/valid.png")->body);
  EXPECT_EQ(none.accepted, plain.map().validLoiterCount());
  EXPECT_EQ(none.marginOnly, 0u);
}

TEST(ServeApi, PageLeafletAndLayersAreServedFromMemory) {
  TestServer server;
  auto client = server.client();
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("L.CRS.Simple"), std::string::npos);
  const auto leaflet = client.Get("/leaflet/leaflet.js");
  ASSERT_TRUE(leaflet);
  EXPECT_EQ(leaflet->status, 200);
  EXPECT_NE(leaflet->body.find("Leaflet"), std::string::npos);
  for (const char* layer : {"/api/layers/hillshade.png", "/api/layers/valid.png"}) {
    const auto png = client.Get(layer);
    ASSERT_TRUE(png);
    EXPECT_EQ(png->status, 200) << layer;
    EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(png->body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << layer;
  }
  EXPECT_EQ(client.Get("/leaflet/leaflet.min.js")->status, 404);  // in the folder, not in the list
  EXPECT_EQ(client.Get("/api/layers/dem.png")->status, 404);
}

TEST(ServeApi, PointAnswersAsTheLibrary) {
  TestServer server;
  auto client = server.client();
  const stp::SafetyMap& map = server.map();

  const Json valid = json(client.Get("/api/point?x=2600855&y=1198315"));
  EXPECT_TRUE(valid["valid"]);
  EXPECT_TRUE(valid["on_map"]);
  EXPECT_EQ(valid["loiter_altitude_m"], map.loiterAltitude(kStartX, kStartY));
  EXPECT_EQ(valid["d_min_m"], *map.tryMinSurface(kStartX, kStartY));
  EXPECT_EQ(valid["d_max_m"], *map.tryMaxSurface(kStartX, kStartY));
  EXPECT_LT(valid["loiter_floor_m"].get<double>(), valid["loiter_ceiling_m"].get<double>());
  EXPECT_TRUE(valid["reason"].is_null());
  EXPECT_NEAR(valid["latitude"].get<double>(), 46.94, 0.05);  // the demo's corner is near Bern

  const Json invalid = json(client.Get("/api/point?x=2604255&y=1197495"));
  EXPECT_FALSE(invalid["valid"]);
  EXPECT_FALSE(map.isValidLoiterCentre(kInvalidX, kInvalidY));
  try {
    (void)stp::placeLoiter(map, kInvalidX, kInvalidY, stp::LoiterDirection::kCounterClockwise);
    ADD_FAILURE() << "the library placed a loiter the server calls invalid";
  } catch (const stp::LoiterPlacementError& e) {
    EXPECT_EQ(invalid["message"], e.what());
    ASSERT_TRUE(e.nearestValid());
    EXPECT_EQ(invalid["nearest_valid"]["x"], e.nearestValid()->centreX);
    EXPECT_EQ(invalid["nearest_valid"]["y"], e.nearestValid()->centreY);
    EXPECT_TRUE(map.isValidLoiterCentre(e.nearestValid()->centreX, e.nearestValid()->centreY));
  }

  const Json off = json(client.Get("/api/point?x=0&y=0"));
  EXPECT_FALSE(off["on_map"]);
  EXPECT_FALSE(off["valid"]);
  EXPECT_EQ(off["reason"], "off-map");
  EXPECT_TRUE(off["terrain_m"].is_null());

  for (const char* bad : {"/api/point?x=1", "/api/point?x=nan&y=1", "/api/point?x=abc&y=1",
                          "/api/point?x=1e999&y=1", "/api/point?x=&y=1"}) {
    const auto result = client.Get(bad);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400) << bad;
    EXPECT_TRUE(json(result).contains("error")) << bad;
  }
}

TEST(ServeApi, PlanSolvesAndItsFilesAreWhatTheLibraryWritesForThePath) {
  TestServer server;
  auto client = server.client();
  const auto posted =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 0.5), "application/json");
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const long id = json(posted)["id"];
  const Json done = waitForPlan(client, id);
  ASSERT_EQ(done["state"], "done");
  const Json& summary = done["summary"];
  ASSERT_EQ(summary["status"], "solved") << summary.dump();
  EXPECT_EQ(summary["start"]["x"], kStartX);
  EXPECT_EQ(summary["goal"]["y"], kGoalY);
  EXPECT_GT(summary["min_margin_to_min_surface_m"].get<double>(), 0.0);
  EXPECT_GT(summary["min_margin_to_max_surface_m"].get<double>(), 0.0);

  // The path's samples lie strictly inside the band, with the height above the terrain they say.
  const Json& path = done["path"];
  ASSERT_GT(path.size(), 10u);
  for (const Json& p : path) {
    EXPECT_GT(p["z"].get<double>(), p["d_min"].get<double>());
    EXPECT_LT(p["z"].get<double>(), p["d_max"].get<double>());
    EXPECT_DOUBLE_EQ(p["above_terrain"].get<double>(), p["z"].get<double>() - p["terrain"].get<double>());
  }
  EXPECT_DOUBLE_EQ(path.back()["s"].get<double>(), summary["length_m"].get<double>());
  ASSERT_EQ(done["downloads"].size(), 6u);
  for (const Json& url : done["downloads"]) {
    const auto file = client.Get(url.get<std::string>());
    ASSERT_TRUE(file);
    EXPECT_EQ(file->status, 200) << url;
    EXPECT_FALSE(file->body.empty()) << url;
    EXPECT_NE(file->get_header_value("Content-Disposition").find("attachment"), std::string::npos);
  }

  // mission.plan and mission.waypoints, rebuilt by the library from the downloaded path.json as
  // `stp plan --out` builds them, are byte for byte the downloaded ones.
  const std::string prefix = "/api/plans/" + std::to_string(id) + "/files/";
  const stp::PlannedPathRecord record = stp::parsePathJson(client.Get(prefix + "path.json")->body);
  EXPECT_DOUBLE_EQ(record.path.length(), summary["length_m"].get<double>());
  stp::MissionDescription mission;
  mission.path = record.path;
  mission.start = record.start;
  mission.goal = record.goal;
  mission.limits = record.limits;
  mission.minClearance = record.band.minClearance;
  mission.maxClearance = record.band.maxClearance;
  mission.homeHeight = json(client.Get("/api/point?x=2600855&y=1198315"))["terrain_m"];
  mission.source = "demo_alpine.tif";
  const stp::MissionWaypoints waypoints = stp::bandSafeWaypoints(record.path, server.map(), 2.0);
  mission.waypoints = waypoints.waypoints;
  mission.waypointTolerance = 2.0;
  const stp::GeodeticTransform transform(server.map().geometry(), stp::HeightReference::kDem);
  EXPECT_EQ(client.Get(prefix + "mission.plan")->body, stp::qgcPlan(mission, transform));
  EXPECT_EQ(client.Get(prefix + "mission.waypoints")->body, stp::mavlinkWaypointList(mission, transform));
  EXPECT_EQ(client.Get(prefix + "path.csv")->body, stp::pathCsv(record.path, 10.0));
  EXPECT_EQ(summary["mission_items"], waypoints.waypoints.size() + 1);

  EXPECT_EQ(client.Get(prefix + "summary.png")->status, 404);  // not in the list
  EXPECT_EQ(client.Get(prefix + "..%2f..%2fetc%2fpasswd")->status, 404);
}

/// The fields of a "QGC WPL 110" line after its index.
std::vector<std::string> waypointLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) lines.push_back(line.substr(line.find('\t')));
  return lines;
}

TEST(ServeApi, TheMissionOfSeveralLegsIsTheirMissionsInOrder) {
  TestServer server;
  auto client = server.client();
  // Out and back, the second leg from the first one's goal loiter as "Continue from the goal" sends it.
  // Budgets of a second: each leg must be solved also when the tests share the cores with a build.
  const auto first =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 1.0), "application/json");
  ASSERT_TRUE(first);
  const long id1 = json(first)["id"];
  const Json leg1 = waitForPlan(client, id1);
  ASSERT_EQ(leg1["summary"]["status"], "solved");
  const Json& goal = leg1["summary"]["goal"];
  const std::string back = Json{
      {"start", {{"x", goal["x"]}, {"y", goal["y"]}, {"direction", goal["direction"]}}},
      {"goal", {{"x", kStartX}, {"y", kStartY}}},
      {"budget_s", 1.0}}.dump();
  const auto second = client.Post("/api/plans", back, "application/json");
  ASSERT_TRUE(second);
  ASSERT_EQ(second->status, 202) << second->body;
  const long id2 = json(second)["id"];
  ASSERT_EQ(waitForPlan(client, id2)["summary"]["status"], "solved");
  const std::string ids = std::to_string(id1) + "," + std::to_string(id2);
  const auto file = [&](long id, const std::string& name) {
    return client.Get("/api/plans/" + std::to_string(id) + "/files/" + name)->body;
  };

  const auto both = client.Get("/api/missions/mission.plan?plans=" + ids);
  ASSERT_TRUE(both);
  ASSERT_EQ(both->status, 200) << both->body;
  EXPECT_EQ(both->get_header_value("Content-Disposition"), "attachment; filename=\"mission_2_legs.plan\"");
  const Json plan = Json::parse(both->body);
  const Json plan1 = Json::parse(file(id1, "mission.plan"));
  const Json plan2 = Json::parse(file(id2, "mission.plan"));
  EXPECT_EQ(plan["mission"]["plannedHomePosition"], plan1["mission"]["plannedHomePosition"]);
  Json expected = plan1["mission"]["items"];
  for (const Json& item : plan2["mission"]["items"]) expected.push_back(item);
  const Json& items = plan["mission"]["items"];
  ASSERT_EQ(items.size(), expected.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i]["doJumpId"], i + 1);
    Json a = items[i], b = expected[i];
    a.erase("doJumpId");
    b.erase("doJumpId");
    EXPECT_EQ(a, b) << "item " << i;
  }
  // The first leg ends on its goal loiter, where the second leg begins.
  const std::size_t goalItem = plan1["mission"]["items"].size() - 1;
  EXPECT_EQ(items[goalItem]["command"], 17);  // MAV_CMD_NAV_LOITER_UNLIM
  EXPECT_EQ(items.back()["command"], 17);

  const auto list = client.Get("/api/missions/mission.waypoints?plans=" + ids);
  ASSERT_TRUE(list);
  ASSERT_EQ(list->status, 200);
  std::vector<std::string> lines1 = waypointLines(file(id1, "mission.waypoints"));
  const std::vector<std::string> lines2 = waypointLines(file(id2, "mission.waypoints"));
  lines1.insert(lines1.end(), lines2.begin() + 1, lines2.end());  // one home, the first leg's
  EXPECT_EQ(waypointLines(list->body), lines1);
  EXPECT_EQ(list->body.rfind("QGC WPL 110\n0\t", 0), 0u);
  // Indices count on across the legs.
  EXPECT_NE(list->body.find("\n" + std::to_string(lines1.size() - 1) + "\t"), std::string::npos);

  // One leg is that plan's own file.
  EXPECT_EQ(client.Get("/api/missions/mission.plan?plans=" + std::to_string(id1))->body,
            file(id1, "mission.plan"));
  // Legs that do not join (the first leg twice), unknown plans and bad lists are refused.
  const auto twice =
      client.Get("/api/missions/mission.plan?plans=" + std::to_string(id1) + "," + std::to_string(id1));
  EXPECT_EQ(twice->status, 400);
  EXPECT_NE(json(twice)["error"].get<std::string>().find("not on leg 1's goal loiter"), std::string::npos);
  EXPECT_EQ(client.Get("/api/missions/mission.plan?plans=" + std::to_string(id1) + ",999")->status, 404);
  for (const char* bad : {"", "?plans=", "?plans=1,,2", "?plans=1;2", "?plans=-1", "?plans=1,"})
    EXPECT_EQ(client.Get(std::string("/api/missions/mission.plan") + bad)->status, 400) << bad;
  EXPECT_EQ(client.Get("/api/missions/path.kml?plans=" + std::to_string(id1))->status, 404);
  const auto running =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 20.0), "application/json");
  const long id3 = json(running)["id"];
  EXPECT_EQ(client.Get("/api/missions/mission.plan?plans=" + std::to_string(id3))->status, 409);
  client.Delete("/api/plans/" + std::to_string(id3));
  waitForPlan(client, id3);
}

TEST(ServeApi, BadPlanRequestsAre400WithTheLibrarysMessage) {
  TestServer server;
  auto client = server.client();
  const auto post = [&](const std::string& body) {
    const auto result = client.Post("/api/plans", body, "application/json");
    EXPECT_TRUE(result);
    return result ? std::make_pair(result->status, Json::parse(result->body)) : std::make_pair(0, Json());
  };
  const std::string centres =
      R"("start": {"x": 2600855, "y": 1198315}, "goal": {"x": 2603335, "y": 1195145})";
  const std::vector<std::string> bodies{
      "{",
      "not json",
      "[1, 2]",
      R"({"start": {"x": 1}})",
      R"({"start": {"x": NaN, "y": 1}, "goal": {"x": 1, "y": 1}})",
      R"({"start": {"x": "2600855", "y": 1198315}, "goal": {"x": 2603335, "y": 1195145}})",
      R"({"start": {"x": 2600855, "y": 1198315, "direction": "up"}, "goal": {"x": 2603335, "y": 1195145}})",
      planBody(kStartX, kStartY, kGoalX, kGoalY, 0.0),
      planBody(kStartX, kStartY, kGoalX, kGoalY, 31.0),
      planBody(kStartX, kStartY, kGoalX, kGoalY, -1.0),
      "{" + centres + R"(, "budget_s": "1"})",
      "{" + centres + R"(, "seed": -1})",
      "{" + centres + R"(, "seed": 1.5})",
      "{" + centres + R"(, "snap": "yes"})",
  };
  for (const std::string& body : bodies) {
    const auto [status, answer] = post(body);
    EXPECT_EQ(status, 400) << body;
    EXPECT_TRUE(answer.contains("error")) << body;
  }
  EXPECT_NE(post("{").second["error"].get<std::string>().find("malformed JSON"), std::string::npos);

  // Off the map and not a valid centre: the library's message, why, and the nearest valid centre.
  const stp::SafePlanner planner(
      std::shared_ptr<const stp::SafetyMap>(&server.map(), [](const stp::SafetyMap*) {}),
      stp::DubinsAirplaneLimits{66.67, 0.150098, 0.150098});
  for (const auto& [x, y, reason] :
       {std::make_tuple(0.0, 0.0, "off-map"), std::make_tuple(kInvalidX, kInvalidY, "")}) {
    const auto [status, answer] = post(planBody(x, y, kGoalX, kGoalY, 1.0));
    EXPECT_EQ(status, 400);
    try {
      (void)planner.makeLoiter(x, y, stp::LoiterDirection::kCounterClockwise);
      ADD_FAILURE() << "the library accepts (" << x << ", " << y << ")";
    } catch (const stp::LoiterPlacementError& e) {
      EXPECT_EQ(answer["error"], std::string("start: ") + e.what());
      EXPECT_EQ(answer["nearest_valid"]["x"], e.nearestValid()->centreX);
    }
    if (*reason) {
      EXPECT_EQ(answer["reason"], reason);
    }
  }
  const auto [goalStatus, goalAnswer] = post(planBody(kStartX, kStartY, kInvalidX, kInvalidY, 1.0));
  EXPECT_EQ(goalStatus, 400);
  EXPECT_EQ(goalAnswer["error"].get<std::string>().rfind("goal: ", 0), 0u);
  // A number JSON carries but that is not finite once read.
  EXPECT_EQ(post(R"({"start": {"x": 1e999, "y": 1}, "goal": {"x": 1, "y": 1}})").first, 400);
  // With snap, the nearest valid centre is used.
  Json snapped = Json::parse(planBody(kInvalidX, kInvalidY, kGoalX, kGoalY, 0.3));
  snapped["snap"] = true;
  const auto [snapStatus, snapAnswer] = post(snapped.dump());
  EXPECT_EQ(snapStatus, 202);
  const Json done = waitForPlan(client, snapAnswer["id"]);
  EXPECT_TRUE(server.map().isValidLoiterCentre(done["summary"]["start"]["x"], done["summary"]["start"]["y"]));
}

TEST(ServeApi, UnknownPlansRoutesAndMethodsAre404Or405) {
  TestServer server;
  auto client = server.client();
  EXPECT_EQ(client.Get("/api/plans/999")->status, 404);
  EXPECT_EQ(client.Delete("/api/plans/999")->status, 404);
  EXPECT_EQ(client.Get("/api/plans/999/files/mission.plan")->status, 404);
  EXPECT_EQ(client.Get("/api/plans/99999999999999999999")->status, 404);
  EXPECT_EQ(client.Get("/api/nothing")->status, 404);
  EXPECT_EQ(client.Get("/index.html")->status, 404);
  EXPECT_EQ(client.Put("/api/plans", "{}", "application/json")->status, 405);
  EXPECT_EQ(client.Patch("/api/map", "{}", "application/json")->status, 405);
  const auto unknown = client.Get("/api/nothing");
  EXPECT_EQ(json(unknown)["error"], "no such route");
}

TEST(ServeApi, PathTraversalNeverReachesTheFileSystem) {
  TestServer server;
  for (const char* path :
       {"/../etc/passwd", "/../../../../etc/passwd", "/leaflet/../../../../etc/passwd",
        "/leaflet/%2e%2e/%2e%2e/etc/passwd", "/leaflet/..%2f..%2f..%2fetc%2fpasswd",
        "/leaflet/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd", "/%2e%2e%2f%2e%2e%2fetc%2fpasswd",
        "/leaflet/images/..%2f..%2f..%2f..%2fetc%2fpasswd", "/leaflet/%252e%252e/etc/passwd",
        "/leaflet//etc/passwd", "/leaflet/..\\..\\etc\\passwd", "/api/layers/../../etc/passwd",
        "/leaflet/leaflet.js/../../../etc/passwd", "//etc/passwd", "/leaflet/%00../etc/passwd"}) {
    const std::string answer =
        rawRequest(server.port(),
                   std::string("GET ") + path + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
    const int status = rawStatus(answer);
    EXPECT_TRUE(status == 404 || status == 400) << path << ": " << answer.substr(0, 200);
    EXPECT_EQ(answer.find("root:"), std::string::npos) << path;
  }
  // The server answers after all of them.
  EXPECT_EQ(server.client().Get("/api/map")->status, 200);
}

TEST(ServeApi, RequestsForAnotherHostAndNonJsonPostsAreRefused) {
  TestServer server;
  const auto get = [&](const std::string& host) {
    return rawStatus(rawRequest(server.port(),
                                "GET /api/map HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n"));
  };
  const std::string port = ":" + std::to_string(server.port());
  EXPECT_EQ(get("127.0.0.1" + port), 200);
  EXPECT_EQ(get("localhost" + port), 200);
  EXPECT_EQ(get("[::1]" + port), 200);
  EXPECT_EQ(get("evil.example" + port), 403);     // DNS rebinding
  EXPECT_EQ(get("127.0.0.1.evil.example"), 403);  // a name that begins like the address
  EXPECT_EQ(rawStatus(rawRequest(server.port(), "GET /api/map HTTP/1.1\r\nConnection: close\r\n\r\n")), 403);
  auto client = server.client();
  const std::string body = planBody(kStartX, kStartY, kGoalX, kGoalY, 0.2);
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded"}) {
    const auto result = client.Post("/api/plans", body, type);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 415) << type;
  }
  // httplib itself refuses a multipart body without a boundary.
  EXPECT_EQ(client.Post("/api/plans", body, "multipart/form-data")->status, 400);
}

TEST(ServeApi, OversizedAndMalformedRequestsAreRefusedAndTheServerGoesOn) {
  ServeLimits limits;
  limits.maxBodyBytes = 4096;
  TestServer server(limits);
  auto client = server.client();
  std::string big = planBody(kStartX, kStartY, kGoalX, kGoalY, 1.0);
  big.insert(big.size() - 1, ", \"padding\": \"" + std::string(8000, 'x') + "\"");
  const auto tooLarge = client.Post("/api/plans", big, "application/json");
  ASSERT_TRUE(tooLarge);
  EXPECT_EQ(tooLarge->status, 413);
  // A declared length far beyond the limit is refused before the body is read.
  const std::string declared = rawRequest(server.port(),
                                          "POST /api/plans HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: "
                                          "1000000000\r\nConnection: close\r\n\r\n{");
  EXPECT_EQ(rawStatus(declared), 413);
  EXPECT_EQ(rawStatus(rawRequest(server.port(), "GARBAGE\r\n\r\n")), 400);
  EXPECT_EQ(rawStatus(rawRequest(server.port(),
                                 "GET /api/map HTTP/9.9\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")) /
                100,
            4);
  EXPECT_EQ(client.Get("/api/map")->status, 200);
}

TEST(ServeApi, PlansBeyondTheLimitAre429AndCancelledPlansEndPromptly) {
  TestServer server;  // two plans at once
  auto client = server.client();
  std::vector<long> ids;
  for (int i = 0; i < 2; ++i) {
    const auto posted =
        client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 20.0), "application/json");
    ASSERT_TRUE(posted);
    ASSERT_EQ(posted->status, 202) << posted->body;
    ids.push_back(json(posted)["id"]);
  }
  const auto third =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 1.0), "application/json");
  ASSERT_TRUE(third);
  EXPECT_EQ(third->status, 429);
  EXPECT_EQ(json(third)["limit"], 2);

  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Json running = json(client.Get("/api/plans/" + std::to_string(ids[0])));
  EXPECT_EQ(running["state"], "running");
  EXPECT_GT(running["elapsed_s"].get<double>(), 0.0);
  EXPECT_EQ(client.Get("/api/plans/" + std::to_string(ids[0]) + "/files/mission.plan")->status, 409);

  const auto start = std::chrono::steady_clock::now();
  for (const long id : ids) EXPECT_EQ(client.Delete("/api/plans/" + std::to_string(id))->status, 202);
  for (const long id : ids) {
    const Json done = waitForPlan(client, id);
    EXPECT_EQ(done["state"], "done");
    EXPECT_EQ(done["cancelled_by"], "client");
    // Cancelled after a path was found: the best path so far, solved; before: cancelled.
    const std::string status = done["summary"]["status"];
    EXPECT_TRUE(status == "solved" || status == "cancelled") << status;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3.0);
  EXPECT_EQ(client.Delete("/api/plans/" + std::to_string(ids[0]))->status, 200);  // already done
  // A slot is free again.
  const auto again =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 0.2), "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 202);
  waitForPlan(client, json(again)["id"]);
}

TEST(ServeApi, APlanNobodyPollsIsCancelledWhenItsLeaseRunsOut) {
  ServeLimits limits;
  limits.leaseSeconds = 0.4;
  TestServer server(limits);
  auto client = server.client();
  const auto posted =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 20.0), "application/json");
  ASSERT_TRUE(posted);
  const long id = json(posted)["id"];
  // The client goes away (no polls) for longer than the lease.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const Json done = waitForPlan(client, id, 2.0);
  EXPECT_EQ(done["state"], "done");
  EXPECT_EQ(done["cancelled_by"], "lease");
  EXPECT_LT(done["elapsed_s"].get<double>(), 3.0);
}

TEST(ServeApi, TheEventStreamReportsProgressUntilDone) {
  TestServer server;
  auto client = server.client();
  const auto posted =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 0.8), "application/json");
  ASSERT_TRUE(posted);
  const long id = json(posted)["id"];
  std::string stream;
  const auto result =
      client.Get("/api/plans/" + std::to_string(id) + "/events", [&](const char* data, std::size_t n) {
        stream.append(data, n);
        return true;
      });
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200);
  EXPECT_EQ(result->get_header_value("Content-Type"), "text/event-stream");
  std::vector<Json> events;
  for (std::size_t at = 0; (at = stream.find("data: ", at)) != std::string::npos; at += 6)
    events.push_back(Json::parse(stream.substr(at + 6, stream.find("\n\n", at) - at - 6)));
  ASSERT_GE(events.size(), 2u);  // 0.8 s at one event every 250 ms
  EXPECT_EQ(events.front()["state"], "running");
  EXPECT_EQ(events.back()["state"], "done");
  for (std::size_t i = 0; i + 1 < events.size(); ++i) EXPECT_EQ(events[i]["state"], "running");
  EXPECT_EQ(json(client.Get("/api/plans/" + std::to_string(id)))["summary"]["status"], "solved");
  EXPECT_EQ(client.Get("/api/plans/999/events")->status, 404);
}

TEST(ServeApi, AClientThatDisconnectsFromTheStreamCancelsItsPlan) {
  TestServer server;
  auto client = server.client();
  const auto posted =
      client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 20.0), "application/json");
  ASSERT_TRUE(posted);
  const long id = json(posted)["id"];
  int events = 0;
  // The receiver's false closes the connection after the first event, as a closed page does.
  (void)client.Get("/api/plans/" + std::to_string(id) + "/events", [&](const char*, std::size_t) {
    ++events;
    return false;
  });
  EXPECT_EQ(events, 1);
  auto other = server.client();
  const Json done = waitForPlan(other, id, 3.0);
  EXPECT_EQ(done["state"], "done");
  EXPECT_EQ(done["cancelled_by"], "disconnect");
  EXPECT_LT(done["elapsed_s"].get<double>(), 3.0);
}

TEST(ServeApi, ConcurrentQueriesAllGetTheLibrarysAnswers) {
  TestServer server;
  const stp::SafetyMap& map = server.map();
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      auto client = server.client();
      for (int i = 0; i < 25; ++i) {
        const double x = 2600105.0 + 190.0 * ((t * 25 + i) % 26);
        const double y = 1195105.0 + 170.0 * ((t * 7 + i) % 29);
        const auto result = client.Get("/api/point?x=" + std::to_string(x) + "&y=" + std::to_string(y));
        if (!result || result->status != 200) {
          ++failures;
          continue;
        }
        const Json answer = json(result);
        if (answer["valid"] != map.isValidLoiterCentre(x, y) || answer["d_min_m"] != *map.tryMinSurface(x, y))
          ++failures;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(failures, 0);
}

TEST(ServeApi, StopEndsTheServerWithAPlanRunning) {
  const auto start = std::chrono::steady_clock::now();
  {
    TestServer server;
    auto client = server.client();
    EXPECT_EQ(client.Post("/api/plans", planBody(kStartX, kStartY, kGoalX, kGoalY, 20.0), "application/json")
                  ->status,
              202);
  }  // stop(), then the destructor cancels the plan and waits for it
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

}  // namespace
