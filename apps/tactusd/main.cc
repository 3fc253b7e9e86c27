// tactusd: the daemon. Thin: parse, load and validate config, build, run.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "tactus/app/daemon.h"
#include "tactus/app/notify.h"
#include "tactus/app/scenario.h"
#include "tactus/config/data_path.h"
#include "tactus/core/error.h"
#include "tactus/core/log.h"

namespace {

// Set by SIGTERM, SIGINT and SIGHUP (no reload: a controlled stop as SIGTERM, so
// that a hang-up never kills the daemon uncontrolled); signals need one global.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void OnSignal(int signo) {
  g_signal.store(signo);
  g_stop.store(true);
}

std::string DefaultConfig() {
  return tactus::config::DataPath("config/tactusd.yaml", TACTUS_SOURCE_DATA_DIR,
                                  TACTUS_INSTALL_DATA_DIR);
}

std::int64_t SteadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

using tactus::log::kProgram;
using tactus::log::Level;

// --scenario: the same runner as `tactus scenario`; exit 0 completed, 1
// failed or timed out, 2 bad file.
int RunScenarioMode(const std::string& scenario_path, const std::string& csv_path, bool quiet) {
  tactus::app::Scenario scenario;
  try {
    scenario = tactus::app::LoadScenario(scenario_path);
  } catch (const tactus::Error& e) {
    kProgram.Write(Level::kError, std::nullopt, e.what());
    return 2;
  }
  try {
    tactus::app::ScenarioOptions options;
    options.progress = quiet ? nullptr : &std::cerr;
    options.csv_path = csv_path;
    const tactus::app::ScenarioResult r = tactus::app::RunScenario(scenario, options);
    std::cout << r.json << '\n';
    return r.outcome == "completed" ? 0 : 1;
  } catch (const tactus::ConfigError& e) {
    kProgram.Write(Level::kError, std::nullopt, e.what());
    return 2;
  } catch (const tactus::Error& e) {
    kProgram.Write(Level::kError, std::nullopt, e.what());
    return 1;
  }
}

// What the real-time loop measured, at the end of a real-time run.
void ReportRealtime(const tactus::app::Daemon& daemon) {
  kProgram.Logf(Level::kInfo, "real-time: %s", daemon.realtime_report().Describe().c_str());
  const auto s = tactus::control::Summarize(daemon.loop_stats());
  const auto us = [](auto ns) { return static_cast<double>(ns) / 1000.0; };
  kProgram.Logf(Level::kInfo,
                "loop: %lld ticks, %lld overruns, wake p50 %g us, p99 %g us, max %g us; compute "
                "p99 %g us",
                static_cast<long long>(s.ticks), static_cast<long long>(s.overruns),
                us(s.wake_p50_ns), us(s.wake_p99_ns), us(s.wake_max_ns), us(s.compute_p99_ns));
  const auto& lat = daemon.command_latency();
  if (lat.count() > 0)
    kProgram.Logf(Level::kInfo,
                  "command receipt to action: %lld commands, p50 %g us, p99 %g us, max %g us",
                  static_cast<long long>(lat.count()), us(lat.Quantile(0.5)),
                  us(lat.Quantile(0.99)), us(lat.max_ns()));
}

// Builds the daemon on the configured LCM URL and runs it until SIGTERM, SIGINT or
// SIGHUP (real-time) or `ticks` (lockstep; 0: until a signal).
int RunDaemon(const tactus::app::DaemonConfig& config, std::int64_t ticks) {
  try {
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGINT, OnSignal);
    std::signal(SIGHUP, OnSignal);
    auto node = std::make_shared<tactus::comms::LcmNode>(config.lcm.url);
    tactus::app::Daemon daemon(config, node);
    const tactus::app::SystemdNotifier notifier;
    kProgram.Logf(Level::kInfo, "backend %s, %s mode at %g Hz, LCM %s, commands on %s",
                  tactus::app::BackendName(config.backend), tactus::app::RunModeName(config.mode),
                  config.control.rate_hz, config.lcm.url.c_str(),
                  daemon.channels().command.c_str());
    if (daemon.measurable_pad_force_n() < config.supervisor.max_fingertip_force_n)
      kProgram.Logf(Level::kWarning,
                    "the pads saturate at %.1f N, below supervisor.max_fingertip_force_n %.1f N: "
                    "a force between the two is seen only as a saturated pad (an event)",
                    daemon.measurable_pad_force_n(), config.supervisor.max_fingertip_force_n);
    if (config.mode == tactus::app::RunMode::kLockstep) {
      notifier.Ready("lockstep");
      daemon.RunLockstep(ticks, g_stop);
      daemon.StopAndSettle(5000);
    } else {
      std::int64_t last_ping_us = 0;
      daemon.RunRealtime(
          g_stop,
          [&] {
            // What the OS granted, at start: a refusal (no CAP_SYS_NICE, say) is not fatal,
            // the loop runs with worse timing, but the operator must know at once.
            const tactus::control::RealtimeReport& rt = daemon.realtime_report();
            const bool all = !config.realtime.enable ||
                             (rt.fifo && (rt.memory_locked || !config.realtime.lock_memory));
            kProgram.Logf(all ? Level::kInfo : Level::kWarning, "real-time: %s",
                          rt.Describe().c_str());
            notifier.Ready("control loop running");
          },
          [&] {
            const std::int64_t t = SteadyMicros();
            if (config.systemd.watchdog && notifier.watchdog_usec() > 0 &&
                t - last_ping_us > static_cast<std::int64_t>(notifier.watchdog_usec() / 2)) {
              notifier.Watchdog();
              last_ping_us = t;
            }
          });
      ReportRealtime(daemon);
    }
    // What hostile or broken input cost: nothing of it reached a handler uncaught.
    kProgram.Logf(Level::kInfo,
                  "comms: %llu undecodable commands, %llu datagrams dropped before decoding, "
                  "%llu oversize, %llu handler exceptions",
                  static_cast<unsigned long long>(daemon.decode_failures()),
                  static_cast<unsigned long long>(node->dropped_datagrams()),
                  static_cast<unsigned long long>(node->dropped_oversize()),
                  static_cast<unsigned long long>(node->handler_exceptions()));
    notifier.Stopping();
    const int signo = g_signal.load();
    kProgram.Logf(Level::kInfo, "stopped in state %s%s%s",
                  std::string(tactus::control::SupervisorStateName(daemon.state())).c_str(),
                  signo != 0 ? " on " : "", signo != 0 ? sigabbrev_np(signo) : "");
    return 0;
  } catch (const tactus::Error& e) {
    kProgram.Write(Level::kError, std::nullopt, e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"tactusd: the tactus controller daemon"};
  std::string config_path = DefaultConfig();
  bool check_only = false;
  bool quiet = false;
  std::string mode, lcm_url, backend, log_level = "info";
  std::int64_t ticks = 0;
  std::string scenario_path, csv_path;
  cli.add_option("--config", config_path, "daemon configuration (YAML)");
  cli.add_flag("--check-config", check_only, "validate the configuration and exit");
  cli.add_option("--mode", mode, "realtime or lockstep (overrides the config)")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  cli.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config)");
  cli.add_option("--backend", backend, "sim, fake or galil (overrides the config)")
      ->check(CLI::IsMember({"sim", "fake", "galil"}));
  cli.add_option("--ticks", ticks, "lockstep: stop after this many control ticks");
  cli.add_option("--scenario", scenario_path,
                 "run this scenario headless (lockstep, memq://; its own daemon_config) and print "
                 "its JSON summary");
  cli.add_option("--csv", csv_path, "with --scenario: write the trajectory CSV here");
  cli.add_option("--log-level", log_level, "error, warning, notice, info or debug (default info)")
      ->check(CLI::IsMember({"error", "warning", "notice", "info", "debug"}));
  cli.add_flag("--quiet", quiet, "errors only on stderr (the same as --log-level error)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  tactus::log::Configure(
      {.program = "tactusd",
       .threshold = quiet ? Level::kError : *tactus::log::ParseLevel(log_level)});

  if (!scenario_path.empty()) return RunScenarioMode(scenario_path, csv_path, quiet);

  tactus::app::DaemonConfig config;
  try {
    config = tactus::app::LoadDaemonConfig(config_path);
    // CLI11 has checked the names (IsMember), so each is found.
    if (!backend.empty()) config.backend = *tactus::app::BackendFromName(backend);
    if (!mode.empty()) config.mode = *tactus::app::RunModeFromName(mode);
    using tactus::app::BackendKind;
    using tactus::app::RunMode;
    if (config.backend == BackendKind::kGalil && config.mode == RunMode::kLockstep)
      throw tactus::ConfigError(
          "--backend galil needs --mode realtime: real boards keep their own time");
    if (!lcm_url.empty()) config.lcm.url = lcm_url;
    if (check_only) {
      // Building the daemon loads and checks the bench and the wiring too.
      auto node = std::make_shared<tactus::comms::LcmNode>("memq://");
      const tactus::app::Daemon daemon(config, node);
      std::cout << config_path << ": ok (backend " << tactus::app::BackendName(config.backend)
                << ", mode " << tactus::app::RunModeName(config.mode) << ", "
                << config.control.rate_hz << " Hz)\n";
      return 0;
    }
  } catch (const tactus::Error& e) {
    kProgram.Write(Level::kError, std::nullopt, e.what());
    return 2;
  }
  return RunDaemon(config, ticks);
}
