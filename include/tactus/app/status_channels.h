#pragma once
/// @file
/// What tactusd publishes with every status besides it (docs/interfaces.md, "What the hand is
/// doing"): the controller's estimate of the object and the contacts (TACTUS_OBJECT), the
/// active skill (TACTUS_SKILL) and, on the simulator, the ground truth (TACTUS_SIM_TRUTH).
/// Comms thread: computed from the status snapshot, never in the control tick.

#include <array>

#include <Eigen/Geometry>

#include "tactus/app/held_object.h"
#include "tactus/core/types.h"
#include "tactus/kinematics/bench.h"

namespace tactus::app {

struct StatusPod;

/// The controller's own picture of the object and the fingertips (palm frame, SI).
struct ObjectEstimate {
  bool holding = false;
  /// While holding with two or more fingers: the centre the finger centres
  /// say (planning::HandCentre, as the planner measures it); otherwise the
  /// supervisor's expected centre (the acquisition's, moved by the lift and
  /// the translations).
  Vector3 centre = Vector3::Zero();
  /// The held orientation, dead-reckoned from the completed steps
  /// (HeldObject::HeldOrientation: on the cube's edges with the acquire's 45°).
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  std::array<Vector3, control::kFingers> fingertip{};  ///< tip-ball centres F, by FK
  std::array<bool, control::kFingers> in_contact{};    ///< the pads feel contact
  /// Where a touching tip meets the object: F − r_f·n, with n the object's
  /// outward normal there — radial on the ball (and the cube's rounded
  /// edges), the face normal nearest F − c on the cube's faces. NaN where the
  /// pads feel nothing: no contact point where the finger is not touching.
  std::array<Vector3, control::kFingers> point{};
  std::array<Vector3, control::kFingers> normal{};
};

/// The estimate from a status snapshot (its joints, contacts and the
/// supervisor's object fields).
ObjectEstimate EstimateObject(const kinematics::BenchKinematics& bench, const HeldObject& held,
                              const StatusPod& pod);

}  // namespace tactus::app
