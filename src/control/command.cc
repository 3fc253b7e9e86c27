#include "tactus/control/command.h"

#include <cstring>

namespace tactus::control {
namespace {

constexpr const char* kKindNames[kCommandKindCount] = {
    "none", "enable", "home",   "move",  "acquire", "translate",     "rotate",   "release",
    "hold", "resume", "e-stop", "abort", "reset",   "set-parameter", "heartbeat", "switch-face",
    "calibrate"};

}  // namespace

const char* CommandKindName(CommandKind kind) {
  const auto i = static_cast<int>(kind);
  return (i >= 0 && i < kCommandKindCount) ? kKindNames[i] : "unknown";
}

CommandKind ParseCommandKind(const char* name) {
  for (int i = 1; i < kCommandKindCount; ++i)
    if (std::strcmp(name, kKindNames[i]) == 0) return static_cast<CommandKind>(i);
  return CommandKind::kNone;
}

const char* RejectCodeName(RejectCode code) {
  switch (code) {
    case RejectCode::kNone:
      return "accepted";
    case RejectCode::kMalformed:
      return "malformed message";
    case RejectCode::kUnknownKind:
      return "unknown command kind";
    case RejectCode::kNotFinite:
      return "non-finite value";
    case RejectCode::kOutOfRange:
      return "value out of range";
    case RejectCode::kBadAxis:
      return "rotation axis has zero length";
    case RejectCode::kDuplicate:
      return "duplicate sequence number";
    case RejectCode::kOutOfOrder:
      return "out-of-order sequence number";
    case RejectCode::kIllegalInState:
      return "not allowed in the current state";
    case RejectCode::kLeaseHeld:
      return "another client holds the motion lease";
    case RejectCode::kFaultLatched:
      return "a fault is latched; send reset";
    case RejectCode::kBusy:
      return "command queue full";
    case RejectCode::kBadClient:
      return "bad or unknown client id";
    case RejectCode::kUnsupported:
      return "not available in this build";
    case RejectCode::kUnknownParameter:
      return "unknown parameter";
  }
  return "unknown";
}

bool IsMotion(CommandKind k) {
  return k == CommandKind::kHome || k == CommandKind::kMove || k == CommandKind::kAcquire ||
         k == CommandKind::kResume || k == CommandKind::kRotate || k == CommandKind::kTranslate ||
         k == CommandKind::kRelease || k == CommandKind::kSwitchFace ||
         k == CommandKind::kCalibrate;
}

}  // namespace tactus::control
