#pragma once
/// @file
/// The release checks of a manipulation plan (seed 5.7): joint limits, singularity margins, joint
/// speed, clearance between the arms' capsules and between arms and object. Planner thread. Part of
/// `tactus/planning/manipulation.h`; docs/manipulation.md, "Checks before release".

#include "tactus/kinematics/bench.h"
#include "tactus/planning/grasp_geometry.h"
#include "tactus/planning/manipulation_config.h"
#include "tactus/planning/manipulation_plan.h"

namespace tactus::planning {

/// The release checks, sample-major (the earliest failing sample is
/// reported): build status, joint limits, singularity margin, joint speed,
/// arm–arm clearance, arm–object clearance.
PlanCheck CheckPlan(const kinematics::BenchKinematics& bench, const Grasp& grasp,
                    const ManipulationPlan& plan, const PlanCheckOptions& options);

/// How well a fixed-point plan keeps its contacts, measured through FK: the
/// largest move of a moving finger's centre in the object frame from its
/// first sample, and the largest error of its depth against the grasp's
/// squeeze [m]. Zero for other plans (a reconfiguration reports
/// final_contact_error instead).
struct HeldContactError {
  double centre_m = 0.0;
  double depth_m = 0.0;
};
HeldContactError MeasureHeldContacts(const kinematics::BenchKinematics& bench, const Grasp& grasp,
                                     const ManipulationPlan& plan);

/// Smallest distance between the capsules of two arms at joints q_a, q_b
/// (surfaces; negative = overlap) [m]. Exposed for tests.
double ArmClearance(const kinematics::BenchKinematics& bench, const ArmGeometry& geometry,
                    int finger_a, const JointVector& q_a, int finger_b, const JointVector& q_b);

}  // namespace tactus::planning
