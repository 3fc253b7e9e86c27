#include "tactus/control/contour_streamer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tactus::control {
namespace {

using Increments = std::array<std::array<std::int64_t, 6>, kFingers>;

constexpr double kRestCountsPerSegment = 0.5;  // below this a segment is "at rest"

}  // namespace

ContourStreamer::ContourStreamer(const StreamerConfig& config, const board::AxisMap& map,
                                 const std::array<kinematics::ArmDrive, kFingers>& drives)
    : config_(config), map_(map), drives_(drives) {}

int ContourStreamer::DtExponentFor(const BenchTrajectory& traj) const {
  if (traj.segment_time_s == 0.0) return config_.dt_exponent;
  for (int n = 1; n <= 8; ++n) {
    const double T = config_.sample_time_s * static_cast<double>(1 << n);
    if (std::abs(traj.segment_time_s - T) <= 1e-9 * T) return n;
  }
  return -1;
}

std::string ContourStreamer::Validate(const BenchTrajectory& traj,
                                      const board::BenchCounts& start_counts) const {
  std::ostringstream why;
  const int dt = DtExponentFor(traj);
  if (dt < 0) {
    why << "trajectory planned for segments of " << traj.segment_time_s
        << " s: not 2^n servo samples of " << config_.sample_time_s << " s for n in 1..8";
    return why.str();
  }
  if (traj.time_s.size() < 2 || traj.q.size() != traj.time_s.size()) {
    why << "trajectory needs at least 2 samples with matching times (got " << traj.time_s.size()
        << " times, " << traj.q.size() << " samples)";
    return why.str();
  }
  for (std::size_t i = 1; i < traj.time_s.size(); ++i) {
    if (!(traj.time_s[i] > traj.time_s[i - 1])) {
      why << "trajectory times must increase; sample " << i << " at " << traj.time_s[i] << " s";
      return why.str();
    }
  }
  const double T = config_.sample_time_s * static_cast<double>(1 << dt);
  std::size_t cursor = 0;
  BenchJoints q;
  std::array<Vector6, kFingers> prev, prev_v;  // Eigen does not zero on {}
  for (auto& v : prev_v) v.setZero();
  traj.Sample(0.0, &cursor, &q);
  for (int f = 0; f < kFingers; ++f) {
    const auto k = static_cast<std::size_t>(f);
    prev[k] = drives_[k].CountsFromJoints(q[k]);
    for (int j = 0; j < 6; ++j) {
      if (!std::isfinite(prev[k][j]) ||
          std::abs(prev[k][j] - start_counts[k][static_cast<std::size_t>(j)]) > 1.0) {
        why << "trajectory starts away from the arms: arm " << f + 1 << " joint " << j + 1 << " at "
            << prev[k][j] << " counts, the arm is at "
            << start_counts[k][static_cast<std::size_t>(j)];
        return why.str();
      }
    }
  }
  const int segments = static_cast<int>(std::ceil(traj.duration() / T));
  for (int s = 1; s <= segments + 1; ++s) {
    const double t = std::min(traj.duration(), s * T);
    traj.Sample(t, &cursor, &q);
    for (int f = 0; f < kFingers; ++f) {
      const auto k = static_cast<std::size_t>(f);
      const Vector6 c = drives_[k].CountsFromJoints(q[k]);
      for (int j = 0; j < 6; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        const double inc = c[j] - prev[k][j];
        const double v = inc / T;
        const double a = (v - prev_v[k][j]) / T;
        const char* what = nullptr;
        double value = 0.0, limit = 0.0;
        if (!std::isfinite(c[j])) {
          what = "a non-finite joint angle";
        } else if (std::abs(inc) > board::kMaxContourIncrementCounts) {
          what = "a contour increment of", value = inc, limit = board::kMaxContourIncrementCounts;
        } else if (std::abs(v) > config_.max_velocity_counts_s[jj] * (1 + 1e-9)) {
          what = "a velocity of", value = v, limit = config_.max_velocity_counts_s[jj];
        } else if (std::abs(a) > config_.max_accel_counts_s2[jj] * (1 + 1e-9)) {
          what = "an acceleration of", value = a, limit = config_.max_accel_counts_s2[jj];
        }
        if (what != nullptr) {
          why << "trajectory needs " << what;
          if (limit > 0) why << " " << value << " (limit " << limit << ")";
          why << " on arm " << f + 1 << " joint " << j + 1 << " at t = " << t << " s";
          return why.str();
        }
        prev_v[k][j] = v;
      }
      prev[k] = c;
    }
  }
  for (int f = 0; f < kFingers; ++f)
    for (int j = 0; j < 6; ++j)
      if (std::abs(prev_v[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)]) * T >
          kRestCountsPerSegment) {
        why << "trajectory does not end at rest (arm " << f + 1 << " joint " << j + 1 << ")";
        return why.str();
      }
  return {};
}

void ContourStreamer::Fail(StreamFault f, int board) {
  fault_ = f;
  fault_board_ = board;
  state_ = StreamState::kFault;
}

StreamState ContourStreamer::Start(const BenchTrajectory* traj,
                                   const board::BenchCounts& start_counts, const Boards& boards) {
  boards_ = boards;
  trajectory_ = traj;
  dt_exponent_ = DtExponentFor(*traj);
  if (dt_exponent_ < 0) {  // not validated: refuse rather than stream at a wrong DT
    dt_exponent_ = config_.dt_exponent;
    segment_time_s_ = config_.segment_time_s();
    Fail(StreamFault::kBoardRejected);
    return state_;
  }
  segment_time_s_ = config_.sample_time_s * static_cast<double>(1 << dt_exponent_);
  cursor_ = 0;
  t_sent_ = 0.0;
  fault_ = StreamFault::kNone;
  fault_board_ = -1;
  for (std::size_t f = 0; f < kFingers; ++f)
    for (std::size_t j = 0; j < 6; ++j) {
      sent_[f][j] = start_counts[f][j];
      velocity_[f][j] = 0.0;
      stop_velocity_[f][j] = 0.0;
      stop_carry_[f][j] = 0.0;
    }
  state_ = StreamState::kStreaming;
  for (std::size_t b = 0; b < boards_.size(); ++b) {
    if (!boards_[b]->ContourMode(board::AxisSet::All()).ok() ||
        !boards_[b]->SetContourTime(-1).ok()) {
      Fail(StreamFault::kBoardRejected, static_cast<int>(b));
      return state_;
    }
  }
  // Preload with the contour paused so that all boards start together.
  Records empty{};
  for (auto& r : empty) r.contour_buffer_space = board::kContourBufferSegments;
  Tick(empty);
  if (state_ == StreamState::kFault) return state_;
  for (std::size_t b = 0; b < boards_.size(); ++b) {
    if (!boards_[b]->SetContourTime(dt_exponent_).ok()) {
      Fail(StreamFault::kBoardRejected, static_cast<int>(b));
      return state_;
    }
  }
  return state_;
}

void ContourStreamer::RequestStop() {
  if (state_ != StreamState::kStreaming) return;
  state_ = StreamState::kStopping;
  for (std::size_t f = 0; f < kFingers; ++f)
    for (std::size_t j = 0; j < 6; ++j) stop_velocity_[f][j] = velocity_[f][j];
}

void ContourStreamer::ComputeTrajectorySegment(Increments* inc) {
  const double T = segment_time_s_;
  t_sent_ += T;
  BenchJoints q;
  trajectory_->Sample(std::min(t_sent_, trajectory_->duration()), &cursor_, &q);
  for (std::size_t f = 0; f < kFingers; ++f) {
    const Vector6 target = drives_[f].CountsFromJoints(q[f]);
    for (std::size_t j = 0; j < 6; ++j) {
      // Round the absolute target, not the increment: fractions never pile up.
      std::int64_t d = std::llround(target[static_cast<int>(j)]) - sent_[f][j];
      const double vmax = config_.max_velocity_counts_s[j];
      const auto dmax = static_cast<std::int64_t>(std::floor(vmax * T));
      if (d > dmax || d < -dmax) {
        d = std::clamp(d, -dmax, dmax);
        fault_ = StreamFault::kLimitClamped;  // recorded; streaming continues
      }
      (*inc)[f][j] = d;
      velocity_[f][j] = static_cast<double>(d) / T;
    }
  }
}

bool ContourStreamer::ComputeStopSegment(Increments* inc) {
  const double T = segment_time_s_;
  bool moving = false;
  for (std::size_t f = 0; f < kFingers; ++f) {
    for (std::size_t j = 0; j < 6; ++j) {
      double& v = stop_velocity_[f][j];
      // Decelerate at the axis limit, or faster if that cannot stop in time.
      const double a =
          std::max(config_.max_accel_counts_s2[j], std::abs(velocity_[f][j]) / config_.stop_time_s);
      const double dv = a * T;
      v = (v > 0.0) ? std::max(0.0, v - dv) : std::min(0.0, v + dv);
      const double exact = v * T + stop_carry_[f][j];
      const auto d = static_cast<std::int64_t>(std::llround(exact));
      stop_carry_[f][j] = exact - static_cast<double>(d);
      (*inc)[f][j] = d;
      if (v != 0.0 || d != 0) moving = true;
    }
  }
  t_sent_ += T;
  return moving;
}

bool ContourStreamer::SendSegment(const Increments& inc) {
  board::BenchCounts bench{};
  for (std::size_t f = 0; f < kFingers; ++f)
    for (std::size_t j = 0; j < 6; ++j) {
      bench[f][j] = static_cast<std::int32_t>(inc[f][j]);
      sent_[f][j] += inc[f][j];
    }
  board::BoardCounts per_board{};
  map_.Scatter(bench, per_board);
  for (std::size_t b = 0; b < boards_.size(); ++b) {
    if (!boards_[b]->ContourData(per_board[b]).ok()) {
      Fail(StreamFault::kBoardRejected, static_cast<int>(b));
      return false;
    }
  }
  return true;
}

StreamState ContourStreamer::Tick(const Records& records) {
  if (state_ == StreamState::kIdle || state_ == StreamState::kDone || state_ == StreamState::kFault)
    return state_;
  int queued = 0;
  bool all_off = true;
  for (std::size_t b = 0; b < records.size(); ++b) {
    const board::DataRecord& r = records[b];
    if (r.contour_underrun) {
      Fail(StreamFault::kUnderrun, static_cast<int>(b));
      return state_;
    }
    queued = std::max(queued, board::kContourBufferSegments - r.contour_buffer_space);
    if (r.contour_state != board::ContourState::kOff) all_off = false;
  }
  if (state_ == StreamState::kFinishing) {
    if (all_off) state_ = StreamState::kDone;
    return state_;
  }
  if (queued >= config_.buffer_low_segments) return state_;
  Increments inc{};
  for (; queued < config_.buffer_target_segments; ++queued) {
    if (state_ == StreamState::kStreaming) {
      if (t_sent_ >= trajectory_->duration()) {
        bool at_rest = true;
        for (const auto& arm : velocity_)
          for (double v : arm)
            if (std::abs(v) * segment_time_s_ > kRestCountsPerSegment) at_rest = false;
        if (!at_rest) {
          RequestStop();
          continue;
        }
        state_ = StreamState::kStopping;  // nothing left to ramp: close at once
        for (auto& arm : stop_velocity_) arm.fill(0.0);
      } else {
        ComputeTrajectorySegment(&inc);
        if (!SendSegment(inc)) return state_;
        continue;
      }
    }
    if (state_ == StreamState::kStopping) {
      if (ComputeStopSegment(&inc)) {
        if (!SendSegment(inc)) return state_;
        continue;
      }
      for (std::size_t b = 0; b < boards_.size(); ++b) {
        if (!boards_[b]->EndContour().ok()) {
          Fail(StreamFault::kBoardRejected, static_cast<int>(b));
          return state_;
        }
      }
      state_ = StreamState::kFinishing;
      return state_;
    }
  }
  return state_;
}

}  // namespace tactus::control
