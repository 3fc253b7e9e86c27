#include "tactus/sim/galil_sim_server.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "tactus/core/error.h"

namespace tactus::sim {
namespace {

constexpr std::int64_t kNanosPerSecond = 1'000'000'000;

timespec AddNanos(timespec t, std::int64_t ns) {
  const std::int64_t total = t.tv_nsec + ns;
  t.tv_sec += static_cast<time_t>(total / kNanosPerSecond);
  t.tv_nsec = static_cast<long>(total % kNanosPerSecond);
  return t;
}

std::int64_t NanosBetween(const timespec& a, const timespec& b) {
  return (static_cast<std::int64_t>(b.tv_sec) - a.tv_sec) * kNanosPerSecond +
         (b.tv_nsec - a.tv_nsec);
}

}  // namespace

GalilSimServer::GalilSimServer(const SimModel& model, std::uint64_t seed,
                               const GalilSimServerConfig& config)
    : boards_(model, seed) {
  if (config.port > 65533)
    throw InvalidArgument("tactus-galil-sim: --port " + std::to_string(config.port) +
                          " leaves no room for boards 2 and 3 (P + 2 <= 65535)");
  for (int b = 0; b < kNumBoards; ++b) {
    board::DmcServerConfig c;
    c.bind_address = config.bind_address;
    c.port = config.port == 0 ? 0 : static_cast<std::uint16_t>(config.port + b);
    c.max_clients = config.max_clients;
    c.idle_timeout = config.idle_timeout;
    servers_[static_cast<std::size_t>(b)] = std::make_unique<board::DmcServer>(c);
  }
}

GalilSimServer::~GalilSimServer() = default;

std::uint16_t GalilSimServer::port(int b) const {
  return servers_[static_cast<std::size_t>(b)]->port();
}

void GalilSimServer::Serve() {
  for (int b = 0; b < kNumBoards; ++b)
    servers_[static_cast<std::size_t>(b)]->Poll(boards_.board(b), std::chrono::milliseconds(0));
}

GalilSimRunStats GalilSimServer::Run(bool real_time, const std::atomic<bool>& stop,
                                     std::uint64_t max_samples) {
  GalilSimRunStats stats;
  const std::int64_t period_ns =
      static_cast<std::int64_t>(boards_.bench().model().sample_time_s * 1e9 + 0.5);
  timespec start{};
  clock_gettime(CLOCK_MONOTONIC, &start);
  timespec deadline = start;
  while (!stop.load() && (max_samples == 0 || stats.samples < max_samples)) {
    Serve();
    if (real_time) {
      deadline = AddNanos(deadline, period_ns);
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      const std::int64_t late_ns = NanosBetween(deadline, now);
      if (late_ns > period_ns) {
        ++stats.late_samples;
        // Far behind (a stopped process, a loaded machine): restart the
        // schedule from now rather than racing to catch up.
        if (late_ns > 100 * period_ns) deadline = now;
      } else if (late_ns < 0) {
        // Sleep in short slices so that clients are still served within
        // about a millisecond whatever TM is.
        while (NanosBetween(now, deadline) > 0 && !stop.load()) {
          const timespec slice =
              AddNanos(now, std::min<std::int64_t>(NanosBetween(now, deadline), 1'000'000));
          clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &slice, nullptr);
          clock_gettime(CLOCK_MONOTONIC, &now);
          if (NanosBetween(now, deadline) > 0) Serve();
        }
      }
    }
    boards_.StepSample();
    ++stats.samples;
  }
  timespec end{};
  clock_gettime(CLOCK_MONOTONIC, &end);
  stats.wall_s = static_cast<double>(NanosBetween(start, end)) * 1e-9;
  return stats;
}

}  // namespace tactus::sim
