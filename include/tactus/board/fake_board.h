#pragma once
/// @file
/// `FakeBoard`: an in-memory `MotionBoard` with an ideal servo and scripted faults, for tests; time
/// moves only through `Step()` (deterministic). Real-time safe like every `MotionBoard`. The board
/// layer: docs/board.md.

#include <array>
#include <cstdint>

#include "tactus/board/motion_board.h"
#include "tactus/board/motion_generator.h"

namespace tactus::board {

/// An in-memory board with an ideal servo (the encoder follows the reference exactly) and
/// scripted faults, for tests of the layers above and behind `DmcInterpreter` tests; its command
/// side is the `MotionGenerator`. Time moves only through `Step()`, so tests are deterministic
/// (lockstep). Faults gate the interface, not the board: while "disconnected" the board keeps
/// running its buffered contour, exactly as a real board whose link went down, so a dry buffer
/// halts it.
class FakeBoard final : public MotionBoard {
 public:
  FakeBoard();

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

  /// Advances the servo by `samples` samples of TM each. Real-time safe.
  void Step(int samples = 1);

  // ---- scripted faults (test set-up; not part of MotionBoard) ----
  /// Every interface call returns kDisconnected until `RestoreLink()`.
  void DropLink() { link_ = Link::kDropped; }
  /// Every interface call returns kTimeout until `RestoreLink()`.
  void StallLink() { link_ = Link::kStalled; }
  void RestoreLink() {
    link_ = Link::kUp;
    fail_after_ = -1;
  }
  /// A dropped or stalled link comes back only after RestoreLink (kDisconnected before).
  BoardResult Reconnect() override {
    ++reconnects_;
    return link_ == Link::kUp ? BoardResult::Ok() : BoardResult::Failed(BoardStatus::kDisconnected);
  }
  int reconnects() const { return reconnects_; }
  /// After `calls` more successful calls, every call fails with `status`
  /// (kTimeout or kDisconnected) until `RestoreLink()`.
  void FailAfterCalls(int calls, BoardStatus status);
  /// A blocked joint: the encoder stops following the reference, so the
  /// position error grows until ER is exceeded (and OE trips if set).
  void BlockAxis(Axis axis, bool blocked);
  /// Adds a constant offset to one encoder (a slipping or faulty encoder).
  void InjectPositionError(Axis axis, std::int32_t counts);
  /// Drops every buffered contour segment: the running one finishes, then
  /// the buffer is dry.
  void DryBuffer();
  /// Sets analog input `channel` (0..7) to `volts` (quantised to 16 bits).
  void SetAnalogInput(int channel, double volts);

  // ---- introspection ----
  int queued_segments() const { return generator_.queued_segments(); }
  /// Interface calls made (successful or not).
  std::int64_t calls() const { return calls_; }
  /// Reference (commanded) position of an axis in counts, rounded.
  std::int64_t reference_counts(Axis axis) const;

 private:
  enum class Link : std::uint8_t { kUp, kDropped, kStalled };
  // The ideal servo's side of each axis; the command side (profiles,
  // contour buffer, flags, parameters) is the shared MotionGenerator.
  struct AxisState {
    std::int64_t position = 0;  // encoder counts
    bool blocked = false;
    std::int64_t encoder_offset = 0;
  };

  BoardResult Gate();
  PerAxis<std::int64_t> Positions() const;

  MotionGenerator generator_;
  PerAxis<AxisState> axes_{};
  std::array<std::int16_t, kAnalogCount> analog_{};
  std::uint32_t sample_counter_ = 0;

  // faults
  Link link_ = Link::kUp;
  int reconnects_ = 0;
  int fail_after_ = -1;
  BoardStatus fail_status_ = BoardStatus::kTimeout;
  std::int64_t calls_ = 0;
};

}  // namespace tactus::board
