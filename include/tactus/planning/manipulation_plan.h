#pragma once
/// @file
/// A manipulation plan as plain data: per finger the joints and expected contact of every sample,
/// the object's pose, and the named outcome of building or checking it. Part of
/// `tactus/planning/manipulation.h`; docs/manipulation.md, "Plan format".

#include <cstdint>
#include <string>
#include <vector>

#include "tactus/core/types.h"
#include "tactus/planning/grasp_geometry.h"
#include "tactus/planning/steering.h"

namespace tactus::planning {

/// Named outcome of building or checking a plan.
enum class PlanStatus : std::uint8_t {
  kOk,
  kUnreachable,      ///< no IK solution for the sample's pose
  kDiscontinuous,    ///< the nearest IK solution needs a joint move over the continuity guard (a
                     ///< "flip", 6.4.4)
  kSingularRates,    ///< FixedContactRates lost rank (fixed-point PCwF/SF)
  kSteeringFailed,   ///< SUPCI did not reach the target within tolerance, or left the chart
  kJointLimit,       ///< a joint outside its limits (value: the joint index, 0-based)
  kNearSingular,     ///< a branch indicator below its margin (value: the sine)
  kJointSpeed,       ///< |Δq|/Δt over the limit (value: rad/s)
  kArmCollision,     ///< two arms closer than the clearance (value: distance, m)
  kObjectCollision,  ///< an arm link (not the fingertip) inside the object's clearance (value:
                     ///< distance, m)
  kFixtureCollision,  ///< an arm link inside the clearance of the bench's furniture or the
                      ///< platform, or a tip ball in them (value: distance, m)
};
const char* PlanStatusName(PlanStatus status);

/// Where and why a plan failed; `status == kOk` when it did not.
struct PlanCheck {
  PlanStatus status = PlanStatus::kOk;
  int sample = -1;  ///< failing sample index
  int finger = -1;  ///< bench finger index (0-based) of the failing finger
  int other = -1;   ///< the other finger of an arm collision, else −1
  double value = 0.0;
  std::string detail;  ///< human-readable, e.g. "elbow sine 0.031 < 0.05"
  bool ok() const { return status == PlanStatus::kOk; }
};

/// One finger's part of a plan: q[k] and contact[k] at t = k·Δt.
struct FingerTrajectory {
  int finger = 0;  ///< bench finger index, 0-based
  contact::FingerModel model = contact::FingerModel::kPointWithFriction;
  bool moving = true;                  ///< false: holds q[0] for the whole plan
  std::vector<JointVector> q;          ///< commanded joints per sample [rad]
  std::vector<ContactCoords> contact;  ///< expected contact coordinates per sample
  /// Cube plans only (PlanFaceSwitchLeg): the face (1..6, cube.h) `contact[k]`
  /// is on, in that face's chart; empty otherwise.
  std::vector<int> face;
};

enum class PlanKind : std::uint8_t { kFixedPoint, kReconfiguration, kFaceSwitch };

/// A manipulation plan. Sample k is at t = k · sample_period_s; sample 0 is
/// the starting configuration. When building stopped early (`build` not ok)
/// the trajectories end at the last good sample.
struct ManipulationPlan {
  PlanKind kind = PlanKind::kFixedPoint;
  double sample_period_s = 1e-3;
  std::vector<Pose> X_PO;                 ///< expected object pose per sample
  std::vector<FingerTrajectory> fingers;  ///< one per grasp contact, grasp order
  PlanCheck build;                        ///< outcome of building
  // Reconfiguration only:
  int moving_contact = -1;  ///< index into fingers of the rolling finger
  ContactCoords target = ContactCoords::Zero();
  std::vector<Segment> segments;  ///< SUPCI segments at unit speed (all passes)
  int steering_iterations = 0;
  /// SUPCI's own error (state norm) where it stopped: after its last pass, or
  /// before the pass whose execution failed (a reconfiguration executes each
  /// pass as it is planned).
  double steering_error = 0.0;
  /// max_i |x_i − target_i| of the contact measured from the last sample's
  /// joints through FK (rad; u_o, v_o in m on a plane).
  double final_contact_error = 0.0;
  /// Largest midpoint distance between the straight line in joint space and
  /// the rolled path over all samples [m] (measured when
  /// reconfiguration.max_interpolation_error_m > 0, else 0).
  double interpolation_error_m = 0.0;
  /// Reconfiguration: samples the sampler solved (IK and roll), accepted or
  /// not; above samples() − 1 by the attempts a cap or the continuity guard
  /// shrank (a planning-cost diagnostic).
  int sample_attempts = 0;

  int samples() const { return fingers.empty() ? 0 : static_cast<int>(fingers.front().q.size()); }
  double duration_s() const { return samples() > 0 ? (samples() - 1) * sample_period_s : 0.0; }
};

}  // namespace tactus::planning
