#include "tactus/control/monitors.h"

namespace tactus::control {

bool ForceOverLimit(const std::array<double, kFingers>& max_force_n, double limit_n) {
  return FirstFingerOverForce(max_force_n, limit_n) >= 0;
}

int FirstFingerOverForce(const std::array<double, kFingers>& max_force_n, double limit_n) {
  for (std::size_t f = 0; f < max_force_n.size(); ++f)
    if (max_force_n[f] > limit_n) return static_cast<int>(f);
  return -1;
}

DropMonitor::Verdict DropMonitor::Observe(const std::array<bool, kFingers>& in_contact,
                                          bool checking, const HeldGrasp& grasp,
                                          const DropWatch& watch, double confirm_s,
                                          double now_s) {
  if (grasp.holding && !was_holding_) armed_ = true;  // a grasp begins: watch it at once
  was_holding_ = grasp.holding;
  if (!checking) {
    too_few_since_s_ = -1.0;
    return {};
  }
  if (watch.pads_may_lose) armed_ = false;
  if (!armed_) {
    int felt = 0;
    for (std::size_t f = 0; f < kFingers; ++f) felt += grasp.in_hand(f) && in_contact[f];
    armed_ = !watch.pads_may_lose && felt >= 2;
    too_few_since_s_ = -1.0;
    return {};
  }
  Verdict v;
  for (std::size_t f = 0; f < kFingers; ++f) {
    if (!grasp.in_hand(f) || ((watch.moving >> f) & 1u)) continue;
    ++v.expected;
    v.felt += in_contact[f] ? 1 : 0;
  }
  if (v.felt >= 2 || v.expected < 2) {  // fewer than two hold still: the pads cannot tell
    too_few_since_s_ = -1.0;
    return v;
  }
  if (too_few_since_s_ < 0.0) too_few_since_s_ = now_s;
  if (now_s - too_few_since_s_ < confirm_s) return v;
  too_few_since_s_ = -1.0;
  v.dropped = true;
  return v;
}

PadMonitor::Verdict PadMonitor::Observe(const BenchPadConditions& conditions,
                                        const board::BenchPadVolts& volts,
                                        const BenchJoints& joints, bool watching,
                                        const PadHealthConfig& config, double now_s) {
  Verdict v;
  auto flag = [&v](Kind kind, std::size_t f, std::size_t p, double u, double for_s) {
    v.kind = kind;
    v.finger = static_cast<int>(f);
    v.pad = static_cast<int>(p);
    v.volts = u;
    v.for_s = for_s;
  };
  any_implausible_ = false;
  for (std::size_t f = 0; f < kFingers; ++f) {
    bool saturated = false;
    for (std::size_t p = 0; p < board::kPadsPerFinger; ++p) {
      Track& t = tracks_[f][p];
      const PadCondition c = conditions[f][p];
      const double u = volts[f][p];
      any_implausible_ = any_implausible_ || c == PadCondition::kImplausible;
      if (!watching) {
        t = Track{};
        continue;
      }
      if (c != PadCondition::kImplausible) {
        t.implausible_since_s = -1.0;
      } else {
        if (t.implausible_since_s < 0.0) t.implausible_since_s = now_s;
        if (!v && now_s - t.implausible_since_s >= config.fault_confirm_s)
          flag(Kind::kImplausible, f, p, u, now_s - t.implausible_since_s);
      }
      if (c == PadCondition::kSaturated && !saturated) {
        saturated = true;
        if (now_s - last_saturated_s_[f] > config.saturation_quiet_s && v.saturated_finger < 0) {
          v.saturated_finger = static_cast<int>(f);
          v.saturated_pad = static_cast<int>(p);
          v.saturated_volts = u;
        }
      }
      if (c != PadCondition::kLoaded || config.stuck_after_s <= 0.0) {
        t.unchanged_since_s = -1.0;
        continue;
      }
      if (t.unchanged_since_s < 0.0 || u != t.volts) {  // loaded now, or its reading moved
        t.volts = u;
        t.unchanged_since_s = now_s;
        t.joints_at_change = joints[f];
        continue;
      }
      const double moved_rad = (joints[f] - t.joints_at_change).cwiseAbs().maxCoeff();
      if (!v && now_s - t.unchanged_since_s >= config.stuck_after_s &&
          moved_rad >= config.stuck_motion_rad)
        flag(Kind::kStuck, f, p, u, now_s - t.unchanged_since_s);
    }
    if (saturated) last_saturated_s_[f] = now_s;
  }
  return v;
}

bool PadMonitor::any_implausible() const { return any_implausible_; }

void EdgeDetector::Reset() {
  armed_ = false;
  since_s_ = -1.0;
  detected_ = false;
}

bool EdgeDetector::Observe(bool at_edge, bool on_face, double confirm_s, double now_s) {
  if (detected_) return false;
  if (on_face) {  // the top row carries load: not at the edge yet
    armed_ = true;
    since_s_ = -1.0;
    return false;
  }
  if (!armed_ || !at_edge) {
    since_s_ = -1.0;
    return false;
  }
  if (since_s_ < 0.0) since_s_ = now_s;
  if (now_s - since_s_ < confirm_s) return false;
  detected_ = true;
  return true;
}

}  // namespace tactus::control
