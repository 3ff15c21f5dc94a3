#pragma once

// Private to the stp CLI: the server of `stp serve`: one DEM, its safety layers and a planner,
// behind an HTTP API and the operator's page. It serves only its own routes: the page, Leaflet's
// files (read into memory when the server is made), the layer images and the JSON API; no
// request path reaches the file system.

#include <cstddef>
#include <memory>
#include <string>

#include "Planning.hpp"

namespace stp::cli::serve {

/// What the server lets its clients spend.
struct ServeLimits {
  double maxBudgetSeconds = 30.0;    ///< longest planning budget a request may ask for [s]
  std::size_t maxRunningPlans = 2;   ///< plans at once; one more is refused with 429
  std::size_t maxKeptPlans = 32;     ///< finished plans kept for their results; the oldest go first
  std::size_t maxBodyBytes = 16384;  ///< larger request bodies are refused with 413
  /// A running plan nobody has polled (GET /api/plans/{id}) for this long is cancelled: the page
  /// polls every few hundred milliseconds, so a closed page stops its plan [s].
  double leaseSeconds = 10.0;
  int layerPixels = 2000;  ///< longer side of the layer images at most [px]
};

/// The server for one DEM. `settings` are the layer, planning and export options of
/// `stp serve` (start and goal are ignored: every plan brings its own); the DEM is
/// `settings.dem`. Throws as readElevationGrid, SafetyMap, SafePlanner and GeodeticTransform do,
/// and IoError when Leaflet's files are not in `leafletDir`.
class PlanServer {
 public:
  PlanServer(const PlanRequest& settings, const ServeLimits& limits,
             const std::string& leafletDir = "/usr/share/javascript/leaflet");
  ~PlanServer();  ///< stops, cancels the running plans and waits for them
  PlanServer(const PlanServer&) = delete;
  PlanServer& operator=(const PlanServer&) = delete;

  /// Binds to `host`:`port` (0: a free port) and returns the port. Throws IoError when it cannot.
  int bind(const std::string& host, int port);
  /// Serves until stop(); call after bind().
  void run();
  /// Makes run() return; safe from any thread, also before run().
  void stop();

  const SafetyMap& map() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// The operator's page (one HTML file with its script), embedded in the binary.
const std::string& pageHtml();

}  // namespace stp::cli::serve
