// tactus-galil-sim: the simulated bench served as three Galil controllers
// (board 1 on --port P, board 2 on P+1, board 3 on P+2). Thin: parse, load
// the test bed, build, run until SIGTERM/SIGINT.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "tactus/config/data_path.h"
#include "tactus/core/error.h"
#include "tactus/core/log.h"
#include "tactus/sim/galil_sim_server.h"
#include "tactus/sim/sim_model.h"

namespace {

std::atomic<bool> g_stop{false};  // set by SIGTERM/SIGINT; signals need one global

extern "C" void OnSignal(int) { g_stop.store(true); }

std::string DefaultTestbed() {
  return tactus::config::DataPath("config/testbed.yaml", TACTUS_SOURCE_DATA_DIR,
                                  TACTUS_INSTALL_DATA_DIR);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"tactus-galil-sim: the simulated test bed as three Galil DMC controllers over TCP"};
  std::string testbed = DefaultTestbed();
  tactus::sim::GalilSimServerConfig config;
  config.port = 5023;  // unprivileged stand-in for Galil's port 23
  std::uint64_t seed = 1;
  std::uint64_t max_samples = 0;
  std::string object, finger_type;
  bool fast = false;
  cli.add_option("--config", testbed, "test bed description (YAML with the sim section)");
  cli.add_option(
         "--port", config.port,
         "board 1's TCP port; board 2 is on port+1, board 3 on port+2; 0 picks three free ports")
      ->check(CLI::Range(0, 65533));
  cli.add_option("--bind", config.bind_address,
                 "IPv4 address to listen on (default loopback only)");
  double idle_timeout_s = static_cast<double>(config.idle_timeout.count()) / 1000.0;
  cli.add_option("--idle-timeout-s", idle_timeout_s,
                 "close a client silent this long (a full board gives a newcomer the place of "
                 "one silent for 1 s or more); 0: never")
      ->check(CLI::Range(0.0, 86400.0));
  cli.add_option("--seed", seed, "simulation seed (pad noise, ODE)");
  cli.add_option("--object", object, "object from sim.objects (default: sim.object)");
  cli.add_option("--finger-type", finger_type, "finger type from sim.finger_types");
  cli.add_flag("--as-fast-as-possible", fast,
               "step the bench as fast as the CPU allows, not in real time");
  cli.add_option("--max-samples", max_samples,
                 "stop after this many samples (0: run until signalled)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  tactus::log::Configure({.program = "tactus-galil-sim"});
  config.idle_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(idle_timeout_s * 1000.0));

  std::unique_ptr<tactus::sim::GalilSimServer> server;
  try {
    tactus::sim::SimModel model = tactus::sim::LoadSimModel(testbed);
    if (!object.empty()) tactus::sim::SelectObject(model, object);
    if (!finger_type.empty()) tactus::sim::SelectFingerType(model, finger_type);
    server = std::make_unique<tactus::sim::GalilSimServer>(model, seed, config);
  } catch (const tactus::Error& e) {
    tactus::log::kProgram.Write(tactus::log::Level::kError, std::nullopt, e.what());
    return 2;
  }

  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGPIPE, SIG_IGN);
  // One line on stdout that scripts (and the app test) can parse.
  std::cout << "tactus-galil-sim: listening on " << config.bind_address << " ports "
            << server->port(0) << ' ' << server->port(1) << ' ' << server->port(2) << " ("
            << (fast ? "as fast as possible" : "real time") << ")" << std::endl;
  const tactus::sim::GalilSimRunStats stats = server->Run(!fast, g_stop, max_samples);
  tactus::log::kProgram.Logf(tactus::log::Level::kInfo,
                             "stopped after %lld samples in %g s (%lld late)",
                             static_cast<long long>(stats.samples), stats.wall_s,
                             static_cast<long long>(stats.late_samples));
  return 0;
}
