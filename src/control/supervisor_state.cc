#include "tactus/control/supervisor_state.h"

namespace tactus::control {

const char* SupervisorStateName(SupervisorState s) {
  switch (s) {
    case SupervisorState::kDisabled:
      return "disabled";
    case SupervisorState::kIdle:
      return "idle";
    case SupervisorState::kMoving:
      return "moving";
    case SupervisorState::kHolding:
      return "holding";
    case SupervisorState::kStopping:
      return "stopping";
    case SupervisorState::kFault:
      return "fault";
    case SupervisorState::kAborted:
      return "aborted";
  }
  return "unknown";
}

}  // namespace tactus::control
