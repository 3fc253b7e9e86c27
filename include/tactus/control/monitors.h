#pragma once
/// @file
/// Monitors the kernel (or a skill) asks once per tick: the motion lease, fingertip force and
/// position-error limits, a dropped object, the pads feeling a cube's edge, the pads' own health. Control thread; no
/// allocation, lock or throw. docs/architecture.md, "The supervisor: kernel and skills".

#include <array>
#include <cstdint>
#include <cstdlib>

#include "tactus/board/types.h"
#include "tactus/control/skill.h"
#include "tactus/control/trajectory.h"

namespace tactus::control {

/// The motion lease: a motion belongs to the client that started it, who
/// keeps it alive with commands or heartbeats (docs/interfaces.md).
class Lease {
 public:
  void Take(std::int64_t client, double now_s) {
    client_ = client;
    seen_s_ = now_s;
  }
  /// A command from `client` at `now_s`: the holder's keeps it alive.
  void Seen(std::int64_t client, double now_s) {
    if (client != 0 && client == client_) seen_s_ = now_s;
  }
  void Free() { client_ = 0; }
  /// Held by a client other than `client`.
  bool HeldByOther(std::int64_t client) const { return client_ != 0 && client_ != client; }
  /// Held, and silent for longer than `timeout_s`.
  bool Expired(double now_s, double timeout_s) const {
    return client_ != 0 && now_s - seen_s_ > timeout_s;
  }
  std::int64_t client() const { return client_; }

 private:
  std::int64_t client_ = 0;
  double seen_s_ = 0.0;
};

/// A fingertip force over `limit_n` [N] in any finger.
bool ForceOverLimit(const std::array<double, kFingers>& max_force_n, double limit_n);
/// The first finger (0-based) whose force is over `limit_n`, or −1.
int FirstFingerOverForce(const std::array<double, kFingers>& max_force_n, double limit_n);

/// An axis whose |position error| exceeds `limit_counts`, or whose board
/// flags its error limit.
/// The first axis over the limit (board and axis 0-based, −1 if none), for the fault's text.
struct AxisOverLimit {
  int board = -1;
  int axis = -1;
  std::int32_t error_counts = 0;
  explicit operator bool() const { return board >= 0; }
};
template <typename Records>
AxisOverLimit FirstPositionErrorOverLimit(const Records& records, std::int32_t limit_counts) {
  for (std::size_t b = 0; b < records.size(); ++b)
    for (std::size_t i = 0; i < records[b].axes.size(); ++i) {
      const board::AxisRecord& a = records[b].axes[i];
      if (std::abs(a.position_error_counts) > limit_counts || a.error_limit())
        return {static_cast<int>(b), static_cast<int>(i), a.position_error_counts};
    }
  return {};
}
template <typename Records>
bool PositionErrorOverLimit(const Records& records, std::int32_t limit_counts) {
  return static_cast<bool>(FirstPositionErrorOverLimit(records, limit_counts));
}

/// The drop check while an object is held: fewer than two of the fingers
/// expected to hold it (the hand less those on the move) feel it for
/// `confirm_s`. Armed when a grasp begins; disarmed while contacts may roll
/// off the pads (PCwF, SF) and re-armed once two fingers feel it again.
class DropMonitor {
 public:
  struct Verdict {
    bool dropped = false;
    int felt = 0;      ///< holding fingers that feel the object
    int expected = 0;  ///< holding fingers
  };
  /// One tick. `checking`: an object is held in a state that holds it.
  Verdict Observe(const std::array<bool, kFingers>& in_contact, bool checking,
                  const HeldGrasp& grasp, const DropWatch& watch, double confirm_s, double now_s);

 private:
  bool was_holding_ = false;
  bool armed_ = false;
  double too_few_since_s_ = -1.0;
};

/// The face switch's edge detection (seed 6.3.2): the rolling finger's pads
/// read "face" (top row loaded), then "edge" (top row unloaded, bottom row
/// loaded) for `confirm_s` in a row.
class EdgeDetector {
 public:
  void Reset();
  /// One tick for the finger's pads; true on the tick the edge is felt.
  bool Observe(bool at_edge, bool on_face, double confirm_s, double now_s);
  bool detected() const { return detected_; }
  /// Cleared without touching the arming (a new switch starts).
  void ClearDetection() { detected_ = false; }

 private:
  bool armed_ = false;  // the finger's top row was loaded in this roll
  double since_s_ = -1.0;
  bool detected_ = false;
};

/// What the daemon's read of a pad says of it this tick: the haptics layer's pad states
/// (haptics/sensor.h), as the kernel needs them.
enum class PadCondition : std::uint8_t {
  kUnloaded,
  kLoaded,
  kSaturated,    ///< at the calibration's saturation: its force is a lower bound
  kDead,         ///< configured dead
  kImplausible,  ///< not a force: below -fault_below_v, at the converter's rail, not finite
};
using BenchPadConditions = std::array<std::array<PadCondition, board::kPadsPerFinger>, kFingers>;

/// The pads' own health, per pad: an implausible reading for `fault_confirm_s` (wiring), a
/// loaded pad frozen while its finger moves (a stuck channel: a contact under a moving finger
/// changes within a few ticks, and the converter's noise more often), and the start of a
/// saturation episode. Saturated and dead pads are never called stuck (a saturated pad reads
/// its rail by design). docs/reliability.md, "Pads".
class PadMonitor {
 public:
  enum class Kind : std::uint8_t { kNone, kImplausible, kStuck };
  struct Verdict {
    Kind kind = Kind::kNone;
    int finger = -1;  ///< 0-based
    int pad = -1;     ///< 0-based
    double volts = 0.0;
    double for_s = 0.0;  ///< how long the condition held
    /// A saturation episode begins this tick (finger and pad 0-based, −1 none).
    int saturated_finger = -1;
    int saturated_pad = -1;
    double saturated_volts = 0.0;
    explicit operator bool() const { return kind != Kind::kNone; }
  };
  /// One tick. `watching`: the supervisor is enabled and not faulted; otherwise every
  /// track restarts. `joints`: the commanded joints (a finger is moved when they change).
  Verdict Observe(const BenchPadConditions& conditions, const board::BenchPadVolts& volts,
                  const BenchJoints& joints, bool watching, const PadHealthConfig& config,
                  double now_s);
  /// Some pad read implausible on the last tick: the cause of a pad fault has not cleared.
  bool any_implausible() const;

 private:
  struct Track {
    double implausible_since_s = -1.0;
    double volts = 0.0;                 // the reading when it last changed
    double unchanged_since_s = -1.0;    // −1: not loaded (not tracked)
    JointVector joints_at_change = JointVector::Zero();
  };
  std::array<std::array<Track, board::kPadsPerFinger>, kFingers> tracks_{};
  std::array<double, kFingers> last_saturated_s_{-1e9, -1e9, -1e9, -1e9};
  bool any_implausible_ = false;
};

}  // namespace tactus::control
