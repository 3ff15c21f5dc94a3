#include "PlanServer.hpp"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "render/MapView.hpp"
#include "render/PngWriter.hpp"
#include "stp/Error.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/safety/LoiterPlacement.hpp"

namespace stp::cli::serve {
namespace {

using Clock = std::chrono::steady_clock;
using util::Json;

// The valid-loiter overlay's colours over the hillshade (the page's legend names them).
constexpr render::Rgb kAcceptedColour{40, 200, 60};
constexpr render::Rgb kMarginColour{235, 165, 0};
constexpr render::Rgb kRefusedColour{220, 60, 40};
constexpr double kOverlayAlpha = 0.35;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// A request the client must fix: answered with 400 and the message.
class BadRequest : public std::runtime_error {
 public:
  explicit BadRequest(const std::string& message, Json details = Json::object())
      : std::runtime_error(message), details_(std::move(details)) {}
  const Json& details() const { return details_; }

 private:
  Json details_;
};

void sendJson(httplib::Response& res, int status, const Json& json) {
  res.status = status;
  res.set_content(util::jsonText(json), "application/json");
}

void sendError(httplib::Response& res, int status, const std::string& message,
               Json details = Json::object()) {
  Json json = {{"error", message}};
  json.update(details);
  sendJson(res, status, json);
}

/// One of Leaflet's files, read when the server is made: the only files it ever sends.
struct Asset {
  std::string contentType;
  std::string body;
};

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "' (Debian's libjs-leaflet)");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Json loiterCentreJson(const Loiter& loiter) {
  return {{"x", loiter.centreX}, {"y", loiter.centreY}, {"altitude", loiter.altitude}};
}

Json optionalNumber(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

/// A finite number field of a JSON object; BadRequest naming `what` otherwise.
double numberField(const Json& object, const char* key, const std::string& what) {
  const auto it = object.find(key);
  if (it == object.end()) throw BadRequest(what + " is missing");
  if (!it->is_number()) throw BadRequest(what + " must be a number");
  return it->get<double>();
}

LoiterDirection directionField(const Json& object, const std::string& what) {
  const auto it = object.find("direction");
  if (it == object.end()) return LoiterDirection::kCounterClockwise;
  if (it->is_string() && *it == "cw") return LoiterDirection::kClockwise;
  if (it->is_string() && *it == "ccw") return LoiterDirection::kCounterClockwise;
  throw BadRequest(what + ".direction must be \"cw\" or \"ccw\"");
}

/// A plan: its state while it runs, and its result once it is done. Guarded by the server's
/// jobs mutex.
struct Job {
  long id = 0;
  CancellationToken token;
  std::thread thread;
  Clock::time_point started = Clock::now();
  Clock::time_point lastPolled = Clock::now();
  double budgetSeconds = 0.0;
  bool finished = false;
  std::optional<double> timeToFirstPath;
  std::optional<double> bestLength;
  std::size_t improvements = 0;
  std::string cancelledBy;  ///< "client" or "lease"; empty when not cancelled
  Json result;              ///< when finished
  std::map<std::string, std::string> files;
  std::optional<MissionDescription> mission;  ///< when solved: what its mission files describe
};

}  // namespace

class PlanServer::Impl {
 public:
  Impl(const PlanRequest& settings, const ServeLimits& limits, const std::string& leafletDir)
      : settings_(settings), limits_(limits) {
    for (const char* name :
         {"leaflet.js", "leaflet.css", "images/layers.png", "images/layers-2x.png", "images/marker-icon.png",
          "images/marker-icon-2x.png", "images/marker-shadow.png"}) {
      const std::string file = name;
      const std::string type =
          file.size() > 3 && file.compare(file.size() - 3, 3, ".js") == 0    ? "text/javascript"
          : file.size() > 4 && file.compare(file.size() - 4, 4, ".css") == 0 ? "text/css"
                                                                             : "image/png";
      assets_[file] = {type, readWholeFile(leafletDir + "/" + file)};
    }
    DemTerrain terrain = settings_.read.read(settings_.dem, settings_.read.options());
    dem_ = terrain.upper;
    reprojection_ = terrain.reprojection;
    transform_.emplace(dem_->geometry(), settings_.output.heights, settings_.output.demVerticalCrs);
    map_ = std::make_shared<const SafetyMap>(terrain.safetyMap(settings_.surfaces));
    planner_ = std::make_shared<const SafePlanner>(map_, settings_.limits, settings_.options);
    renderLayers();
    routes();
    reaper_ = std::thread([this] { reap(); });
  }

  ~Impl() {
    stop();
    std::vector<std::thread> threads;
    {
      std::lock_guard<std::mutex> lock(jobsMutex_);
      stopping_ = true;
      for (auto& [id, job] : jobs_) {
        job->token.cancel();
        if (job->thread.joinable()) threads.push_back(std::move(job->thread));
      }
    }
    reaperWake_.notify_all();
    for (std::thread& t : threads) t.join();
    reaper_.join();
  }

  int bind(const std::string& host, int port) {
    const int bound = port == 0 ? http_.bind_to_any_port(host) : (http_.bind_to_port(host, port) ? port : -1);
    if (bound <= 0)
      throw IoError("cannot listen on " + host + ":" + std::to_string(port) +
                    " (in use, or not an address here)");
    loopbackOnly_ = host == "127.0.0.1" || host == "localhost" || host == "::1";
    return bound;
  }

  void run() {
    inRun_ = true;
    if (!stopRequested_) http_.listen_after_bind();
    inRun_ = false;
  }

  void stop() {
    stopRequested_ = true;
    // httplib ignores a stop() that comes before its accept loop has started.
    while (inRun_ && !http_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    http_.stop();
  }

  const SafetyMap& map() const { return *map_; }

 private:
  // --- Start-up ---------------------------------------------------------------------------

  /// The hillshade, and over it the loiter centres the planner accepts (green) and those it
  /// refuses (red); with a tracking margin, the centres valid in the band but not in the band
  /// shrunk by the margin are amber: the planner refuses them too.
  void renderLayers() {
    render::MapView view(dem_->geometry(), limits_.layerPixels, 1);
    view.drawHillshade(dem_->heights());
    hillshadePng_ = io::encodePng(view.image());
    const MaskGrid& accepted = planner_->planningMap().validLoiterMask();
    const MaskGrid& inBand = map_->validLoiterMask();
    const GridGeometry& g = accepted.geometry();
    for (int py = 0; py < view.image().height(); ++py) {
      for (int px = 0; px < view.image().width(); ++px) {
        const auto cell = g.cellAt(view.worldX(px), view.worldY(py));
        if (!cell) continue;
        const render::Rgb colour = accepted(cell->col, cell->row) != 0 ? kAcceptedColour
                                   : inBand(cell->col, cell->row) != 0 ? kMarginColour
                                                                       : kRefusedColour;
        view.image().blend(px, py, colour, kOverlayAlpha);
      }
    }
    validPng_ = io::encodePng(view.image());
  }

  void routes() {
    http_.set_payload_max_length(limits_.maxBodyBytes);
    http_.set_keep_alive_timeout(2);
    http_.set_read_timeout(2, 0);  // also how long a refused body is drained
    http_.set_write_timeout(5, 0);
    const httplib::Server::HandlerWithResponse onError = [](const httplib::Request&, httplib::Response& res) {
      if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
      sendError(res, res.status,
                res.status == 413   ? "the request body is too large"
                : res.status == 404 ? "no such route"
                                    : "refused");
      return httplib::Server::HandlerResponse::Handled;
    };
    http_.set_error_handler(onError);
    http_.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
          std::string message = "internal error";
          try {
            if (error) std::rethrow_exception(error);
          } catch (const std::exception& e) {
            message += std::string(": ") + e.what();
          } catch (...) {
          }
          sendError(res, 500, message);
        });

    // On loopback, only requests addressed to this machine by name: a page of another site that
    // points a DNS name at 127.0.0.1 (DNS rebinding) would otherwise reach the API.
    const httplib::Server::HandlerWithResponse onRequest = [this](const httplib::Request& req,
                                                                  httplib::Response& res) {
      if (!loopbackOnly_) return httplib::Server::HandlerResponse::Unhandled;
      const std::string host = req.get_header_value("Host");
      const std::string name =
          host.rfind('[', 0) == 0 ? host.substr(0, host.find(']') + 1) : host.substr(0, host.find(':'));
      if (name == "127.0.0.1" || name == "localhost" || name == "[::1]")
        return httplib::Server::HandlerResponse::Unhandled;
      sendError(res, 403, "this server answers only requests addressed to 127.0.0.1 or localhost");
      return httplib::Server::HandlerResponse::Handled;
    };
    http_.set_pre_routing_handler(onRequest);
    // A method the server has no route for, on any path.
    const auto notAllowed = [](const httplib::Request&, httplib::Response& res) {
      sendError(res, 405, "method not allowed");
    };
    http_.Put(".*", notAllowed);
    http_.Patch(".*", notAllowed);
    http_.Options(".*", notAllowed);
    http_.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(pageHtml(), "text/html; charset=utf-8");
    });
    // Only the names read at start-up: the captured name is a key, never a file name.
    http_.Get(R"(/leaflet/([A-Za-z0-9_./-]+))", [this](const httplib::Request& req, httplib::Response& res) {
      const auto it = assets_.find(req.matches[1].str());
      if (it == assets_.end()) return sendError(res, 404, "no such file");
      res.set_header("Cache-Control", "max-age=3600");
      res.set_content(it->second.body, it->second.contentType.c_str());
    });
    http_.Get("/api/map",
              [this](const httplib::Request&, httplib::Response& res) { sendJson(res, 200, mapJson()); });
    http_.Get(R"(/api/layers/(hillshade|valid)\.png)",
              [this](const httplib::Request& req, httplib::Response& res) {
                res.set_content(req.matches[1] == "hillshade" ? hillshadePng_ : validPng_, "image/png");
              });
    http_.Get("/api/point", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { sendJson(res, 200, pointJson(queryNumber(req, "x"), queryNumber(req, "y"))); });
    });
    http_.Post("/api/plans", [this](const httplib::Request& req, httplib::Response& res) {
      // JSON only: a form another site posts (which needs no CORS preflight) is refused.
      if (req.get_header_value("Content-Type").rfind("application/json", 0) != 0)
        return sendError(res, 415, "the body must be JSON (Content-Type: application/json)");
      guarded(res, [&] { startPlan(req.body, res); });
    });
    http_.Get(R"(/api/plans/(\d{1,12}))", [this](const httplib::Request& req, httplib::Response& res) {
      planStatus(std::stol(req.matches[1].str()), res);
    });
    http_.Get(R"(/api/plans/(\d{1,12})/events)", [this](const httplib::Request& req, httplib::Response& res) {
      planEvents(std::stol(req.matches[1].str()), res);
    });
    http_.Delete(R"(/api/plans/(\d{1,12}))", [this](const httplib::Request& req, httplib::Response& res) {
      cancelPlan(std::stol(req.matches[1].str()), res);
    });
    http_.Get(R"(/api/missions/(mission\.plan|mission\.waypoints))",
              [this](const httplib::Request& req, httplib::Response& res) {
                guarded(res, [&] { legsMission(req, req.matches[1].str(), res); });
              });
    http_.Get(R"(/api/plans/(\d{1,12})/files/([A-Za-z0-9_.-]{1,64}))",
              [this](const httplib::Request& req, httplib::Response& res) {
                planFile(std::stol(req.matches[1].str()), req.matches[2].str(), res);
              });
  }

  /// Runs `handle`, answering 400 for the client's mistakes (and the library's errors about its
  /// input) instead of letting them reach the exception handler.
  template <typename Handle>
  static void guarded(httplib::Response& res, Handle handle) {
    try {
      handle();
    } catch (const BadRequest& e) {
      sendError(res, 400, e.what(), e.details());
    } catch (const LoiterPlacementError& e) {
      Json details = {{"reason", toString(e.reason())}};
      details["nearest_valid"] = e.nearestValid() ? loiterCentreJson(*e.nearestValid()) : Json(nullptr);
      sendError(res, 400, e.what(), details);
    } catch (const Error& e) {
      sendError(res, 400, e.what());
    }
  }

  static double queryNumber(const httplib::Request& req, const char* key) {
    if (!req.has_param(key)) throw BadRequest(std::string("the query needs ") + key);
    const std::string text = req.get_param_value(key);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
      throw BadRequest(std::string(key) + " must be a finite number, got '" + text + "'");
    return value;
  }

  // --- The map and points -----------------------------------------------------------------

  Json mapJson() const {
    const GridGeometry& g = dem_->geometry();
    const Bounds b = g.bounds();
    const SurfaceParameters& p = map_->parameters();
    Json json;
    json["dem"] = settings_.dem;
    json["cols"] = g.cols();
    json["rows"] = g.rows();
    json["cell_size_m"] = g.cellSize();
    json["crs"] = transform_->demCrsName();
    json["reprojection"] = nullptr;
    if (reprojection_) {
      json["reprojection"] = {{"target_crs", reprojection_->targetCrs},
                              {"resolution_m", reprojection_->resolution},
                              {"description", reprojectionText(*reprojection_, g)}};
    }
    json["bounds"] = {{"min_x", b.minX}, {"min_y", b.minY}, {"max_x", b.maxX}, {"max_y", b.maxY}};
    json["band"] = {{"min_clearance_m", p.minClearance},   {"max_clearance_m", p.maxClearance},
                    {"loiter_radius_m", p.loiterRadius},   {"map_edge", stp::toString(p.mapEdge)},
                    {"terrain", stp::toString(p.terrain)}, {"loiter_test", stp::toString(p.loiterTest)}};
    // What the planner accepts: with a tracking margin, the band shrunk by it.
    json["tracking_margin_m"] = settings_.options.trackingMargin;
    json["valid_loiter_share"] = planner_->planningMap().validLoiterShare();
    json["valid_loiter_share_without_margin"] = map_->validLoiterShare();
    json["wind_aware_limits"] =
        settings_.windAware ? windAwareLimitsJson(*settings_.windAware) : Json(nullptr);
    const DubinsAirplaneLimits& l = settings_.limits;
    json["aircraft"] = {{"turn_radius_m", l.turnRadius},
                        {"max_climb_deg", l.maxClimbAngle * 180.0 / kPi},
                        {"max_descent_deg", l.maxDescentAngle * 180.0 / kPi}};
    json["planner"] = stp::toString(settings_.options.planner);
    json["default_budget_s"] = std::min(settings_.budget.seconds, limits_.maxBudgetSeconds);
    json["limits"] = {{"max_budget_s", limits_.maxBudgetSeconds},
                      {"max_running_plans", limits_.maxRunningPlans},
                      {"max_body_bytes", limits_.maxBodyBytes},
                      {"plan_lease_s", limits_.leaseSeconds}};
    json["layers"] = {"/api/layers/hillshade.png", "/api/layers/valid.png"};
    json["files"] = missionTextFileNames();
    return json;
  }

  Json pointJson(double x, double y) const {
    Json json;
    json["x"] = x;
    json["y"] = y;
    json["on_map"] = dem_->geometry().contains(x, y);
    json["terrain_m"] = optionalNumber(dem_->tryHeight(x, y));
    json["d_min_m"] = optionalNumber(map_->tryMinSurface(x, y));
    json["d_max_m"] = optionalNumber(map_->tryMaxSurface(x, y));
    const SafetyMap& planning = planner_->planningMap();
    const double margin = settings_.options.trackingMargin;
    if (const auto cell = dem_->geometry().cellAt(x, y)) {
      const auto layer = [&](const FloatGrid& grid) {
        const double v = grid(cell->col, cell->row);
        return std::isnan(v) ? Json(nullptr) : Json(v);
      };
      json["cell_centre"] = {{"x", dem_->geometry().cellCentreX(cell->col)},
                             {"y", dem_->geometry().cellCentreY(cell->row)}};
      json["loiter_floor_m"] = layer(map_->loiterFloorLayer());
      json["loiter_ceiling_m"] = layer(map_->loiterCeilingLayer());
      if (margin > 0.0) {
        json["shrunk_band"] = {{"d_min_m", optionalNumber(planning.tryMinSurface(x, y))},
                               {"d_max_m", optionalNumber(planning.tryMaxSurface(x, y))},
                               {"loiter_floor_m", layer(planning.loiterFloorLayer())},
                               {"loiter_ceiling_m", layer(planning.loiterCeilingLayer())}};
      }
    }
    // The planner's own answer (in the band shrunk by the tracking margin), so that the page
    // shows and snaps to exactly the centres a plan accepts.
    try {
      const Loiter loiter = planner_->makeLoiter(x, y, LoiterDirection::kCounterClockwise);
      json["valid"] = true;
      json["loiter_altitude_m"] = loiter.altitude;
      json["reason"] = nullptr;
      json["message"] = nullptr;
      json["nearest_valid"] = loiterCentreJson(loiter);
    } catch (const LoiterPlacementError& e) {
      json["valid"] = false;
      json["loiter_altitude_m"] = nullptr;
      json["reason"] = toString(e.reason());
      json["message"] = e.what();
      if (margin > 0.0 && map_->isValidLoiterCentre(x, y)) {
        json["message"] = "valid in the band but not in the band shrunk by the tracking margin of " +
                          formatNumber(margin) + " m, which plans use: " + e.what();
      }
      json["nearest_valid"] = e.nearestValid() ? loiterCentreJson(*e.nearestValid()) : Json(nullptr);
    }
    if (margin > 0.0) json["valid_without_tracking_margin"] = map_->isValidLoiterCentre(x, y);
    std::lock_guard<std::mutex> lock(projMutex_);
    try {
      const GeodeticPoint p = transform_->toWgs84(x, y, 0.0);
      json["longitude"] = p.longitude;
      json["latitude"] = p.latitude;
    } catch (const Error&) {
      json["longitude"] = nullptr;  // PROJ cannot place it; the DEM coordinates stand
      json["latitude"] = nullptr;
    }
    return json;
  }

  // --- Plans ------------------------------------------------------------------------------

  void startPlan(const std::string& body, httplib::Response& res) {
    Json request;
    try {
      request = Json::parse(body);
    } catch (const Json::exception& e) {
      throw BadRequest(std::string("malformed JSON: ") + e.what());
    }
    if (!request.is_object()) throw BadRequest("the body must be a JSON object with start and goal");
    for (const char* key : {"start", "goal"}) {
      if (!request.contains(key) || !request[key].is_object())
        throw BadRequest(std::string(key) +
                         " must be an object {\"x\": X, \"y\": Y, \"direction\": \"cw\"|\"ccw\"}");
    }
    const Json& s = request["start"];
    const Json& g = request["goal"];
    const double sx = numberField(s, "x", "start.x");
    const double sy = numberField(s, "y", "start.y");
    const double gx = numberField(g, "x", "goal.x");
    const double gy = numberField(g, "y", "goal.y");
    const LoiterDirection sd = directionField(s, "start");
    const LoiterDirection gd = directionField(g, "goal");
    PlanBudget budget = settings_.budget;
    budget.seconds = std::min(budget.seconds, limits_.maxBudgetSeconds);
    if (request.contains("budget_s")) budget.seconds = numberField(request, "budget_s", "budget_s");
    if (!(budget.seconds > 0.0 && budget.seconds <= limits_.maxBudgetSeconds)) {
      std::ostringstream message;
      message << "budget_s must be in (0, " << limits_.maxBudgetSeconds << "] s";
      throw BadRequest(message.str());
    }
    std::shared_ptr<const SafePlanner> planner = planner_;
    if (request.contains("seed")) {
      if (!request["seed"].is_number_unsigned()) throw BadRequest("seed must be a whole number >= 0");
      PlannerOptions options = settings_.options;
      options.seed = request["seed"].get<std::uint64_t>();
      planner = std::make_shared<const SafePlanner>(map_, settings_.limits, options);
    }
    if (request.contains("snap") && !request["snap"].is_boolean())
      throw BadRequest("snap must be true or false");
    const bool snap = request.value("snap", false);
    const auto loiter = [&](double x, double y, LoiterDirection direction) {
      try {
        return planner->makeLoiter(x, y, direction);
      } catch (const LoiterPlacementError& e) {
        if (snap && e.nearestValid()) return *e.nearestValid();
        throw;
      }
    };
    // Which loiter a refusal is about, with why and the nearest valid centre.
    const auto placed = [&](const char* which, double x, double y, LoiterDirection direction) {
      try {
        return loiter(x, y, direction);
      } catch (const LoiterPlacementError& e) {
        Json details = {{"reason", toString(e.reason())}};
        details["nearest_valid"] = e.nearestValid() ? loiterCentreJson(*e.nearestValid()) : Json(nullptr);
        throw BadRequest(std::string(which) + ": " + e.what(), details);
      } catch (const Error& e) {
        throw BadRequest(std::string(which) + ": " + e.what());
      }
    };
    const Loiter start = placed("start", sx, sy, sd);
    const Loiter goal = placed("goal", gx, gy, gd);

    auto job = std::make_shared<Job>();
    job->budgetSeconds = budget.seconds;
    std::vector<std::thread> finishedThreads;
    {
      std::lock_guard<std::mutex> lock(jobsMutex_);
      if (stopping_) return sendError(res, 503, "the server is shutting down");
      if (running_ >= limits_.maxRunningPlans) {
        res.set_header("Retry-After", "1");
        return sendError(res, 429,
                         "too many plans running (the limit is " + std::to_string(limits_.maxRunningPlans) +
                             "); cancel one or wait for it",
                         {{"limit", limits_.maxRunningPlans}});
      }
      job->id = nextId_++;
      ++running_;
      jobs_[job->id] = job;
      job->thread = std::thread(
          [this, job, planner, start, goal, budget] { runJob(job, *planner, start, goal, budget); });
      // Forget the oldest finished plans beyond the limit (their threads have ended).
      for (auto it = jobs_.begin(); jobs_.size() > limits_.maxKeptPlans && it != jobs_.end();) {
        if (it->second->finished) {
          if (it->second->thread.joinable()) finishedThreads.push_back(std::move(it->second->thread));
          it = jobs_.erase(it);
        } else {
          ++it;
        }
      }
    }
    for (std::thread& t : finishedThreads) t.join();
    sendJson(res, 202, {{"id", job->id}, {"url", "/api/plans/" + std::to_string(job->id)}});
  }

  /// The planning thread of one job.
  void runJob(const std::shared_ptr<Job>& job, const SafePlanner& planner, const Loiter& start,
              const Loiter& goal, const PlanBudget& budget) {
    PlanCallbacks callbacks;
    callbacks.cancellation = job->token;
    callbacks.onImprovedSolution = [this, job](const FlightPath&, double length) {
      std::lock_guard<std::mutex> lock(jobsMutex_);
      if (!job->timeToFirstPath) job->timeToFirstPath = secondsSince(job->started);
      job->bestLength = length;
      ++job->improvements;
    };
    Json result;
    std::map<std::string, std::string> files;
    std::optional<MissionDescription> mission;
    try {
      PlanRun run;
      run.dem = dem_;
      run.reprojection = reprojection_;
      run.map = map_;
      run.start = start;
      run.result = planner.plan(start, goal, budget, callbacks);
      std::vector<std::string> names;
      {
        // PROJ objects are not for concurrent use: one transform at a time.
        std::lock_guard<std::mutex> lock(projMutex_);
        run.transform.emplace(dem_->geometry(), settings_.output.heights, settings_.output.demVerticalCrs);
        if (run.result.solved()) {
          describeSolvedRun(settings_, run);
          for (const std::string& name : missionTextFileNames()) {
            files[name] = missionFileText(name, settings_, run);
            names.push_back(name);
          }
        }
        result["summary"] = summaryJson(settings_, run, true, names);
        mission = run.mission;
        run.transform.reset();
      }
      if (run.result.solved()) result["path"] = pathSamples(run.result.path);
    } catch (const std::exception& e) {
      result["summary"] = {{"status", "error"}, {"message", e.what()}};
    }
    std::lock_guard<std::mutex> lock(jobsMutex_);
    result["elapsed_s"] = secondsSince(job->started);
    job->result = std::move(result);
    job->files = std::move(files);
    job->mission = std::move(mission);
    job->finished = true;
    --running_;
    reaperWake_.notify_all();  // the plan's progress streams send their last event now
  }

  /// The path every few metres with the terrain and the band below it, for the page's colours
  /// and its profile.
  Json pathSamples(const FlightPath& path) const {
    const double step = std::max(1.0, path.length() / 800.0);
    const auto count = static_cast<std::size_t>(std::ceil(path.length() / step));
    Json samples = Json::array();
    for (std::size_t i = 0; i <= count; ++i) {
      const double s = std::min(path.length(), static_cast<double>(i) * step);
      const DubinsState p = path.stateAt(s);
      const std::optional<double> terrain = dem_->tryHeight(p.x, p.y);
      samples.push_back({{"s", s},
                         {"x", p.x},
                         {"y", p.y},
                         {"z", p.z},
                         {"terrain", optionalNumber(terrain)},
                         {"d_min", optionalNumber(map_->tryMinSurface(p.x, p.y))},
                         {"d_max", optionalNumber(map_->tryMaxSurface(p.x, p.y))},
                         {"above_terrain", terrain ? Json(p.z - *terrain) : Json(nullptr)}});
    }
    return samples;
  }

  void planStatus(long id, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(jobsMutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end()) return sendError(res, 404, "no plan " + std::to_string(id));
    Job& job = *it->second;
    job.lastPolled = Clock::now();
    Json json = progressJson(job);
    if (job.finished) {
      json.update(job.result);
      std::vector<std::string> links;
      for (const auto& [name, text] : job.files)
        links.push_back("/api/plans/" + std::to_string(id) + "/files/" + name);
      json["downloads"] = links;
    }
    sendJson(res, 200, json);
  }

  /// The state of a plan without its result; call with the jobs mutex held.
  static Json progressJson(const Job& job) {
    Json json = {{"id", job.id}, {"state", job.finished ? "done" : "running"}};
    if (!job.cancelledBy.empty()) json["cancelled_by"] = job.cancelledBy;
    if (!job.finished) {
      json["elapsed_s"] = secondsSince(job.started);
      json["budget_s"] = job.budgetSeconds;
      json["first_path_found"] = job.timeToFirstPath.has_value();
      json["time_to_first_path_s"] = optionalNumber(job.timeToFirstPath);
      json["best_length_m"] = optionalNumber(job.bestLength);
      json["improvements"] = job.improvements;
    }
    return json;
  }

  /// The plan's progress as server-sent events, every 250 ms until it is done (the last event
  /// says "done"; the result is at GET /api/plans/{id}). The connection is the client's presence:
  /// when it breaks while the plan runs, the plan is cancelled. At most as many streams as plans
  /// may run, so that streams cannot take every one of httplib's threads.
  void planEvents(long id, httplib::Response& res) {
    std::shared_ptr<Job> job;
    {
      std::lock_guard<std::mutex> lock(jobsMutex_);
      const auto it = jobs_.find(id);
      if (it == jobs_.end()) return sendError(res, 404, "no plan " + std::to_string(id));
      if (streams_ >= limits_.maxRunningPlans)
        return sendError(res, 429, "too many progress streams; poll GET /api/plans/" + std::to_string(id));
      ++streams_;
      job = it->second;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, job](std::size_t, httplib::DataSink& sink) {
          std::string event;
          bool finished = false;
          {
            std::lock_guard<std::mutex> lock(jobsMutex_);
            job->lastPolled = Clock::now();
            event = "data: " + progressJson(*job).dump() + "\n\n";
            finished = job->finished;
          }
          if (stopRequested_ || !sink.write(event.data(), event.size())) return false;
          if (finished) {
            sink.done();
            return true;
          }
          std::unique_lock<std::mutex> lock(jobsMutex_);
          reaperWake_.wait_for(lock, std::chrono::milliseconds(250),
                               [&] { return stopping_ || job->finished; });
          return true;
        },
        [this, job](bool success) {
          std::lock_guard<std::mutex> lock(jobsMutex_);
          --streams_;
          if (!success && !job->finished && job->cancelledBy.empty()) {
            job->cancelledBy = "disconnect";
            job->token.cancel();
          }
        });
  }

  void cancelPlan(long id, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(jobsMutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end()) return sendError(res, 404, "no plan " + std::to_string(id));
    Job& job = *it->second;
    if (job.finished) return sendJson(res, 200, {{"id", id}, {"state", "done"}});
    if (job.cancelledBy.empty()) job.cancelledBy = "client";
    job.token.cancel();
    sendJson(res, 202, {{"id", id}, {"state", "cancelling"}});
  }

  void planFile(long id, const std::string& name, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(jobsMutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end()) return sendError(res, 404, "no plan " + std::to_string(id));
    const Job& job = *it->second;
    const auto& names = missionTextFileNames();
    if (std::find(names.begin(), names.end(), name) == names.end())
      return sendError(res, 404, "no file '" + name + "'; the files are path.json, path.csv, ...");
    if (!job.finished) return sendError(res, 409, "plan " + std::to_string(id) + " is still running");
    const auto file = job.files.find(name);
    if (file == job.files.end()) return sendError(res, 404, "plan " + std::to_string(id) + " found no path");
    const std::string ext = name.substr(name.rfind('.') + 1);
    const char* type = ext == "json" || ext == "plan" ? "application/json"
                       : ext == "geojson"             ? "application/geo+json"
                       : ext == "kml"                 ? "application/vnd.google-earth.kml+xml"
                       : ext == "csv"                 ? "text/csv"
                                                      : "text/plain";
    res.set_header("Content-Disposition", "attachment; filename=\"" + name + "\"");
    res.set_content(file->second, type);
  }

  /// One mission (mission.plan or mission.waypoints) of the solved plans `?plans=ID,ID,...` flown
  /// in that order, each starting on the previous one's goal loiter.
  void legsMission(const httplib::Request& req, const std::string& name, httplib::Response& res) {
    if (!req.has_param("plans")) throw BadRequest("the query needs plans=ID,ID,... (the legs in order)");
    const std::string list = req.get_param_value("plans");
    std::vector<long> ids;
    for (std::size_t at = 0; at <= list.size();) {
      const std::size_t comma = std::min(list.find(',', at), list.size());
      const std::string id = list.substr(at, comma - at);
      if (id.empty() || id.size() > 12 || id.find_first_not_of("0123456789") != std::string::npos)
        throw BadRequest("plans must be plan ids separated by commas, got '" + list + "'");
      ids.push_back(std::stol(id));
      at = comma + 1;
    }
    if (ids.size() > limits_.maxKeptPlans)
      throw BadRequest("at most " + std::to_string(limits_.maxKeptPlans) +
                       " legs (the plans the server keeps)");
    std::vector<MissionDescription> legs;
    {
      std::lock_guard<std::mutex> lock(jobsMutex_);
      for (const long id : ids) {
        const auto it = jobs_.find(id);
        if (it == jobs_.end())
          return sendError(res, 404,
                           "no plan " + std::to_string(id) + " (the server keeps the last " +
                               std::to_string(limits_.maxKeptPlans) + ")");
        if (!it->second->finished)
          return sendError(res, 409, "plan " + std::to_string(id) + " is still running");
        if (!it->second->mission) return sendError(res, 404, "plan " + std::to_string(id) + " found no path");
        legs.push_back(*it->second->mission);
      }
    }
    std::string text;
    {
      std::lock_guard<std::mutex> lock(projMutex_);
      text = name == "mission.plan" ? qgcPlanOfLegs(legs, *transform_)
                                    : mavlinkWaypointListOfLegs(legs, *transform_);
    }
    // Named apart from one plan's file of the same kind.
    const bool plan = name == "mission.plan";
    res.set_header("Content-Disposition", "attachment; filename=\"mission_" + std::to_string(legs.size()) +
                                              "_legs." + (plan ? "plan" : "waypoints") + "\"");
    res.set_content(text, plan ? "application/json" : "text/plain");
  }

  /// Cancels the running plans whose lease ran out, until the server stops.
  void reap() {
    std::unique_lock<std::mutex> lock(jobsMutex_);
    while (!stopping_) {
      reaperWake_.wait_for(lock, std::chrono::milliseconds(100));
      for (auto& [id, job] : jobs_) {
        if (!job->finished && job->cancelledBy.empty() &&
            secondsSince(job->lastPolled) > limits_.leaseSeconds) {
          job->cancelledBy = "lease";
          job->token.cancel();
        }
      }
    }
  }

  PlanRequest settings_;
  ServeLimits limits_;
  std::map<std::string, Asset> assets_;
  /// The DEM, or the upper terrain of a reprojection (pictures, terrain heights).
  std::shared_ptr<const ElevationGrid> dem_;
  std::optional<ReprojectOptions> reprojection_;
  std::optional<GeodeticTransform> transform_;
  mutable std::mutex projMutex_;
  std::shared_ptr<const SafetyMap> map_;
  std::shared_ptr<const SafePlanner> planner_;  ///< with the settings' seed
  std::string hillshadePng_;
  std::string validPng_;

  std::mutex jobsMutex_;
  std::condition_variable reaperWake_;
  std::map<long, std::shared_ptr<Job>> jobs_;
  long nextId_ = 1;
  std::size_t running_ = 0;
  std::size_t streams_ = 0;  ///< open progress streams
  bool stopping_ = false;
  std::thread reaper_;

  httplib::Server http_;
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> inRun_{false};
  bool loopbackOnly_ = true;  ///< bound to a loopback address: check the Host header
};

PlanServer::PlanServer(const PlanRequest& settings, const ServeLimits& limits, const std::string& leafletDir)
    : impl_(std::make_unique<Impl>(settings, limits, leafletDir)) {}
PlanServer::~PlanServer() = default;
int PlanServer::bind(const std::string& host, int port) { return impl_->bind(host, port); }
void PlanServer::run() { impl_->run(); }
void PlanServer::stop() { impl_->stop(); }
const SafetyMap& PlanServer::map() const { return impl_->map(); }

}  // namespace stp::cli::serve
