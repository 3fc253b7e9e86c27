// The plan/streamer contract for slow plans: a 15° reconfiguration by
// rolling is planned at the seed's DT 8 (256 ms), carries that segment time,
// and passes the streamer's checks (increments, velocity, acceleration, rest
// at the end) with the limits of config/tactusd.yaml; the same roll sampled at
// the streamer's usual 8 ms without the planner's switch limit does not
// (the joints turn at every bracket switch within one 8 ms segment).
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "rig_util.h"
#include "tactus/config/yaml.h"
#include "tactus/control/contour_streamer.h"
#include "tactus/kinematics/bench.h"
#include "tactus/planning/manipulation.h"

namespace tactus::control {
namespace {

using testing::Source;

StreamerConfig ShippedStreamer() {
  const config::Field s = config::Field::LoadFile(Source("config/tactusd.yaml"))["streamer"];
  StreamerConfig c;
  c.dt_exponent = static_cast<int>(s["dt"].Integer());
  const auto v = s["max_velocity_counts_s"].Numbers<6>();
  const auto a = s["max_accel_counts_s2"].Numbers<6>();
  for (std::size_t j = 0; j < 6; ++j) {
    c.max_velocity_counts_s[j] = v[j];
    c.max_accel_counts_s2[j] = a[j];
  }
  return c;
}

BenchTrajectory FromPlan(const planning::ManipulationPlan& p, const BenchJoints& rest) {
  BenchTrajectory t;
  t.segment_time_s = p.sample_period_s;
  for (int k = 0; k < p.samples(); ++k) {
    BenchJoints q = rest;
    for (const planning::FingerTrajectory& f : p.fingers)
      q[static_cast<std::size_t>(f.finger)] = f.q[static_cast<std::size_t>(k)];
    t.time_s.push_back(k * p.sample_period_s);
    t.q.push_back(q);
  }
  return t;
}

TEST(ReconfigurationStreamTest, TheRollAlongTheBallStreamsAtDt8AndNotAtEightMilliseconds) {
  const auto bench = kinematics::LoadBenchKinematics(Source("config/testbed.yaml"));
  const board::AxisMap map = board::AxisMap::LoadFile(Source("config/boards.yaml"));
  const ContourStreamer streamer(ShippedStreamer(), map, bench.drive);
  planning::ManipulationOptions o =
      planning::LoadManipulationConfig(Source("config/manipulation.yaml"));
  const planning::Grasp g = planning::SeedBallGrasp(
      {0, 1, 2, 3}, o.ball_radius_m, o.ball_centre_P_m, o.squeeze_m,
      contact::FingerModel::kPointWithFriction);
  planning::ContactCoords target = g.contacts[0].x;
  target[3] += 15 * std::numbers::pi / 180;

  const planning::ManipulationPlan p = planning::PlanReconfiguration(bench, g, 0, target, o);
  ASSERT_TRUE(planning::CheckPlan(bench, g, p, o.checks).ok());
  const BenchTrajectory traj = FromPlan(p, testing::Zeros());
  EXPECT_EQ(streamer.DtExponentFor(traj), 8);
  const board::BenchCounts start = testing::CountsOf(bench.drive, traj.q.front());
  EXPECT_EQ(streamer.Validate(traj, start), "");

  // The previous sampling: 8 ms, no limit at the switches.
  o.reconfiguration.sample_period_s = 0.008;
  o.reconfiguration.max_joint_accel_rad_s2 = 0.0;
  o.reconfiguration.max_interpolation_error_m = 0.0;
  const planning::ManipulationPlan fine = planning::PlanReconfiguration(bench, g, 0, target, o);
  ASSERT_TRUE(planning::CheckPlan(bench, g, fine, o.checks).ok());
  const BenchTrajectory fine_traj = FromPlan(fine, testing::Zeros());
  EXPECT_EQ(streamer.DtExponentFor(fine_traj), 3);
  const std::string why = streamer.Validate(fine_traj, start);
  EXPECT_NE(why.find("acceleration"), std::string::npos) << why;
}

}  // namespace
}  // namespace tactus::control
