#pragma once
/// @file
/// `AsyncBoard`: a `MotionBoard` whose calls return at once; an I/O thread owns the real (blocking)
/// board, runs the queued commands and reads records. Latches a fault when the board fails. A lost
/// link (timeout, drop, unparseable reply) is reconnected by the I/O thread with backoff; once it is
/// back the axes are stopped and read again, and the fault clears only with the next ServoHere (the
/// supervisor's reset or enable): motion resumes only by an explicit command. ServoHere also clears
/// a refused command's fault while the board answers. Why and the record
/// correction: docs/board.md, "The layers above: the streamer and `AsyncBoard`".

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "tactus/board/motion_board.h"
#include "tactus/core/spsc_queue.h"

namespace tactus::control {

class AsyncBoard final : public board::MotionBoard {
 public:
  /// `inner` is used only by the I/O thread once `Start` is called.
  explicit AsyncBoard(board::MotionBoard* inner);
  ~AsyncBoard() override;
  AsyncBoard(const AsyncBoard&) = delete;
  AsyncBoard& operator=(const AsyncBoard&) = delete;

  /// Reads one record synchronously (so the first ReadRecord has data), then
  /// starts the I/O thread. Set-up; returns the board's error if it fails.
  board::BoardResult Start();
  /// Stops the I/O thread after it has executed the queued commands.
  void Stop();
  /// Clears a latched fault (set-up, after the link is back).
  void Reset() { faulted_.store(false, std::memory_order_release); }
  bool faulted() const { return faulted_.load(std::memory_order_acquire); }
  /// The link: up; down (the I/O thread reconnects, backing off from 50 ms to 2 s); or
  /// back (reconnected, axes stopped and read; the fault stands until ServoHere).
  enum class Link : std::uint8_t { kUp, kDown, kBack };
  Link link() const { return static_cast<Link>(link_.load(std::memory_order_acquire)); }
  /// Why the link went down last (kOk: never).
  board::BoardStatus link_error() const {
    return static_cast<board::BoardStatus>(link_error_.load(std::memory_order_acquire));
  }
  std::uint64_t reconnects() const { return reconnects_.load(std::memory_order_acquire); }
  std::uint64_t commands_executed() const { return executed_.load(std::memory_order_acquire); }
  /// Reads that found the I/O thread mid-publish on every try and were
  /// served the previous record (one I/O period older) instead.
  std::uint64_t contended_reads() const { return contended_reads_; }

  // MotionBoard, called from the control thread: never block, never allocate.
  board::BoardResult ReadRecord(board::DataRecord& out) override;
  board::BoardResult SetParameter(board::AxisParameter p, board::AxisSet axes,
                                  const board::PerAxis<double>& values) override;
  board::BoardResult GetParameter(board::AxisParameter p, board::PerAxis<double>& out) override;
  board::BoardResult PositionAbsolute(board::AxisSet axes,
                                      const board::PerAxis<std::int32_t>& target) override;
  board::BoardResult PositionRelative(board::AxisSet axes,
                                      const board::PerAxis<std::int32_t>& distance) override;
  board::BoardResult Begin(board::AxisSet axes) override;
  board::BoardResult ContourMode(board::AxisSet axes) override;
  board::BoardResult SetContourTime(int exponent) override;
  board::BoardResult ContourData(const board::PerAxis<std::int32_t>& increments) override;
  board::BoardResult ContourData(const board::PerAxis<std::int32_t>& increments,
                                 int exponent) override;
  board::BoardResult EndContour() override;
  board::BoardResult ServoHere(board::AxisSet axes) override;
  board::BoardResult MotorOff(board::AxisSet axes) override;
  board::BoardResult Stop(board::AxisSet axes) override;
  board::BoardResult Abort() override;
  board::BoardResult SetSampleTime(std::int32_t microseconds) override;
  /// The Get* queries answer from values cached at Start (they would block).
  board::BoardResult GetSampleTime(std::int32_t& microseconds) override;
  board::BoardResult GetContourTime(int& exponent) override;

 private:
  enum class Op : std::uint8_t {
    kSetParameter,
    kPositionAbsolute,
    kPositionRelative,
    kBegin,
    kContourMode,
    kSetContourTime,
    kContourData,
    kContourDataExp,
    kEndContour,
    kServoHere,
    kMotorOff,
    kStop,
    kAbort,
    kSetSampleTime,
  };
  struct Request {
    Op op = Op::kBegin;
    board::AxisSet axes;
    board::AxisParameter parameter = board::AxisParameter::kSpeed;
    board::PerAxis<double> values{};
    board::PerAxis<std::int32_t> counts{};
    std::int32_t number = 0;
  };
  board::BoardResult Enqueue(const Request& r);
  board::BoardResult Queue(Op op, board::AxisSet axes = {},
                           const board::PerAxis<std::int32_t>* counts = nullptr, std::int32_t number = 0);
  board::BoardResult Execute(const Request& r);
  void Loop();
  void LinkLost(board::BoardStatus why);  // I/O thread
  void Discard(const Request& r);         // I/O thread, link down
  void CountDone(const Request& r);       // I/O thread: the streamer's progress counters
  void TryReconnect();                    // I/O thread

  // What the I/O thread read, with how many contour commands it had executed
  // before reading it.
  struct Observed {
    board::DataRecord record;
    std::uint64_t segments_done = 0, modes_done = 0, ends_done = 0;
  };
  Observed Counted() const;  // I/O thread: the counters so far, the record to be read

  board::MotionBoard* inner_;
  SpscQueue<Request, 1024> requests_;
  Snapshot<Observed> record_;
  friend struct AsyncBoardTestAccess;  // tests hold the record's write open
  // Control thread: the last record read (Start's first one to begin with),
  // for a read the writer contends.
  Observed last_{};
  std::uint64_t contended_reads_ = 0;
  // Control-thread counts of contour commands queued.
  std::uint64_t segments_queued_ = 0, modes_queued_ = 0, ends_queued_ = 0;
  // I/O-thread counts of contour commands executed.
  std::uint64_t segments_done_ = 0, modes_done_ = 0, ends_done_ = 0;
  std::atomic<bool> faulted_{false};
  std::atomic<std::uint8_t> link_{0};        // Link
  std::atomic<std::uint8_t> link_error_{0};  // board::BoardStatus
  std::atomic<std::uint64_t> reconnects_{0};
  // I/O thread: when to try again, and the backoff.
  std::chrono::steady_clock::time_point next_try_{};
  std::chrono::milliseconds backoff_{50};
  bool pending_abort_ = false;            // asked for while the link was down
  board::AxisSet pending_motor_off_{};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> executed_{0};
  std::int32_t sample_time_us_ = 0;
  int contour_time_ = 0;
  std::thread thread_;
};

}  // namespace tactus::control
