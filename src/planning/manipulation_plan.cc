#include "tactus/planning/manipulation_plan.h"

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "plan_builder.h"
#include "tactus/core/enum_names.h"
#include "tactus/core/error.h"

namespace tactus::planning {

const char* PlanStatusName(PlanStatus status) {
  static constexpr std::array<const char*, 11> kNames{
      "ok",          "unreachable",   "discontinuous", "singular_rates", "steering_failed",
      "joint_limit", "near_singular", "joint_speed",   "arm_collision",  "object_collision",
      "fixture_collision"};
  static_assert(NamesEveryValueUpTo(PlanStatus::kFixtureCollision, kNames));
  const auto i = static_cast<std::size_t>(status);
  return i < kNames.size() ? kNames[i] : "unknown";
}

namespace detail {
namespace {

using contact::ObjectSurface;
using kinematics::BenchKinematics;

constexpr double kPi = std::numbers::pi;

}  // namespace

void ValidateGrasp(const BenchKinematics& bench, const Grasp& g) {
  if (g.contacts.empty() || g.contacts.size() > U(kinematics::kNumFingers))
    throw InvalidArgument("grasp: expected 1.." + std::to_string(kinematics::kNumFingers) +
                          " contacts, got " + std::to_string(g.contacts.size()));
  if (g.object.kind != ObjectSurface::Kind::kPlane && !(g.object.radius > 0.0))
    throw InvalidArgument("grasp: object (sphere or edge) radius must be > 0, got " +
                          std::to_string(g.object.radius));
  std::array<bool, kinematics::kNumFingers> used{};
  for (const GraspContact& c : g.contacts) {
    if (c.finger < 0 || c.finger >= kinematics::kNumFingers)
      throw InvalidArgument("grasp: finger index " + std::to_string(c.finger) + " outside [0, 3]");
    if (used[U(c.finger)])
      throw InvalidArgument("grasp: finger " + std::to_string(c.finger + 1) + " appears twice");
    used[U(c.finger)] = true;
    if (!c.x.allFinite())
      throw InvalidArgument("grasp: contact of finger " + std::to_string(c.finger + 1) +
                            " is not finite");
    if (std::abs(c.x[0]) >= kPi / 2 ||
        (g.object.kind != ObjectSurface::Kind::kPlane && std::abs(c.x[2]) >= kPi / 2))
      throw InvalidArgument("grasp: contact of finger " + std::to_string(c.finger + 1) +
                            " is outside the chart (|u| < pi/2)");
    const double r_f = TipRadius(bench, c.finger);
    if (!(g.squeeze_m >= 0.0) || !(g.squeeze_m < r_f))
      throw InvalidArgument("grasp: squeeze_m " + std::to_string(g.squeeze_m) +
                            " outside [0, r_f = " + std::to_string(r_f) + ")");
  }
}

void ValidateOptions(const ManipulationOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InvalidArgument(std::string(name) + " must be finite and > 0, got " +
                            std::to_string(v));
  };
  positive(o.sample_period_s, "sample_period_s");
  positive(o.object_angular_speed_rad_s, "object_angular_speed_rad_s");
  positive(o.object_linear_speed_m_s, "object_linear_speed_m_s");
  positive(o.rolling_speed_rad_s, "rolling_speed_rad_s");
  positive(o.checks.max_joint_speed_rad_s, "checks.max_joint_speed_rad_s");
  const ReconfigurationOptions& r = o.reconfiguration;
  if (r.sub_moves < 1)
    throw InvalidArgument("reconfiguration.sub_moves must be >= 1, got " +
                          std::to_string(r.sub_moves));
  if (!(r.finger_return >= 0.0 && r.finger_return <= 1.0))
    throw InvalidArgument("reconfiguration.finger_return must be in [0, 1], got " +
                          std::to_string(r.finger_return));
  if (!(r.speed_fraction > 0.0 && r.speed_fraction <= 1.0))
    throw InvalidArgument("reconfiguration.speed_fraction must be in (0, 1], got " +
                          std::to_string(r.speed_fraction));
  if (!(r.single_branch_min_sine >= 0.0 && r.single_branch_min_sine <= 1.0))
    throw InvalidArgument("reconfiguration.single_branch_min_sine must be in [0, 1], got " +
                          std::to_string(r.single_branch_min_sine));
  if (r.intermediate_passes < 0)
    throw InvalidArgument("reconfiguration.intermediate_passes must be >= 0, got " +
                          std::to_string(r.intermediate_passes));
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InvalidArgument(std::string("reconfiguration.") + name +
                            " must be finite and >= 0, got " + std::to_string(v));
  };
  non_negative(r.sample_period_s, "sample_period_s");
  non_negative(r.max_interpolation_error_m, "max_interpolation_error_m");
  non_negative(r.max_joint_accel_rad_s2, "max_joint_accel_rad_s2");
  if (r.max_samples < 1)
    throw InvalidArgument("reconfiguration.max_samples must be >= 1, got " +
                          std::to_string(r.max_samples));
}

bool StartFinger(const kinematics::BenchKinematics& bench, const Grasp& grasp,
                 const GraspContact& c, bool moving, ManipulationPlan* plan) {
  const std::optional<JointVector> q0 = GraspJoints(bench, grasp, c);
  if (!q0) {
    plan->build = {PlanStatus::kUnreachable,
                   0,
                   c.finger,
                   -1,
                   0.0,
                   "the grasp pose has no IK solution within limits"};
    return false;
  }
  FingerTrajectory tr;
  tr.finger = c.finger;
  tr.model = c.model;
  tr.moving = moving;
  tr.q.push_back(*q0);
  tr.contact.push_back(c.x);
  plan->fingers.push_back(std::move(tr));
  return true;
}

}  // namespace detail
}  // namespace tactus::planning
