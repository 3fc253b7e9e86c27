#pragma once
/// @file
/// Commands to the daemon as the control thread sees them: plain data, already
/// checked for well-formedness by the comms layer (finite numbers, ranges,
/// sequence). Whether a command is legal *now* is the supervisor's decision.

#include <array>
#include <cstdint>

#include "tactus/control/trajectory.h"
#include "tactus/core/types.h"

namespace tactus::control {

enum class CommandKind : std::uint8_t {
  kNone = 0,
  kEnable = 1,    ///< servo on where the arms are
  kHome,          ///< move to the zero offsets in config (seed 3.7)
  kMove,          ///< point-to-point to joint targets
  kAcquire,       ///< approach the object and close under fuzzy control
  kTranslate,     ///< translate the grasped object
  kRotate,        ///< rotate the grasped object
  kRelease,       ///< open the fingers
  kHold,          ///< stop where we are, servos on
  kResume,        ///< continue after a hold
  kEStop,         ///< controlled stop, latch a fault
  kAbort,         ///< motors off, latch a fault
  kReset,         ///< clear a latched fault
  kSetParameter,  ///< change a runtime parameter
  kHeartbeat,     ///< keeps the motion lease alive
  kSwitchFace,    ///< one finger of the hand holding the cube goes over an edge to the next face
  kCalibrate,     ///< estimate the joint zero offsets by touching the ball on its stand
};
inline constexpr int kCommandKindCount = 17;

/// Name as used on the CLI and in the docs ("enable", "e-stop", ...).
const char* CommandKindName(CommandKind kind);
/// Inverse of CommandKindName; kNone for an unknown name.
CommandKind ParseCommandKind(const char* name);
/// True for the commands that start a motion (a client waits for it to end).
bool IsMotion(CommandKind kind);

enum class FingerModelCode : std::uint8_t { kPcwf = 0, kSf = 1, kCf = 2 };

struct RotateArgs {
  Vector3 axis_unit = Vector3::UnitZ();
  double angle_rad = 0.0;
  double max_step_rad = 0.0;
  int bracket_iterations = 0;
  double h_cutoff = 0.0;
  bool variable_h = false;
  FingerModelCode finger_model = FingerModelCode::kCf;
  bool closed_loop = true;
};

struct Command {
  CommandKind kind = CommandKind::kNone;
  std::int64_t client_id = 0;
  std::int64_t seq = 0;
  BenchJoints joints{};  ///< kMove
  std::uint8_t finger_mask = 0x0F;
  /// kTranslate: the displacement. kSwitchFace: the Lie-bracket motion of the
  /// finger's contact along the edge, on the first face before the switch and
  /// on the new face after it (seed Figs. 6.16-6.17), palm frame; zero for
  /// none. It must lie along the edge (the daemon refuses it otherwise).
  Vector3 displacement_m = Vector3::Zero();
  RotateArgs rotate;  ///< kRotate
  /// kSwitchFace: the face (1..6, planning/cube.h numbering) the finger in
  /// `finger_mask` (exactly one) goes to; adjacent to the face it is on.
  std::uint8_t to_face = 0;
  std::array<char, 32> name{};               ///< kSetParameter, NUL-terminated
  double value = 0.0;
  /// CLOCK_MONOTONIC time the comms thread decoded it [ns] (0: unknown); the
  /// control thread measures receipt-to-action latency from it.
  std::int64_t received_ns = 0;
};

/// Why a command was refused (on TACTUS_COMMAND_ACK as `code`).
enum class RejectCode : std::int16_t {
  kNone = 0,
  kMalformed = 1,  ///< wrong size or fingerprint: not decoded at all
  kUnknownKind = 2,
  kNotFinite = 3,       ///< NaN or Inf in a field the kind uses
  kOutOfRange = 4,      ///< a value outside its configured range
  kBadAxis = 5,         ///< rotation axis of zero length
  kDuplicate = 6,       ///< sequence number already seen from this client
  kOutOfOrder = 7,      ///< sequence number older than the last one
  kIllegalInState = 8,  ///< not allowed in the current supervisor state
  kLeaseHeld = 9,       ///< another client holds the motion lease
  kFaultLatched = 10,   ///< a fault needs an explicit reset first
  kBusy = 11,           ///< the command queue is full
  kBadClient = 12,      ///< client id 0
  kUnsupported = 13,    ///< not available in this build (see docs/interfaces.md)
  kUnknownParameter = 14,
};
const char* RejectCodeName(RejectCode code);

}  // namespace tactus::control
