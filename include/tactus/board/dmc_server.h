#pragma once
/// @file
/// `DmcServer`: serves one `MotionBoard` over TCP in the DMC language, one port per board.
/// Single-threaded and poll-driven (no locks); not real-time: allocates, makes system calls.
/// Behaviour with clients: docs/board.md, "TCP behaviour".

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tactus/board/dmc_interpreter.h"
#include "tactus/board/unique_fd.h"

namespace tactus::board {

struct DmcServerConfig {
  std::string bind_address = "127.0.0.1";  ///< IPv4 dotted quad
  std::uint16_t port = 0;                  ///< 0: ephemeral
  std::size_t max_clients = 8;
  std::size_t max_pending_output = 64 * 1024;
  /// A client that sends nothing for this long (and has no WC waiting) is closed, and
  /// when `max_clients` are connected a newcomer takes the place of the one silent
  /// longest, if that one has been silent for `min_idle_to_replace`: idle connections
  /// never lock out a working client. 0: never closed for silence.
  std::chrono::milliseconds idle_timeout{10000};
  std::chrono::milliseconds min_idle_to_replace{1000};
};

class DmcServer {
 public:
  /// Binds and listens. @throws tactus::Error naming the address and errno.
  explicit DmcServer(const DmcServerConfig& config);
  ~DmcServer();
  DmcServer(const DmcServer&) = delete;
  DmcServer& operator=(const DmcServer&) = delete;

  /// The bound port (the ephemeral one when the config said 0).
  std::uint16_t port() const { return port_; }

  /// Accepts new clients, reads, executes and replies; waits up to
  /// `timeout` for socket activity. Re-checks waiting WCs on every call.
  void Poll(MotionBoard& board, std::chrono::milliseconds timeout);

  std::size_t client_count() const { return sessions_.size(); }
  /// Connections closed so far (by the peer or by the server).
  std::size_t disconnects() const { return disconnects_; }
  /// Of those, closed for silence (the idle timeout, or to make room for a newcomer).
  std::size_t idle_closes() const { return idle_closes_; }

 private:
  struct Session;
  void Accept(MotionBoard& board);
  bool Serve(Session& s, MotionBoard& board);  // false: close it
  bool Flush(Session& s);
  void Close(std::size_t index, MotionBoard& board);

  DmcServerConfig config_;
  UniqueFd listener_;
  std::uint16_t port_ = 0;
  DmcInterpreter interpreter_;
  std::vector<std::unique_ptr<Session>> sessions_;
  std::uint32_t contour_owner_ = 0;  // session id that issued the current CM; 0 = none
  std::uint32_t next_session_id_ = 1;
  std::size_t disconnects_ = 0;
  std::size_t idle_closes_ = 0;
};

}  // namespace tactus::board
