#pragma once
/// @file
/// Contour streamer: a bench joint trajectory [rad] as Galil contour segments of motor counts,
/// buffers kept between a low and a target depth, endings always smooth (seed C.7, 6.4.3). Start,
/// Tick, RequestStop are real-time safe. How and why: docs/board.md, "The layers above".

#include <array>
#include <cstdint>
#include <string>

#include "tactus/board/axis_map.h"
#include "tactus/board/motion_board.h"
#include "tactus/control/trajectory.h"
#include "tactus/kinematics/drive.h"

namespace tactus::control {

/// Streaming parameters and per-motor limits (config/tactusd.yaml, `streamer`).
struct StreamerConfig {
  int dt_exponent = 3;             ///< DT n: 2^n samples per segment (seed: 8, 256 ms)
  double sample_time_s = 1e-3;     ///< TM, the boards' servo period
  int buffer_low_segments = 3;     ///< refill when fewer are queued
  int buffer_target_segments = 6;  ///< refill up to this many
  /// Per joint motor (same for every arm) [counts/s] and [counts/s²].
  std::array<double, 6> max_velocity_counts_s{};
  std::array<double, 6> max_accel_counts_s2{};
  double stop_time_s = 0.25;  ///< a controlled stop must reach rest within this

  double segment_time_s() const { return sample_time_s * static_cast<double>(1 << dt_exponent); }
};

enum class StreamState : std::uint8_t {
  kIdle,       ///< nothing started
  kStreaming,  ///< following the trajectory
  kStopping,   ///< ramping to rest (end of a moving trajectory, or a stop request)
  kFinishing,  ///< end marker sent; waiting for the boards to leave contour mode
  kDone,       ///< finished at rest
  kFault,      ///< a board rejected a command or ran dry; see fault()
};

enum class StreamFault : std::uint8_t {
  kNone,
  kBoardRejected,  ///< a board call failed (link or command error)
  kUnderrun,       ///< a board's contour buffer ran dry (it halted in place)
  kLimitClamped,   ///< a segment exceeded a velocity limit and was clamped
};

class ContourStreamer {
 public:
  using Boards = std::array<board::MotionBoard*, board::kBoardCount>;
  using Records = std::array<board::DataRecord, board::kBoardCount>;

  ContourStreamer(const StreamerConfig& config, const board::AxisMap& map,
                  const std::array<kinematics::ArmDrive, kFingers>& drives);

  /// Replaces the drive trains (a new zero-offset calibration). Only while
  /// nothing streams and no plan is being validated (the daemon calls it on
  /// the control thread between a calibration reply and the next request).
  void SetDrives(const std::array<kinematics::ArmDrive, kFingers>& drives) { drives_ = drives; }

  /// Checks a trajectory against the limits before it is accepted: its
  /// segment time must be a DT (BenchTrajectory::segment_time_s), it must
  /// start at `start_counts` (within one count), end at rest, and keep every
  /// segment's velocity, acceleration and CD increment within bounds.
  /// Returns an empty string, or the reason naming time, arm and joint.
  /// Not real-time (builds a message).
  std::string Validate(const BenchTrajectory& trajectory,
                       const board::BenchCounts& start_counts) const;

  /// Enters contour mode on every board, preloads the first segments with the
  /// contour paused (DT −1), then starts all boards together. `trajectory`
  /// must outlive the stream. Real-time safe.
  StreamState Start(const BenchTrajectory* trajectory, const board::BenchCounts& start_counts,
                    const Boards& boards);

  /// One control period: refills the buffers from the latest data records.
  StreamState Tick(const Records& records);

  /// Controlled stop: stop following the trajectory, ramp to rest within
  /// stop_time_s, close the contour. Real-time safe; idempotent.
  void RequestStop();

  StreamState state() const { return state_; }
  StreamFault fault() const { return fault_; }
  /// The board (0-based) that refused a call or ran dry, −1 if none is to blame.
  int fault_board() const { return fault_board_; }
  /// Motor counts sent so far (the commanded contour position), [arm][joint].
  const std::array<std::array<std::int64_t, 6>, kFingers>& sent_counts() const { return sent_; }
  /// Trajectory time covered by the segments sent so far [s].
  double sent_time_s() const { return t_sent_; }
  /// The DT exponent for a trajectory: the configured one when its
  /// segment_time_s is 0, else n ∈ [1, 8] with 2ⁿ · sample_time_s equal to it
  /// (to 1e-9 relative), else −1. Real-time safe.
  int DtExponentFor(const BenchTrajectory& trajectory) const;
  /// Segment time of the stream in progress (or of the last one) [s].
  double segment_time_s() const { return segment_time_s_; }

 private:
  // Sends one segment of bench increments to every board.
  bool SendSegment(const std::array<std::array<std::int64_t, 6>, kFingers>& increments);
  void ComputeTrajectorySegment(std::array<std::array<std::int64_t, 6>, kFingers>* inc);
  bool ComputeStopSegment(std::array<std::array<std::int64_t, 6>, kFingers>* inc);
  void Fail(StreamFault f, int board = -1);

  StreamerConfig config_;
  const board::AxisMap& map_;
  std::array<kinematics::ArmDrive, kFingers> drives_;
  Boards boards_{};
  const BenchTrajectory* trajectory_ = nullptr;
  std::size_t cursor_ = 0;
  double t_sent_ = 0.0;
  int dt_exponent_ = 0;          // DT of the stream in progress
  double segment_time_s_ = 0.0;  // its segment time [s]
  std::array<std::array<std::int64_t, 6>, kFingers> sent_{};
  std::array<std::array<double, 6>, kFingers> velocity_{};       // of the last segment [counts/s]
  std::array<std::array<double, 6>, kFingers> stop_velocity_{};  // ramp state [counts/s]
  std::array<std::array<double, 6>, kFingers> stop_carry_{};     // fractional counts of the ramp
  StreamState state_ = StreamState::kIdle;
  StreamFault fault_ = StreamFault::kNone;
  int fault_board_ = -1;
};

}  // namespace tactus::control
