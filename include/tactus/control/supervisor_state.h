#pragma once
/// @file
/// The supervisor's states, its latched fault bits and its events
/// (docs/architecture.md "The supervisor: kernel and skills").

#include <array>
#include <cstdint>

namespace tactus::control {

enum class SupervisorState : std::uint8_t {
  kDisabled = 0,
  kIdle,
  kMoving,
  kHolding,
  kStopping,
  kFault,
  kAborted,
};
const char* SupervisorStateName(SupervisorState s);

/// Latched fault causes (bits).
enum FaultBit : std::uint32_t {
  kFaultEStop = 1u << 0,
  kFaultBoardLost = 1u << 1,
  kFaultStreamer = 1u << 2,
  kFaultPositionError = 1u << 3,
  kFaultAbort = 1u << 4,
  kFaultPlan = 1u << 5,
  kFaultOverrun = 1u << 6,
  kFaultForce = 1u << 7,
  kFaultAcquire = 1u << 8,  ///< nothing touched within the travel limit, or IK failed while closing
  kFaultDrop =
      1u << 9,  ///< the held object is no longer felt by two of the fingers expected to hold it
  kFaultEdge = 1u << 10,  ///< face switch: the pads did not feel the edge within the roll
  kFaultPad = 1u << 11,   ///< a pad reads implausible (wiring) or is stuck
};

/// A state change or notable event, for TACTUS_EVENT.
struct SupervisorEvent {
  double time_s = 0.0;
  SupervisorState from = SupervisorState::kDisabled;
  SupervisorState to = SupervisorState::kDisabled;
  std::array<char, 96> text{};
};

}  // namespace tactus::control
