#pragma once
/// @file
/// `GalilSimServer`: the core of `tactus-galil-sim`, the simulated bench as three Galil controllers
/// (one `DmcServer` each, ports port..port+2, loopback by default). Single-threaded; not real-time
/// code (allocates, system calls). Loop and step on demand: docs/sim.md, "`tactus-galil-sim`".

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "tactus/board/dmc_server.h"
#include "tactus/sim/sim_board.h"

namespace tactus::sim {

struct GalilSimServerConfig {
  std::string bind_address = "127.0.0.1";  ///< IPv4 dotted quad
  std::uint16_t port = 0;                  ///< board 1; 0: ephemeral ports
  std::size_t max_clients = 8;             ///< per board
  std::chrono::milliseconds idle_timeout{10000};  ///< board::DmcServerConfig::idle_timeout
};

/// What `Run` did.
struct GalilSimRunStats {
  std::uint64_t samples = 0;
  /// Real time: samples that started after their deadline had passed by
  /// more than one TM (the bench fell behind the wall clock).
  std::uint64_t late_samples = 0;
  double wall_s = 0.0;
};

class GalilSimServer {
 public:
  /// Builds the bench and binds the three ports. @throws tactus::Error
  /// naming the address and errno, or InvalidArgument for a port above
  /// 65533 (P + 2 must exist) or a bad model.
  GalilSimServer(const SimModel& model, std::uint64_t seed, const GalilSimServerConfig& config);
  ~GalilSimServer();
  GalilSimServer(const GalilSimServer&) = delete;
  GalilSimServer& operator=(const GalilSimServer&) = delete;

  /// The bound port of board `b` (0..2).
  std::uint16_t port(int b) const;

  /// Accepts, reads, executes and replies on all three boards, without
  /// waiting for socket activity.
  void Serve();
  /// One sample of the whole bench (all three boards together).
  void StepSample() { boards_.StepSample(); }

  /// Serve and step until `stop` is set (or `max_samples` samples, if > 0):
  /// `real_time` paces one sample per TM on the monotonic clock, otherwise
  /// the bench runs as fast as the CPU allows.
  GalilSimRunStats Run(bool real_time, const std::atomic<bool>& stop,
                       std::uint64_t max_samples = 0);

  SimBoards& boards() { return boards_; }
  const board::DmcServer& server(int b) const { return *servers_[static_cast<std::size_t>(b)]; }

 private:
  SimBoards boards_;
  std::array<std::unique_ptr<board::DmcServer>, kNumBoards> servers_;
};

}  // namespace tactus::sim
