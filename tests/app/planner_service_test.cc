// The planner service on its own (no threads, no simulation): typed
// refusals with the messages the events quote, a planned step of the ball
// with its dead reckoning, and the plans it keeps until they are retired.
#include "tactus/app/planner_service.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "tactus/app/daemon_config.h"
#include "tactus/board/axis_map.h"
#include "tactus/control/contour_streamer.h"
#include "tactus/control/move_planner.h"
#include "tactus/core/units.h"
#include "tactus/kinematics/inverse_kinematics.h"

namespace tactus::app {
namespace {

using control::CommandKind;

std::string SourcePath(const std::string& rel) {
  return std::string(TACTUS_SOURCE_DIR) + "/" + rel;
}

// The shipped config's bench, streamer and move planner, and a planner
// service over them holding the object of `grasp`.
class PlannerServiceTest : public ::testing::Test {
 protected:
  void Hold(const std::string& grasp) {
    PlannerService::Parts parts;
    parts.context.bench = &bench_;
    parts.context.streamer = streamer_.get();
    parts.context.manip = planning::LoadManipulationConfig(config_.manipulation_file);
    parts.context.segment_time_s = config_.streamer.segment_time_s();
    double half_width = 0.0;
    parts.face_switch = planning::LoadFaceSwitchConfig(config_.manipulation_file, &half_width);
    const kinematics::FingertipTarget& target = bench_.Acquisition(grasp);
    const std::optional<AcquireObject> object = AcquireObjectFromName(target.object);
    ASSERT_TRUE(object.has_value()) << target.object;
    parts.context.held = ChooseHeldObject(*object, target.surface_distance_m,
                                          parts.context.manip.ball_radius_m, half_width);
    parts.moves = moves_.get();
    parts.haptics = haptics::LoadHapticsConfig(config_.haptics_file);
    parts.cube_orientation = planning::LoadCubeOrientationConfig(config_.manipulation_file);
    parts.calibration = config_.calibration;
    service_ = std::make_unique<PlannerService>(std::move(parts));
  }

  // A request of `kind` with every finger on the ball at its acquisition
  // pose, pressed 1 mm in; a rotation is `angle_deg` about the palm's z.
  control::PlanRequest BallRequest(CommandKind kind, double angle_deg = 0.0) const {
    constexpr double kSqueeze = 0.001;
    const kinematics::FingertipTarget& target = bench_.Acquisition("ball");
    // The fingertip's front f touches at station x = centre − r_o; the
    // target waits outside, closing along its x axis.
    const Vector3 centre_S = bench_.X_PS[0].inverse() * target.p_PoOo_P;
    Pose X_Sf = target.X_Sf;
    const double gap = (centre_S - X_Sf.translation()).dot(X_Sf.linear().col(0)) -
                       target.surface_distance_m;
    X_Sf.translation() += (gap + kSqueeze) * X_Sf.linear().col(0);
    JointVector q;
    EXPECT_TRUE(kinematics::NearestSolution(
        bench_.model, kinematics::SolveIk(bench_.model, X_Sf, bench_.ik), JointVector::Zero(), {},
        &q));
    control::PlanRequest r;
    r.id = 7;
    r.kind = kind;
    r.rotate.axis_unit = Vector3::UnitZ();
    r.rotate.angle_rad = units::DegreesToRadians(angle_deg);
    r.rotate.finger_model = control::FingerModelCode::kCf;
    for (std::size_t f = 0; f < control::kFingers; ++f) {
      r.from[f] = q;
      r.to[f] = q;
      const Vector6 counts = bench_.drive[f].CountsFromJoints(q);
      for (int j = 0; j < 6; ++j)
        r.start_counts[f][static_cast<std::size_t>(j)] =
            static_cast<std::int32_t>(std::lround(counts[j]));
    }
    return r;
  }

  DaemonConfig config_ = LoadDaemonConfig(SourcePath("config/tactusd.yaml"));
  kinematics::BenchKinematics bench_ = kinematics::LoadBenchKinematics(config_.bench_file);
  board::AxisMap map_ = board::AxisMap::LoadFile(config_.boards_file);
  std::unique_ptr<control::ContourStreamer> streamer_ =
      std::make_unique<control::ContourStreamer>(config_.streamer, map_, bench_.drive);
  std::unique_ptr<control::MovePlanner> moves_ = std::make_unique<control::MovePlanner>(
      config_.planner, *streamer_, config_.streamer, bench_.drive);
  std::unique_ptr<PlannerService> service_;
};

struct Refusal {
  const char* name;
  const char* grasp;
  CommandKind kind;
  std::uint8_t fingers, roll_mask;
  double angle_deg;  // kRotate steps, about the palm's z
  PlanRefusalCode code;
  const char* message;  // exactly, or its beginning when `prefix`
  bool prefix;
};

TEST_F(PlannerServiceTest, RefusesWhatTheHeldObjectCannotDoWithACodeAndTheEventText) {
  const Refusal cases[] = {
      {"switch_the_ball", "ball", CommandKind::kSwitchFace, 0x0F, 0, 0.0,
       PlanRefusalCode::kWrongObject, "face switch: the held object is not the cube", false},
      {"switch_on_edges", "cube_edge", CommandKind::kSwitchFace, 0x0F, 0, 0.0,
       PlanRefusalCode::kWrongObject, "face switch: the cube is held on its edges, not its faces",
       false},
      {"roll_outside_hand", "ball", CommandKind::kRotate, 0x07, 0x08, 5.0,
       PlanRefusalCode::kBadRequest,
       "rolling reconfiguration: a rolling finger is not in the hand", false},
      {"roll_outside_cube_hand", "cube", CommandKind::kRotate, 0x0E, 0x03, 5.0,
       PlanRefusalCode::kBadRequest,
       "rolling reconfiguration: a rolling finger is not in the hand", false},
      {"calibrate_untouched", "ball", CommandKind::kCalibrate, 0x0F, 0, 0.0,
       PlanRefusalCode::kCalibrationFit, "calibration: zero-offset calibration: no touches", false},
      // The arms are nowhere near the counts the request says they are at.
      {"move_off_the_counts", "ball", CommandKind::kHome, 0x0F, 0, 0.0,
       PlanRefusalCode::kJointMove, "trajectory starts away from the arms", true},
      {"step_off_the_counts", "ball", CommandKind::kRotate, 0x0F, 0, 5.0,
       PlanRefusalCode::kStreamerLimits, "trajectory starts away from the arms", true},
      // The check's text, then where (NamesWhereAStepWasRefused).
      {"step_too_far", "ball", CommandKind::kRotate, 0x0F, 0, 120.0, PlanRefusalCode::kCheckFailed,
       "near_singular: elbow sine ", true},
  };
  for (const Refusal& c : cases) {
    SCOPED_TRACE(c.name);
    Hold(c.grasp);
    control::PlanRequest r = BallRequest(c.kind, c.angle_deg);
    r.fingers = c.fingers;
    r.roll_mask = c.roll_mask;
    if (std::string(c.name).ends_with("off_the_counts")) r.start_counts[1][2] += 5000;
    const PlanResult result = service_->Plan(r);
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.trajectory, nullptr);
    EXPECT_EQ(result.zero_offsets, nullptr);
    EXPECT_EQ(result.refusal.code, c.code) << PlanRefusalCodeName(result.refusal.code);
    if (c.prefix)
      EXPECT_EQ(result.refusal.message.rfind(c.message, 0), 0u) << result.refusal.message;
    else
      EXPECT_EQ(result.refusal.message, c.message);
    EXPECT_EQ(service_->refusals(), 0u);  // Plan only answers; Serve counts
  }
}

TEST_F(PlannerServiceTest, NamesWhereAStepWasRefused) {
  Hold("ball");
  const std::string message =
      service_->Plan(BallRequest(CommandKind::kRotate, 120.0)).refusal.message;
  // "... (finger 1, at 61.0 deg of 120.0 deg)": the finger, and how far into the motion.
  EXPECT_NE(message.find(" (finger "), std::string::npos) << message;
  EXPECT_TRUE(message.ends_with(" deg of 120.0 deg)")) << message;
}

TEST_F(PlannerServiceTest, ServeCountsARefusalAndRepliesWithNoPlan) {
  Hold("ball");
  const control::PlanRequest r = BallRequest(CommandKind::kSwitchFace);
  const control::PlanReply reply = service_->Serve(r);
  EXPECT_EQ(reply.id, r.id);
  EXPECT_EQ(reply.trajectory, nullptr);
  EXPECT_EQ(reply.zero_offsets, nullptr);
  EXPECT_EQ(service_->refusals(), 1u);
  EXPECT_EQ(service_->last_refusal().code, PlanRefusalCode::kWrongObject);
  EXPECT_EQ(service_->last_refusal().message, "face switch: the held object is not the cube");
  EXPECT_EQ(service_->plans_kept(), 0u);
}

// What a planner throws is a refusal with its reason, never a dead planner thread: a face
// switch to a face the cube does not have throws InvalidArgument inside the planning layer
// (planning/face_switch.cc); the service refuses it as kPlannerThrew with the exception's text
// and serves the next request.
TEST_F(PlannerServiceTest, AThrowInsideAPlannerIsARefusalAndTheNextRequestIsServed) {
  Hold("cube");
  control::PlanRequest bad = BallRequest(CommandKind::kSwitchFace);
  bad.face_leg = static_cast<std::uint8_t>(planning::FaceSwitchLeg::kPlace);
  bad.face_finger = 0;
  bad.to_face = 9;
  const control::PlanReply reply = service_->Serve(bad);
  EXPECT_EQ(reply.trajectory, nullptr);
  EXPECT_EQ(service_->last_refusal().code, PlanRefusalCode::kPlannerThrew)
      << PlanRefusalCodeName(service_->last_refusal().code);
  EXPECT_EQ(service_->last_refusal().message, "face switch: faces 1 and 9 do not share an edge");
  EXPECT_NE(service_->Serve(BallRequest(CommandKind::kHome)).trajectory, nullptr)
      << service_->last_refusal().message;
  EXPECT_EQ(service_->refusals(), 1u);
}

TEST_F(PlannerServiceTest, PlansABallStepFromTheArmsAndDeadReckonsIt) {
  Hold("ball");
  const control::PlanRequest r = BallRequest(CommandKind::kRotate, 5.0);
  const PlanResult result = service_->Plan(r);
  ASSERT_TRUE(result.ok()) << PlanRefusalCodeName(result.refusal.code) << ": "
                           << result.refusal.message;
  ASSERT_NE(result.trajectory, nullptr);
  const control::BenchTrajectory& traj = *result.trajectory;
  ASSERT_GE(traj.q.size(), 2u);
  for (std::size_t f = 0; f < control::kFingers; ++f)
    EXPECT_EQ(traj.q.front()[f], r.from[f]) << "finger " << f + 1;  // starts where the arms are
  const Matrix3 expected = Eigen::AngleAxisd(r.rotate.angle_rad, Vector3::UnitZ()).matrix();
  EXPECT_TRUE(service_->cube_orientation().R_PO.isApprox(expected, 1e-15));
}

TEST_F(PlannerServiceTest, KeepsAServedPlanUntilItIsRetired) {
  Hold("ball");
  control::PlanRequest r = BallRequest(CommandKind::kMove);
  r.to[0][1] += units::DegreesToRadians(2.0);
  const control::PlanReply reply = service_->Serve(r);
  ASSERT_NE(reply.trajectory, nullptr) << service_->last_refusal().message;
  EXPECT_EQ(service_->plans_kept(), 1u);
  service_->Retire(nullptr);  // not one of its plans: nothing happens
  EXPECT_EQ(service_->plans_kept(), 1u);
  service_->Retire(reply.trajectory);
  EXPECT_EQ(service_->plans_kept(), 0u);
  EXPECT_EQ(service_->refusals(), 0u);
}

}  // namespace
}  // namespace tactus::app
