#include "tactus/app/planner_service.h"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "tactus/app/daemon_log.h"
#include "tactus/core/enum_names.h"

namespace tactus::app {
namespace {

using control::CommandKind;

// Every finger of the hand (finger 1 = bit 0).
constexpr std::uint8_t kWholeHand = (1u << control::kFingers) - 1;

}  // namespace

const char* PlanRefusalCodeName(PlanRefusalCode code) {
  static constexpr std::array<const char*, 12> kNames{"none",
                                                      "wrong_object",
                                                      "bad_request",
                                                      "planner_threw",
                                                      "check_failed",
                                                      "off_the_arm",
                                                      "too_few_samples",
                                                      "arm_clearance",
                                                      "streamer_limits",
                                                      "joint_move",
                                                      "calibration_fit",
                                                      "internal"};
  static_assert(NamesEveryValueUpTo(PlanRefusalCode::kInternal, kNames));
  return EnumName(code, kNames);
}

PlannerService::PlannerService(Parts parts)
    : context_(std::move(parts.context)),
      moves_(parts.moves),
      haptics_(std::move(parts.haptics)),
      face_switch_(parts.face_switch),
      calibration_(parts.calibration, context_.manip.ball_radius_m),
      cube_orientation_(parts.cube_orientation),
      source_(parts.cube_orientation.source) {}

PlanResult PlannerService::Plan(const control::PlanRequest& request,
                                const std::vector<kinematics::SphereTouch>& touches) {
  try {
    if (request.kind == CommandKind::kCalibrate)
      return calibration_.Estimate(*context_.bench, touches);
    // The cube's orientation by touch, where the hand holds it on its
    // faces: before a step, a roll, or the start of a face switch.
    const auto leg = static_cast<planning::FaceSwitchLeg>(request.face_leg);
    const bool step =
        request.kind == CommandKind::kRotate || request.kind == CommandKind::kTranslate;
    const bool switch_starts =
        request.kind == CommandKind::kSwitchFace &&
        (leg == planning::FaceSwitchLeg::kPlace || leg == planning::FaceSwitchLeg::kBracketBefore);
    if (step || switch_starts) MeasureCubeOrientation(request);
    if (step) return PlanObjectMotion(request);
    if (request.kind == CommandKind::kSwitchFace)
      return face_switch_.Plan(context_, request, R_PO_estimate_);
    std::string why;
    std::unique_ptr<control::BenchTrajectory> traj = moves_->Plan(request, &why);
    if (!traj) return PlanResult::Refused(PlanRefusalCode::kJointMove, why);
    return PlanResult::Planned(std::move(traj));
  } catch (const std::exception& e) {  // a refusal, never a dead planner thread
    return PlanResult::Refused(PlanRefusalCode::kInternal, std::string("planner: ") + e.what());
  } catch (...) {
    return PlanResult::Refused(PlanRefusalCode::kInternal, "planner: an unknown exception");
  }
}

control::PlanReply PlannerService::Serve(const control::PlanRequest& request,
                                         const std::vector<kinematics::SphereTouch>& touches) {
  PlanResult result = Plan(request, touches);
  const control::PlanReply reply{request.id, result.trajectory.get(), result.zero_offsets};
  if (!result.ok()) {
    if (request.kind == CommandKind::kCalibrate)
      kDaemonLog.Logf(log::Level::kNotice, "%s", result.refusal.message.c_str());
    else
      kDaemonLog.Logf(log::Level::kNotice, "plan %lld refused: %s",
                      static_cast<long long>(request.id), result.refusal.message.c_str());
    const std::lock_guard<std::mutex> lock(mutex_);
    ++refusals_;
    last_refusal_ = std::move(result.refusal);
  } else if (result.trajectory) {
    plan_ids_[result.trajectory.get()] = request.id;
    plans_[request.id] = std::move(result.trajectory);
  }
  return reply;
}

void PlannerService::Retire(const control::BenchTrajectory* done) {
  const auto it = plan_ids_.find(done);
  if (it == plan_ids_.end()) return;
  plans_.erase(it->second);
  plan_ids_.erase(it);
}

PlanResult PlannerService::PlanObjectMotion(const control::PlanRequest& r) {
  if (r.roll_mask != 0) return PlanRolls(r);
  if (r.kind == CommandKind::kRotate) {
    const double angle = LastStepByTouch(r);
    if (angle != r.rotate.angle_rad) {
      control::PlanRequest sized = r;
      sized.rotate.angle_rad = angle;
      PlanResult planned = PlanStep(sized);
      if (planned.ok()) {
        constexpr double kDeg = 180.0 / std::numbers::pi;
        kDaemonLog.Logf(log::Level::kInfo,
                        "the last step sized by touch: %.2f deg (asked %.2f deg of %.2f)",
                        angle * kDeg, r.rotate.angle_rad * kDeg, r.rotate_total_rad * kDeg);
        const std::lock_guard<std::mutex> lock(mutex_);
        cube_touch_.last_step_change_rad = angle - r.rotate.angle_rad;
        return planned;
      }
      // Out of reach as touch sized it: the step as asked.
      const std::lock_guard<std::mutex> lock(mutex_);
      cube_touch_.last_why = "the last step sized by touch (" +
                             std::to_string(angle * 180.0 / std::numbers::pi) +
                             " deg) was refused, " + planned.refusal.message + "; planned as asked";
    }
  }
  return PlanStep(r);
}

PlanResult PlannerService::PlanStep(const control::PlanRequest& r) {
  PlanResult result = PlanFixedPointMotion(context_, r, R_PO_estimate_);
  if (result.ok() && r.kind == CommandKind::kRotate)
    SetEstimate(Eigen::AngleAxisd(r.rotate.angle_rad, r.rotate.axis_unit).toRotationMatrix() *
                R_PO_estimate_);
  return result;
}

PlanResult PlannerService::PlanRolls(const control::PlanRequest& r) {
  if ((r.roll_mask & ~r.fingers) != 0)
    return PlanResult::Refused(PlanRefusalCode::kBadRequest,
                               "rolling reconfiguration: a rolling finger is not in the hand");
  switch (context_.held.roll_planner()) {
    case RollPlanner::kOnSphere:
      return PlanRollingOnSphere(context_, r, R_PO_estimate_);
    case RollPlanner::kOnCubeFaces:
    case RollPlanner::kOnCubeEdges:
      break;
  }
  return PlanRollingOnCube(context_, r, context_.held.HeldOrientation(R_PO_estimate_));
}

bool PlannerService::ByTouch() const {
  return context_.held.Orientation(source_.load(std::memory_order_relaxed)) ==
         OrientationSource::kTouch;
}

double PlannerService::LastStepByTouch(const control::PlanRequest& r) {
  const double step = r.rotate.angle_rad;
  if (!ByTouch()) return step;
  if (r.rotate_done_rad == 0.0) touch_at_command_start_ = touch_now_;  // the command's first step
  if (std::abs(r.rotate_done_rad + step - r.rotate_total_rad) > 1e-9) return step;  // not the last
  if (!touch_at_command_start_ || !touch_now_) return step;  // the pads could not tell
  // The turn since the command began as the pads measured it, now against
  // then, about the command's axis. Each finger is back where it was (at
  // home) or near it, so the error its joints' zero offsets put into its
  // fingertip's orientation cancels.
  const Eigen::AngleAxisd turned(*touch_now_ * touch_at_command_start_->transpose());
  const double done = turned.angle() * turned.axis().dot(r.rotate.axis_unit);
  const double left = r.rotate_total_rad - done;
  // Sized to what is left, in the same sense and within four times the step
  // asked for: beyond that the measurement, not the cube, is suspect. A step
  // out of the arms' reach is refused by the plan's checks and planned as
  // asked (PlanObjectMotion).
  if (!(left * step > 0.0) || std::abs(left) > 4.0 * std::abs(step)) {
    const std::lock_guard<std::mutex> lock(mutex_);
    cube_touch_.last_why = "the last step kept as asked: touch says " +
                           std::to_string(left * 180.0 / std::numbers::pi) + " deg are left";
    return step;
  }
  return left;
}

void PlannerService::MeasureCubeOrientation(const control::PlanRequest& r) {
  if (!ByTouch()) return;
  const planning::TouchedOrientation t =
      app::TouchCube(context_, haptics_, cube_orientation_, r, R_PO_estimate_);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    touch_now_.reset();
    if (!t.ok) {
      ++cube_touch_.unmeasured;
      cube_touch_.last_why = t.why;
      return;
    }
    touch_now_ = t.R_PO;
    ++cube_touch_.measured;
    cube_touch_.last_residual_rad = t.rms_residual_rad;
    // A correction within what the measurement itself may be off (the
    // fingertips' orientations carry their joints' zero offsets) leaves dead
    // reckoning be: it is exact for a cube nothing has turned unplanned.
    if (t.change_rad < cube_orientation_.min_correction_rad) return;
    ++cube_touch_.corrected;
    cube_touch_.largest_change_rad = std::max(cube_touch_.largest_change_rad, t.change_rad);
  }
  SetEstimate(t.R_PO);
}

void PlannerService::SetEstimate(const Matrix3& R_PO) {
  R_PO_estimate_ = R_PO;
  const std::lock_guard<std::mutex> lock(mutex_);
  R_PO_published_ = R_PO;
}

std::uint64_t PlannerService::refusals() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return refusals_;
}

PlanRefusal PlannerService::last_refusal() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_refusal_;
}

CubeOrientationReport PlannerService::cube_orientation() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  CubeOrientationReport report = cube_touch_;
  report.by_touch =
      source_.load(std::memory_order_relaxed) == planning::CubeOrientationOptions::Source::kTouch;
  report.R_PO = context_.held.HeldOrientation(R_PO_published_);  // as of the last plan
  return report;
}

planning::TouchedOrientation PlannerService::TouchCube(
    const control::BenchJoints& joints, const board::BenchPadVolts& pad_volts) const {
  control::PlanRequest r;
  r.from = joints;
  r.pad_volts = pad_volts;
  r.fingers = kWholeHand;
  Matrix3 R_prior;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    R_prior = R_PO_published_;
  }
  return app::TouchCube(context_, haptics_, cube_orientation_, r, R_prior);
}

void PlannerService::set_cube_orientation_source(planning::CubeOrientationOptions::Source source) {
  source_.store(source, std::memory_order_relaxed);
}

}  // namespace tactus::app
