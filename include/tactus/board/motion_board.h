#pragma once
/// @file
/// `MotionBoard`: the one narrow interface to an 8-axis Galil-style board, in board units
/// (types.h). Control-thread safe: never throws or allocates; `GalilTcpBoard` blocks at most its
/// reply timeout. Semantics, contour mode, underrun: docs/board.md, "Interface semantics".

#include "tactus/board/types.h"

namespace tactus::board {

/// The board interface. Implementations: `FakeBoard` (in memory, scripted faults),
/// `GalilTcpBoard` (DMC ASCII over TCP) and `SimBoard` (sim layer). Semantics follow the Galil
/// DMC-40x0 command reference; each method names the command it stands for. For BG, SH, MO and
/// ST an empty axis set means all eight axes, as the bare DMC command does.
class MotionBoard {
 public:
  virtual ~MotionBoard() = default;

  /// Reads the data record (TP, TE, TT, TS, SC, AN, _CM, TIME, contour state).
  virtual BoardResult ReadRecord(DataRecord& out) = 0;

  /// Opens a dropped link again (a board over a network). The board's state after a
  /// drop is unknown: the caller stops its axes and reads them again. Blocks; not
  /// real-time safe. A board without a link has nothing to do.
  virtual BoardResult Reconnect() { return BoardResult::Ok(); }

  /// SP/AC/DC/KP/KI/KD/ER/OE/TL for the axes in `axes` (others unchanged).
  /// Out-of-range values reject the whole command with kNumberOutOfRange.
  virtual BoardResult SetParameter(AxisParameter p, AxisSet axes,
                                   const PerAxis<double>& values) = 0;
  /// Current values of one parameter for all axes (`KP ?` etc.).
  virtual BoardResult GetParameter(AxisParameter p, PerAxis<double>& out) = 0;

  /// PA: absolute targets for `axes`, taking effect at the next `Begin`.
  virtual BoardResult PositionAbsolute(AxisSet axes,
                                       const PerAxis<std::int32_t>& target_counts) = 0;
  /// PR: relative distances from the current target, taking effect at `Begin`.
  virtual BoardResult PositionRelative(AxisSet axes,
                                       const PerAxis<std::int32_t>& distance_counts) = 0;
  /// BG: starts the trapezoidal SP/AC/DC profiles of `axes`. Rejected for
  /// axes with the motor off (20), already moving (21) or contouring (18).
  virtual BoardResult Begin(AxisSet axes) = 0;

  /// CM: enters contour mode on `axes` (docs/board.md, "Interface semantics"): the buffer is
  /// empty (`_CM` = 511) and nothing moves until the first segment arrives.
  virtual BoardResult ContourMode(AxisSet axes) = 0;
  /// DT n, n ∈ [−1, 8]: 1..8 makes each later segment last 2^n samples; −1 pauses (a running
  /// contour freezes mid-segment; segments sent now are preloaded) and a later positive n
  /// resumes or starts; 0 is only valid as part of the end marker (a zero CD while DT is 0).
  virtual BoardResult SetContourTime(int exponent) = 0;
  /// CD: one segment of per-axis increments (non-contour axes must be 0), each reached
  /// linearly over the segment's 2^n samples, exactly at its last sample. The buffer holds 511
  /// segments; a full buffer rejects with `TcCode::kSegmentBufferFull` and keeps its content.
  virtual BoardResult ContourData(const PerAxis<std::int32_t>& increments_counts) = 0;
  /// CD …=m: one segment lasting 2^m samples; also sets DT to m.
  virtual BoardResult ContourData(const PerAxis<std::int32_t>& increments_counts, int exponent) = 0;
  /// CD 0=0: end of contour after the buffered segments; contour mode then ends with the axes
  /// at their last position. Without it, a drained buffer underruns (docs/board.md).
  virtual BoardResult EndContour() = 0;

  /// SH: servo on at the current position (also clears an OE trip).
  virtual BoardResult ServoHere(AxisSet axes) = 0;
  /// MO: motor off. Always accepted; a contouring axis ends the contour.
  virtual BoardResult MotorOff(AxisSet axes) = 0;
  /// ST: independent moves decelerate at DC; contour axes halt at once where
  /// they are and contour mode ends.
  virtual BoardResult Stop(AxisSet axes) = 0;
  /// AB: every axis halts at once, servo holding; contour mode ends.
  virtual BoardResult Abort() = 0;

  /// TM: servo sample time in µs.
  virtual BoardResult SetSampleTime(std::int32_t microseconds) = 0;
  virtual BoardResult GetSampleTime(std::int32_t& microseconds) = 0;
  /// Current DT exponent (−1..8), `_DT`.
  virtual BoardResult GetContourTime(int& exponent) = 0;

 protected:
  MotionBoard() = default;
  MotionBoard(const MotionBoard&) = default;
  MotionBoard& operator=(const MotionBoard&) = default;
};

}  // namespace tactus::board
