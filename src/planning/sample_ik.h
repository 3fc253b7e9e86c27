#pragma once
// Internal to tactus::planning: the per-sample IK the plan builders share
// (manipulation.cc, face_switch.cc).

#include "tactus/kinematics/bench.h"
#include "tactus/planning/manipulation.h"

namespace tactus::planning::detail {

// IK of one sample's fingertip pose X_Sf, nearest q_prev within the bench's
// continuity guard; kUnreachable, kDiscontinuous (value: the joint jump) or
// kJointLimit when it fails. `fast`: the single-branch shortcut of
// ReconfigurationOptions (null: all eight branches).
PlanStatus SolveSample(const kinematics::BenchKinematics& bench, const Pose& X_Sf,
                       const JointVector& q_prev, JointVector* q, double* value,
                       const ReconfigurationOptions* fast = nullptr);

// Text for a SolveSample failure.
const char* SampleDetail(PlanStatus s);

}  // namespace tactus::planning::detail
