#pragma once
/// @file
/// `GalilTcpBoard`: a `MotionBoard` that speaks DMC ASCII over TCP to a Galil DMC-40x0 (or a
/// `DmcServer`). Allocation-free after construction; each call blocks at most `reply_timeout`; a
/// dropped link is reconnected only by `Reconnect` (AsyncBoard's I/O thread does, with backoff).
/// Link policy: docs/board.md, "TCP behaviour".

#include <array>
#include <chrono>
#include <cstdint>
#include <string>

#include "tactus/board/dmc_codec.h"
#include "tactus/board/motion_board.h"
#include "tactus/board/unique_fd.h"

namespace tactus::board {

struct GalilTcpConfig {
  std::string host = "127.0.0.1";  ///< IPv4 dotted quad
  std::uint16_t port = 0;
  std::chrono::milliseconds connect_timeout{1000};
  /// Per call, send and receive together. ≥ 50 ms in CI (docs/architecture.md).
  std::chrono::milliseconds reply_timeout{200};
};

class GalilTcpBoard final : public MotionBoard {
 public:
  /// Connects. @throws tactus::Error naming host, port and the reason.
  explicit GalilTcpBoard(GalilTcpConfig config);

  BoardResult ReadRecord(DataRecord& out) override;
  BoardResult SetParameter(AxisParameter p, AxisSet axes, const PerAxis<double>& values) override;
  BoardResult GetParameter(AxisParameter p, PerAxis<double>& out) override;
  BoardResult PositionAbsolute(AxisSet axes, const PerAxis<std::int32_t>& target_counts) override;
  BoardResult PositionRelative(AxisSet axes, const PerAxis<std::int32_t>& distance_counts) override;
  BoardResult Begin(AxisSet axes) override;
  BoardResult ContourMode(AxisSet axes) override;
  BoardResult SetContourTime(int exponent) override;
  BoardResult ContourData(const PerAxis<std::int32_t>& increments_counts) override;
  BoardResult ContourData(const PerAxis<std::int32_t>& increments_counts, int exponent) override;
  BoardResult EndContour() override;
  BoardResult ServoHere(AxisSet axes) override;
  BoardResult MotorOff(AxisSet axes) override;
  BoardResult Stop(AxisSet axes) override;
  BoardResult Abort() override;
  BoardResult SetSampleTime(std::int32_t microseconds) override;
  BoardResult GetSampleTime(std::int32_t& microseconds) override;
  BoardResult GetContourTime(int& exponent) override;

  /// Closes any connection and connects again. Not real-time safe.
  BoardResult Reconnect() override;
  bool connected() const { return socket_.valid(); }

 private:
  /// Sends `line_` and collects `line_.command_count()` responses into
  /// `responses_`. On `?`, fetches the TC code.
  BoardResult Transact();
  BoardResult Simple(const DmcCommand& cmd);
  BoardResult QueryNumbers(const DmcCommand& cmd, std::span<double> out, int expected);
  BoardResult Drop(BoardStatus why);

  GalilTcpConfig config_;
  UniqueFd socket_;
  DmcLineWriter line_;
  std::array<char, kMaxReplyLength> rx_{};
  std::size_t rx_length_ = 0;
  std::array<DmcResponse, 8> responses_{};
  int response_count_ = 0;
  bool underrun_latched_ = false;
};

}  // namespace tactus::board
