// The status's companions (status_channels.h): the object estimate, the skill, the ground truth.
#include "tactus/app/status_channels.h"

#include <cmath>
#include <limits>
#include <vector>

#include <tactus_lcm/object_estimate_t.hpp>
#include <tactus_lcm/sim_truth_t.hpp>
#include <tactus_lcm/skill_t.hpp>

#include "tactus/app/daemon.h"
#include "tactus/comms/wire.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/planning/grasp_geometry.h"

namespace tactus::app {
namespace {

using control::kFingers;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The object's outward normal toward F: radial, or on the cube's faces the
// face normal (±columns of R) nearest F − c.
Vector3 OutwardNormal(const HeldObject& held, const Vector3& c, const Matrix3& R,
                      const Vector3& F) {
  const Vector3 d = F - c;
  if (d.norm() < 1e-12) return Vector3::UnitX();
  if (held.kind != HeldObjectKind::kCubeOnFaces) return d.normalized();
  Vector3 best = R.col(0);
  double best_dot = -2.0;
  for (int i = 0; i < 3; ++i)
    for (const double sign : {1.0, -1.0}) {
      const Vector3 n = sign * R.col(i);
      const double dot = n.dot(d);
      if (dot > best_dot) {
        best_dot = dot;
        best = n;
      }
    }
  return best;
}

void Put(const Vector3& v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

}  // namespace

ObjectEstimate EstimateObject(const kinematics::BenchKinematics& bench, const HeldObject& held,
                              const StatusPod& pod) {
  ObjectEstimate e;
  e.holding = pod.holding;
  std::vector<Pose> hand;
  for (std::size_t f = 0; f < kFingers; ++f) {
    const JointVector q = Eigen::Map<const JointVector>(pod.joints[f]);
    const Pose X_PF = bench.X_PS[f] * kinematics::ForwardKinematics(
                                          bench.model, q, bench.X_fF(static_cast<int>(f)));
    e.fingertip[f] = X_PF.translation();
    e.in_contact[f] = pod.in_contact[f];
    if (((pod.hand_mask >> f) & 1u) != 0) hand.push_back(X_PF);
  }
  e.centre = Eigen::Map<const Vector3>(pod.object_centre_m);
  if (pod.holding && hand.size() >= 2) e.centre = planning::HandCentre(hand);
  const Eigen::Quaterniond turn(pod.object_turn_wxyz[0], pod.object_turn_wxyz[1],
                                pod.object_turn_wxyz[2], pod.object_turn_wxyz[3]);
  const Matrix3 R = held.HeldOrientation(turn.normalized().toRotationMatrix());
  e.orientation = Eigen::Quaterniond(R);
  for (std::size_t f = 0; f < kFingers; ++f) {
    if (!e.in_contact[f]) {
      e.point[f].setConstant(kNaN);
      e.normal[f].setConstant(kNaN);
      continue;
    }
    e.normal[f] = OutwardNormal(held, e.centre, R, e.fingertip[f]);
    e.point[f] = e.fingertip[f] - bench.tip_radius_m[f] * e.normal[f];
  }
  return e;
}

void Daemon::ObserveActivity(StatusPod* pod) const {
  const control::Supervisor& s = *supervisor_;
  const control::Supervisor::Activity a = s.activity();
  pod->skill = a.skill;
  pod->phase = a.of.phase;
  pod->progress = a.of.progress;
  pod->plan_progress = a.plan_progress;
  pod->rotation_steps = s.rotation_steps();
  pod->rotated_rad = s.rotated_rad();
  pod->regrasps = s.regrasps();
  pod->holding = s.holding_object();
  pod->hand_mask = s.hand();
  Put(s.expected_object_centre_P(), pod->object_centre_m);
  const Eigen::Quaterniond q(s.object_turn_since_acquire());
  pod->object_turn_wxyz[0] = q.w();
  pod->object_turn_wxyz[1] = q.x();
  pod->object_turn_wxyz[2] = q.y();
  pod->object_turn_wxyz[3] = q.z();
  const sim::SimBoards* sim = backend_.sim();
  pod->has_truth = sim != nullptr;
  if (sim == nullptr) return;
  const sim::GroundTruth& t = sim->bench().truth();
  SimTruthPod& out = pod->truth;
  Put(t.X_PO.translation(), out.position_m);
  const Eigen::Quaterniond r(t.X_PO.linear());
  out.orientation_wxyz[0] = r.w();
  out.orientation_wxyz[1] = r.x();
  out.orientation_wxyz[2] = r.y();
  out.orientation_wxyz[3] = r.z();
  Put(t.V_PO.head<3>(), out.velocity_m_s);
  Put(t.V_PO.tail<3>(), out.angular_velocity_rad_s);
  for (std::size_t f = 0; f < kFingers; ++f) {
    const sim::FingerContactTruth& ft = t.fingers[f];
    Put(ft.X_PF_ball.translation(), out.fingertip_m[f]);
    out.touching[f] = ft.touching_object;
    Put(ft.touching_object ? ft.p_contact_P : Vector3(Vector3::Constant(kNaN)),
        out.contact_point_m[f]);
    out.normal_force_n[f] = ft.normal_force_n;
  }
  out.support_contacts = t.support_contacts;
}

void Daemon::PublishStatusCompanions(const StatusPod& pod, std::int64_t utime) {
  tactus_lcm::skill_t k{};
  k.utime = utime;
  k.tick = pod.tick;
  k.sim_time = pod.time_s;
  k.state = static_cast<std::int8_t>(pod.state);
  comms::SetText(k.skill, pod.skill);
  comms::SetText(k.phase, pod.phase);
  k.progress = pod.progress;
  k.plan_progress = pod.plan_progress;
  k.steps = pod.rotation_steps;
  k.rotated = pod.rotated_rad;
  k.regrasps = pod.regrasps;
  node_->Publish(channels_.skill, k);

  const HeldObject& held = held_object();
  const ObjectEstimate e = EstimateObject(bench_, held, pod);
  tactus_lcm::object_estimate_t o{};
  o.utime = utime;
  o.tick = pod.tick;
  o.sim_time = pod.time_s;
  o.holding = e.holding;
  comms::SetText(o.object, HeldObjectKindName(held.kind));
  o.size = held.is_cube() ? held.cube_half_width_m : held.ball_radius_m;
  Put(e.centre, o.position);
  o.orientation[0] = e.orientation.w();
  o.orientation[1] = e.orientation.x();
  o.orientation[2] = e.orientation.y();
  o.orientation[3] = e.orientation.z();
  for (std::size_t f = 0; f < kFingers; ++f) {
    Put(e.fingertip[f], o.fingertip[f]);
    o.in_contact[f] = e.in_contact[f];
    Put(e.point[f], o.contact_point[f]);
    Put(e.normal[f], o.contact_normal[f]);
    o.force[f] = pod.max_force_n[f];
  }
  node_->Publish(channels_.object, o);

  if (!pod.has_truth) return;
  const SimTruthPod& t = pod.truth;
  tactus_lcm::sim_truth_t m{};
  m.utime = utime;
  m.tick = pod.tick;
  m.sim_time = pod.time_s;
  for (int i = 0; i < 3; ++i) {
    m.position[i] = t.position_m[i];
    m.velocity[i] = t.velocity_m_s[i];
    m.angular_velocity[i] = t.angular_velocity_rad_s[i];
  }
  for (int i = 0; i < 4; ++i) m.orientation[i] = t.orientation_wxyz[i];
  for (std::size_t f = 0; f < kFingers; ++f) {
    for (int i = 0; i < 3; ++i) {
      m.fingertip[f][i] = t.fingertip_m[f][i];
      m.contact_point[f][i] = t.contact_point_m[f][i];
    }
    m.touching[f] = t.touching[f];
    m.normal_force[f] = t.normal_force_n[f];
  }
  m.support_contacts = t.support_contacts;
  node_->Publish(channels_.sim_truth, m);
}

}  // namespace tactus::app
