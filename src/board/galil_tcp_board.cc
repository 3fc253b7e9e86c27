#include "tactus/board/galil_tcp_board.h"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cmath>

#include "socket_util.h"
#include "tactus/core/error.h"

namespace tactus::board {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t U(int i) { return static_cast<std::size_t>(i); }

int RemainingMs(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

PerAxis<double> ToDoubles(const PerAxis<std::int32_t>& v) {
  PerAxis<double> d{};
  for (int i = 0; i < kAxisCount; ++i) d[U(i)] = v[U(i)];
  return d;
}

bool ToInt32(double v, std::int32_t& out) {
  if (!(v >= INT32_MIN && v <= INT32_MAX)) return false;
  out = static_cast<std::int32_t>(std::llround(v));
  return true;
}

}  // namespace

GalilTcpBoard::GalilTcpBoard(GalilTcpConfig config) : config_(std::move(config)) {
  std::string error;
  socket_ = detail::ConnectTcp(config_.host, config_.port, config_.connect_timeout, error);
  if (!socket_.valid()) throw Error("GalilTcpBoard: cannot connect to " + error);
}

BoardResult GalilTcpBoard::Reconnect() {
  socket_.Reset();
  std::string error;
  socket_ = detail::ConnectTcp(config_.host, config_.port, config_.connect_timeout, error);
  return socket_.valid() ? BoardResult::Ok() : BoardResult::Failed(BoardStatus::kDisconnected);
}

BoardResult GalilTcpBoard::Drop(BoardStatus why) {
  socket_.Reset();
  return BoardResult::Failed(why);
}

BoardResult GalilTcpBoard::Transact() {
  if (!socket_.valid()) return BoardResult::Failed(BoardStatus::kDisconnected);
  const int expected = line_.command_count();
  if (expected <= 0 || expected > static_cast<int>(responses_.size()))
    return BoardResult::Failed(BoardStatus::kProtocolError);
  const std::string_view request = line_.Finish();
  const Clock::time_point deadline = Clock::now() + config_.reply_timeout;

  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(socket_.get(), request.data() + sent, request.size() - sent,
                             MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      pollfd p{socket_.get(), POLLOUT, 0};
      if (::poll(&p, 1, RemainingMs(deadline)) <= 0) return Drop(BoardStatus::kTimeout);
      continue;
    }
    return Drop(BoardStatus::kDisconnected);
  }

  rx_length_ = 0;
  response_count_ = 0;
  std::size_t parse_pos = 0;
  bool rejected = false;
  while (true) {
    DmcResponse r;
    bool malformed = false;
    while (response_count_ < expected && !rejected &&
           NextResponse(std::string_view(rx_.data(), rx_length_), parse_pos, r, malformed)) {
      responses_[U(response_count_++)] = r;
      rejected = !r.ok;  // the board skips the rest of a line after a '?'
    }
    if (malformed) return Drop(BoardStatus::kProtocolError);
    if (response_count_ == expected || rejected) break;
    if (rx_length_ == rx_.size()) return Drop(BoardStatus::kProtocolError);
    pollfd p{socket_.get(), POLLIN, 0};
    const int ready = ::poll(&p, 1, RemainingMs(deadline));
    if (ready <= 0) return Drop(BoardStatus::kTimeout);
    const ssize_t got =
        ::recv(socket_.get(), rx_.data() + rx_length_, rx_.size() - rx_length_, MSG_DONTWAIT);
    if (got == 0) return Drop(BoardStatus::kDisconnected);
    if (got < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      return Drop(BoardStatus::kDisconnected);
    }
    rx_length_ += static_cast<std::size_t>(got);
  }
  // Anything after the last expected terminator means the streams no longer
  // line up (e.g. a late reply to a request that timed out earlier).
  if (parse_pos != rx_length_) return Drop(BoardStatus::kProtocolError);
  if (!rejected) return BoardResult::Ok();

  // Fetch the reason: MG _TC.
  line_.Clear();
  const MgItem tc_item{MgOperand::kErrorCode, 0};
  line_.Append(MakeMessageCommand(std::span<const MgItem>(&tc_item, 1)));
  const BoardResult r = Transact();
  if (!r.ok()) return r;
  double code = 0.0;
  std::int32_t tc = 0;
  if (!responses_[0].ok || ParseNumberList(responses_[0].data, std::span<double>(&code, 1)) != 1 ||
      !ToInt32(code, tc) || tc < 0 || tc > 255)
    return Drop(BoardStatus::kProtocolError);
  return BoardResult::Rejected(static_cast<TcCode>(tc));
}

BoardResult GalilTcpBoard::Simple(const DmcCommand& cmd) {
  line_.Clear();
  if (!line_.Append(cmd)) return BoardResult::Failed(BoardStatus::kProtocolError);
  return Transact();
}

BoardResult GalilTcpBoard::QueryNumbers(const DmcCommand& cmd, std::span<double> out,
                                        int expected) {
  const BoardResult r = Simple(cmd);
  if (!r.ok()) return r;
  if (ParseNumberList(responses_[0].data, out) != expected)
    return BoardResult::Failed(BoardStatus::kProtocolError);
  return BoardResult::Ok();
}

BoardResult GalilTcpBoard::ReadRecord(DataRecord& out) {
  line_.Clear();
  line_.Append(MakeAxisCommand(DmcOpcode::kTellPosition, AxisSet::None()));
  line_.Append(MakeAxisCommand(DmcOpcode::kTellError, AxisSet::None()));
  line_.Append(MakeAxisCommand(DmcOpcode::kTellTorque, AxisSet::None()));
  line_.Append(MakeAxisCommand(DmcOpcode::kTellSwitches, AxisSet::None()));
  line_.Append(MakeAxisCommand(DmcOpcode::kStopCode, AxisSet::None()));
  static constexpr MgItem kStatus[] = {{MgOperand::kContourSpace, 0},
                                       {MgOperand::kContourTime, 0},
                                       {MgOperand::kStatusByte, 0},
                                       {MgOperand::kErrorCode, 0},
                                       {MgOperand::kTime, 0}};
  static constexpr MgItem kAnalog[] = {{MgOperand::kAnalogInput, 1}, {MgOperand::kAnalogInput, 2},
                                       {MgOperand::kAnalogInput, 3}, {MgOperand::kAnalogInput, 4},
                                       {MgOperand::kAnalogInput, 5}, {MgOperand::kAnalogInput, 6},
                                       {MgOperand::kAnalogInput, 7}, {MgOperand::kAnalogInput, 8}};
  line_.Append(MakeMessageCommand(kStatus));
  if (!line_.Append(MakeMessageCommand(kAnalog)))
    return BoardResult::Failed(BoardStatus::kProtocolError);
  const BoardResult r = Transact();
  if (!r.ok()) return r;

  std::array<PerAxis<double>, 5> axis_values{};
  for (int k = 0; k < 5; ++k)
    if (ParseNumberList(responses_[U(k)].data, axis_values[U(k)]) != kAxisCount)
      return BoardResult::Failed(BoardStatus::kProtocolError);
  std::array<double, 5> status{};
  std::array<double, kAnalogCount> analog{};
  if (ParseNumberList(responses_[5].data, status) != 5 ||
      ParseNumberList(responses_[6].data, analog) != kAnalogCount)
    return BoardResult::Failed(BoardStatus::kProtocolError);

  for (int i = 0; i < kAxisCount; ++i) {
    AxisRecord& a = out.axes[U(i)];
    std::int32_t sw = 0, sc = 0;
    if (!ToInt32(axis_values[0][U(i)], a.position_counts) ||
        !ToInt32(axis_values[1][U(i)], a.position_error_counts) ||
        !ToInt32(axis_values[3][U(i)], sw) || !ToInt32(axis_values[4][U(i)], sc) || sw < 0 ||
        sw > 255 || sc < 0 || sc > 255)
      return BoardResult::Failed(BoardStatus::kProtocolError);
    a.torque_v = axis_values[2][U(i)];
    a.switches = static_cast<std::uint8_t>(sw);
    a.stop_code = static_cast<StopCode>(sc);
  }
  // A number DMC allows (10 digits) may not fit the field: a protocol error, never a
  // conversion out of range (undefined behaviour; the reply fuzzer's first finding).
  std::int32_t space = 0, status_byte = 0, error_code = 0;
  if (!ToInt32(status[0], space) || !ToInt32(status[2], status_byte) ||
      !ToInt32(status[3], error_code) || !(status[4] >= 0.0 && status[4] <= UINT32_MAX))
    return BoardResult::Failed(BoardStatus::kProtocolError);
  out.contour_buffer_space = space;
  const bool contouring = (status_byte & kTbContouring) != 0;
  out.contour_state = !contouring
                          ? ContourState::kOff
                          : (status[1] == -1.0 ? ContourState::kPaused : ContourState::kRunning);
  if (error_code == static_cast<int>(TcCode::kContourDataTooSlow)) underrun_latched_ = true;
  out.contour_underrun = underrun_latched_;
  out.sample_counter = static_cast<std::uint32_t>(status[4]);
  for (int c = 0; c < kAnalogCount; ++c)
    out.analog_counts[U(c)] = AnalogVoltsToCounts(analog[U(c)]);
  return BoardResult::Ok();
}

BoardResult GalilTcpBoard::SetParameter(AxisParameter p, AxisSet axes,
                                        const PerAxis<double>& values) {
  if (axes.Empty()) return BoardResult::Ok();
  return Simple(MakeValueCommand(OpcodeOf(p), axes, values));
}

BoardResult GalilTcpBoard::GetParameter(AxisParameter p, PerAxis<double>& out) {
  return QueryNumbers(MakeQueryCommand(OpcodeOf(p), AxisSet::All()), out, kAxisCount);
}

BoardResult GalilTcpBoard::PositionAbsolute(AxisSet axes,
                                            const PerAxis<std::int32_t>& target_counts) {
  if (axes.Empty()) return BoardResult::Ok();
  return Simple(MakeValueCommand(DmcOpcode::kPositionAbsolute, axes, ToDoubles(target_counts)));
}

BoardResult GalilTcpBoard::PositionRelative(AxisSet axes,
                                            const PerAxis<std::int32_t>& distance_counts) {
  if (axes.Empty()) return BoardResult::Ok();
  return Simple(MakeValueCommand(DmcOpcode::kPositionRelative, axes, ToDoubles(distance_counts)));
}

BoardResult GalilTcpBoard::Begin(AxisSet axes) {
  return Simple(MakeAxisCommand(DmcOpcode::kBegin, axes));
}

BoardResult GalilTcpBoard::ContourMode(AxisSet axes) {
  if (axes.Empty()) return BoardResult::Rejected(TcCode::kOperandError);
  // _TC keeps the last error until TC reads it: an earlier contour's underrun (TC 42) would
  // latch this one at its first record, and every contour after it (the soak: after one
  // real underrun, every motion on that board failed at once until a restart). TC 0 reads
  // and clears it first.
  if (const BoardResult clear = Simple(MakeScalarCommand(DmcOpcode::kTellCode, 0)); !clear.ok())
    return clear;
  const BoardResult r = Simple(MakeAxisCommand(DmcOpcode::kContourMode, axes));
  if (r.ok()) underrun_latched_ = false;
  return r;
}

BoardResult GalilTcpBoard::SetContourTime(int exponent) {
  return Simple(MakeScalarCommand(DmcOpcode::kDeltaTime, exponent));
}

BoardResult GalilTcpBoard::ContourData(const PerAxis<std::int32_t>& increments_counts) {
  return Simple(
      MakeValueCommand(DmcOpcode::kContourData, AxisSet::All(), ToDoubles(increments_counts)));
}

BoardResult GalilTcpBoard::ContourData(const PerAxis<std::int32_t>& increments_counts,
                                       int exponent) {
  if (exponent < 0 || exponent > kMaxContourExponent)
    return BoardResult::Rejected(TcCode::kNumberOutOfRange);
  DmcCommand cmd =
      MakeValueCommand(DmcOpcode::kContourData, AxisSet::All(), ToDoubles(increments_counts));
  cmd.has_exponent = true;
  cmd.exponent = static_cast<std::int8_t>(exponent);
  return Simple(cmd);
}

BoardResult GalilTcpBoard::EndContour() {
  DmcCommand cmd =
      MakeValueCommand(DmcOpcode::kContourData, AxisSet::Of(Axis::kA), PerAxis<double>{});
  cmd.has_exponent = true;
  cmd.exponent = 0;
  return Simple(cmd);  // "CD 0=0"
}

BoardResult GalilTcpBoard::ServoHere(AxisSet axes) {
  return Simple(MakeAxisCommand(DmcOpcode::kServoHere, axes));
}
BoardResult GalilTcpBoard::MotorOff(AxisSet axes) {
  return Simple(MakeAxisCommand(DmcOpcode::kMotorOff, axes));
}
BoardResult GalilTcpBoard::Stop(AxisSet axes) {
  return Simple(MakeAxisCommand(DmcOpcode::kStop, axes));
}

BoardResult GalilTcpBoard::Abort() {
  DmcCommand cmd;
  cmd.opcode = DmcOpcode::kAbort;
  return Simple(cmd);
}

BoardResult GalilTcpBoard::SetSampleTime(std::int32_t microseconds) {
  return Simple(MakeScalarCommand(DmcOpcode::kSampleTime, microseconds));
}

BoardResult GalilTcpBoard::GetSampleTime(std::int32_t& microseconds) {
  DmcCommand cmd;
  cmd.opcode = DmcOpcode::kSampleTime;
  cmd.scalar_query = true;
  double v = 0.0;
  const BoardResult r = QueryNumbers(cmd, std::span<double>(&v, 1), 1);
  if (!r.ok()) return r;
  if (!ToInt32(v, microseconds)) return BoardResult::Failed(BoardStatus::kProtocolError);
  return r;
}

BoardResult GalilTcpBoard::GetContourTime(int& exponent) {
  DmcCommand cmd;
  cmd.opcode = DmcOpcode::kDeltaTime;
  cmd.scalar_query = true;
  double v = 0.0;
  const BoardResult r = QueryNumbers(cmd, std::span<double>(&v, 1), 1);
  if (!r.ok()) return r;
  std::int32_t e = 0;
  if (!ToInt32(v, e)) return BoardResult::Failed(BoardStatus::kProtocolError);
  exponent = e;
  return r;
}

}  // namespace tactus::board
