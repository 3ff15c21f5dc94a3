// stp serve: the operator's page and its JSON API for one DEM, on a local HTTP port.

#include <pthread.h>
#include <signal.h>

#include <csignal>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "Commands.hpp"
#include "Planning.hpp"
#include "serve/PlanServer.hpp"

namespace stp::cli {
namespace {

struct ServeArgs {
  PlanRequest settings;
  PlanningArgs planning;
  int port = 8080;
  std::string bind = "127.0.0.1";
  serve::ServeLimits limits;
};

void declareServeArgs(CLI::App& app, ServeArgs& a) {
  addPositional(app, "DEM", a.settings.dem, "elevation raster");
  addInteger(app, "port", a.port, 0, 65535, "TCP port (0: any free port)");
  addText(app, "bind", a.bind, "ADDRESS",
          "address to listen on (default 127.0.0.1: this machine only; 0.0.0.0: every network)");
  declareDemReadOptions(app, a.settings.read);
  declarePlanningOptions(app, a.settings, a.planning);
  addNumber(app, "max-budget", a.limits.maxBudgetSeconds, "SECONDS",
            "longest planning budget a page may ask for");
  addInteger(app, "max-plans", a.limits.maxRunningPlans, 1, 8, "plans running at once");
  declareExportOptions(app, a.settings.output, a.planning);
}

/// Serves until SIGINT or SIGTERM. The signals are blocked in every thread and taken by one
/// thread with sigwait, which stops the server outside any signal handler.
int runServe(ServeArgs a) {
  resolvePlanningOptions(a.planning, a.settings);
  checkExportOptions(a.settings.output);
  if (!(a.limits.maxBudgetSeconds > 0.0)) throw UsageError("--max-budget must be positive");
  if (!(a.settings.budget.seconds > 0.0)) throw UsageError("--budget must be positive");

  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  // A client that goes away while its answer is written must not end the server.
  std::signal(SIGPIPE, SIG_IGN);

  std::cerr << "stp serve: loading " << a.settings.dem << " and computing the safety layers...\n";
  serve::PlanServer server(a.settings, a.limits);
  const int port = server.bind(a.bind, a.port);
  if (a.bind != "127.0.0.1" && a.bind != "localhost" && a.bind != "::1") {
    std::cerr << "stp serve: WARNING: listening on " << a.bind
              << ", not only on this machine: anyone who can reach this address can plan on it\n";
  }
  const std::string host = a.bind == "0.0.0.0" ? "127.0.0.1" : a.bind;
  std::cout << "stp serve: open http://" << host << ":" << port << "/ in a browser (Ctrl-C stops)"
            << std::endl;

  std::thread waiter([&server, &signals] {
    int signal = 0;
    sigwait(&signals, &signal);
    server.stop();
  });
  server.run();
  // run() also returns when listening fails; wake the waiter in that case (a second stop is harmless).
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  std::cerr << "stp serve: stopped\n";
  return kExitOk;
}

std::function<int()> declareServe(CLI::App& app) {
  auto args = std::make_shared<ServeArgs>();
  declareServeArgs(app, *args);
  return [&app, args] {
    requirePositional(app, "DEM", "expected exactly one DEM file");
    return runServe(*args);
  };
}

}  // namespace

Command serveCommand() {
  return {"serve", "serve the operator's page and a JSON API to plan on one DEM",
          "stp serve DEM [--port 8080] [--bind 127.0.0.1] [options]", &declareServe};
}

}  // namespace stp::cli
