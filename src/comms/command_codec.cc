#include "tactus/comms/command_codec.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "tactus/comms/wire.h"

namespace tactus::comms {
namespace {

using control::CommandKind;
using control::RejectCode;

// printf-style reason into the verdict's fixed buffer: no allocation.
__attribute__((format(printf, 2, 3))) Verdict Reject(RejectCode code, const char* fmt, ...) {
  Verdict v;
  v.code = code;
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(v.reason.data(), v.reason.size(), fmt, args);
  va_end(args);
  return v;
}

}  // namespace

const char* DecodeStatusName(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kWrongSize:
      return "wrong size";
    case DecodeStatus::kWrongFingerprint:
      return "wrong fingerprint";
    case DecodeStatus::kBadLength:
      return "bad length field";
    case DecodeStatus::kDecodeFailed:
      return "decoder failed";
  }
  return "unknown";
}

DecodeStatus DecodeTrajectory(const void* data, std::size_t size, int max_samples,
                              tactus_lcm::trajectory_t* out) noexcept {
  // Layout: hash(8) utime(8) plan_id(8) kind(24) chunk, chunks, first_sample,
  // total_samples (4 each) segment_time(8) num_samples(4) time(8n) joints(8·24n).
  constexpr std::size_t kHeader = kTrajectoryHeaderBytes;
  if (data == nullptr || size < kHeader) return DecodeStatus::kWrongSize;
  const auto* bytes = static_cast<const unsigned char*>(data);
  if (detail::ReadBigEndian64(bytes) != tactus_lcm::trajectory_t::getHash())
    return DecodeStatus::kWrongFingerprint;
  const std::int32_t n = detail::ReadBigEndian32(bytes + kHeader - 4);
  if (n < 0 || n > max_samples) return DecodeStatus::kBadLength;
  if (size != kHeader + static_cast<std::size_t>(n) * 8u * 25u) return DecodeStatus::kBadLength;
  return detail::DecodeChecked(data, size, out);
}

std::vector<tactus_lcm::trajectory_t> TrajectoryChunks(std::int64_t plan_id, const char* kind,
                                                        const control::BenchTrajectory& plan,
                                                        std::int64_t utime,
                                                        std::size_t max_bytes) {
  const std::size_t per_chunk = std::max<std::size_t>(
      1, (max_bytes - std::min(max_bytes, kTrajectoryHeaderBytes)) / kTrajectorySampleBytes);
  const std::size_t n = plan.time_s.size();
  const std::size_t chunks = std::max<std::size_t>(1, (n + per_chunk - 1) / per_chunk);
  std::vector<tactus_lcm::trajectory_t> out(chunks);
  for (std::size_t c = 0; c < chunks; ++c) {
    tactus_lcm::trajectory_t& m = out[c];
    m.utime = utime;
    m.plan_id = plan_id;
    SetText(m.kind, kind);
    m.chunk = static_cast<std::int32_t>(c);
    m.chunks = static_cast<std::int32_t>(chunks);
    const std::size_t first = c * per_chunk, last = std::min(n, first + per_chunk);
    m.first_sample = static_cast<std::int32_t>(first);
    m.total_samples = static_cast<std::int32_t>(n);
    m.segment_time = plan.segment_time_s;
    m.num_samples = static_cast<std::int32_t>(last - first);
    m.time.assign(plan.time_s.begin() + static_cast<std::ptrdiff_t>(first),
                  plan.time_s.begin() + static_cast<std::ptrdiff_t>(last));
    m.joints.resize(last - first);
    for (std::size_t k = first; k < last; ++k) {
      m.joints[k - first].resize(24);
      for (std::size_t f = 0; f < control::kFingers; ++f)
        for (int j = 0; j < 6; ++j) m.joints[k - first][f * 6 + static_cast<std::size_t>(j)] = plan.q[k][f][j];
    }
  }
  return out;
}

Verdict CheckCommand(const tactus_lcm::command_t& w, const CommandLimits& lim,
                     control::Command* out) {
  if (w.client_id == 0) return Reject(RejectCode::kBadClient, "client_id must be nonzero");
  if (w.kind <= 0 || w.kind >= control::kCommandKindCount)
    return Reject(RejectCode::kUnknownKind, "kind %d is not a command", int{w.kind});
  control::Command c;
  c.kind = static_cast<CommandKind>(w.kind);
  c.client_id = w.client_id;
  c.seq = w.seq;
  c.finger_mask = static_cast<std::uint8_t>(w.finger_mask & 0x0F);
  switch (c.kind) {
    case CommandKind::kMove:
      for (int f = 0; f < 4; ++f)
        for (int j = 0; j < 6; ++j) {
          const double q = w.joints[f][j];
          if (!std::isfinite(q))
            return Reject(RejectCode::kNotFinite, "joints[%d][%d] is %g", f, j, q);
          if (std::abs(q) > lim.max_joint_abs_rad)
            return Reject(RejectCode::kOutOfRange, "joints[%d][%d] = %g rad is beyond %g", f, j, q,
                          lim.max_joint_abs_rad);
          c.joints[static_cast<std::size_t>(f)][j] = q;
        }
      if (c.finger_mask == 0)
        return Reject(RejectCode::kOutOfRange, "finger_mask selects no finger");
      break;
    case CommandKind::kTranslate: {
      const Vector3 d(w.vector[0], w.vector[1], w.vector[2]);
      if (!d.allFinite())
        return Reject(RejectCode::kNotFinite, "vector (displacement) is not finite");
      if (d.norm() > lim.max_translation_m)
        return Reject(RejectCode::kOutOfRange, "displacement %g m exceeds %g m", d.norm(),
                      lim.max_translation_m);
      c.displacement_m = d;
      if (w.finger_model < 0 || w.finger_model > 2)
        return Reject(RejectCode::kOutOfRange, "finger_model %d is not 0 (PCwF), 1 (SF) or 2 (CF)",
                      int{w.finger_model});
      c.rotate.finger_model = static_cast<control::FingerModelCode>(w.finger_model);
      break;
    }
    case CommandKind::kRotate: {
      const Vector3 a(w.vector[0], w.vector[1], w.vector[2]);
      const double nums[] = {w.angle, w.max_step, w.h_cutoff};
      if (!a.allFinite()) return Reject(RejectCode::kNotFinite, "vector (axis) is not finite");
      for (double v : nums)
        if (!std::isfinite(v)) return Reject(RejectCode::kNotFinite, "a rotate argument is %g", v);
      // Scale before normalising: a finite axis like (1e300, 0, 0) overflows
      // norm() to inf and would normalise to zero (found by the fuzzer).
      const double scale = a.cwiseAbs().maxCoeff();
      const Vector3 unit = scale > 0.0 ? Vector3(a / scale).normalized() : Vector3::Zero();
      if (!(a.norm() > 1e-9) || !(std::abs(unit.norm() - 1.0) < 1e-12))
        return Reject(RejectCode::kBadAxis, "axis length %g is zero or not representable",
                      a.norm());
      if (std::abs(w.angle) > lim.max_rotation_rad)
        return Reject(RejectCode::kOutOfRange, "angle %g rad exceeds %g rad", w.angle,
                      lim.max_rotation_rad);
      // 0: the daemon's configured step (manipulate.max_step_deg).
      if (w.max_step < 0.0 || w.max_step > lim.max_step_rad)
        return Reject(RejectCode::kOutOfRange, "max_step %g rad is not 0 (the daemon's) or in (0, %g]",
                      w.max_step, lim.max_step_rad);
      if (w.bracket_iterations < 0 || w.bracket_iterations > lim.max_bracket_iterations)
        return Reject(RejectCode::kOutOfRange, "bracket_iterations %d is not in [0, %d]",
                      w.bracket_iterations, lim.max_bracket_iterations);
      if (w.h_cutoff < 0.0 || w.h_cutoff > 1.0)
        return Reject(RejectCode::kOutOfRange, "h_cutoff %g is not in [0, 1]", w.h_cutoff);
      if (w.finger_model < 0 || w.finger_model > 2)
        return Reject(RejectCode::kOutOfRange, "finger_model %d is not 0 (PCwF), 1 (SF) or 2 (CF)",
                      int{w.finger_model});
      c.rotate = {unit,
                  w.angle,
                  w.max_step,
                  w.bracket_iterations,
                  w.h_cutoff,
                  w.variable_h != 0,
                  static_cast<control::FingerModelCode>(w.finger_model),
                  w.closed_loop != 0};
      break;
    }
    case CommandKind::kSwitchFace: {
      // One finger (finger_mask, a single bit), the face it goes to (value)
      // and the brackets beside the switch (vector).
      const unsigned m = c.finger_mask;
      if (m == 0 || (m & (m - 1)) != 0)
        return Reject(RejectCode::kOutOfRange, "finger_mask %u must select exactly one finger", m);
      if (!std::isfinite(w.value))
        return Reject(RejectCode::kNotFinite, "value (face) %g is not finite", w.value);
      if (w.value != std::floor(w.value) || w.value < 1.0 || w.value > 6.0)
        return Reject(RejectCode::kOutOfRange, "value (face) %g is not a face 1..6", w.value);
      c.to_face = static_cast<std::uint8_t>(w.value);
      const Vector3 b(w.vector[0], w.vector[1], w.vector[2]);  // the brackets beside it
      if (!b.allFinite()) return Reject(RejectCode::kNotFinite, "vector (bracket) is not finite");
      if (b.norm() > lim.max_face_bracket_m)
        return Reject(RejectCode::kOutOfRange, "bracket %g m exceeds %g m", b.norm(),
                      lim.max_face_bracket_m);
      c.displacement_m = b;
      break;
    }
    case CommandKind::kSetParameter: {
      std::size_t n = 0;
      for (; n < c.name.size() - 1 && w.name[n] != 0; ++n) {
        const char ch = static_cast<char>(w.name[n]);
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.'))
          return Reject(RejectCode::kOutOfRange, "parameter name has character code %d", int{ch});
        c.name[n] = ch;
      }
      if (n == 0) return Reject(RejectCode::kOutOfRange, "parameter name is empty");
      if (!std::isfinite(w.value))
        return Reject(RejectCode::kNotFinite, "value %g is not finite", w.value);
      if (std::abs(w.value) > lim.max_value_abs)
        return Reject(RejectCode::kOutOfRange, "value %g is beyond %g", w.value, lim.max_value_abs);
      c.value = w.value;
      break;
    }
    default:
      break;  // the other kinds carry no arguments
  }
  *out = c;
  return Verdict{};
}

void SequenceTracker::Remove(int i) {
  entries_[static_cast<std::size_t>(i)] = entries_[static_cast<std::size_t>(count_ - 1)];
  --count_;
  ++forgotten_;
}

control::RejectCode SequenceTracker::Check(std::int64_t client_id, std::int64_t seq,
                                           double now_s, std::int64_t keep_id) {
  if (client_id == 0) return RejectCode::kBadClient;
  for (int i = 0; i < count_; ++i) {
    Entry& e = entries_[static_cast<std::size_t>(i)];
    if (e.id != client_id) continue;
    e.heard_s = now_s;
    if (seq == e.last_seq) return RejectCode::kDuplicate;
    if (seq < e.last_seq) return RejectCode::kOutOfOrder;
    e.last_seq = seq;
    return RejectCode::kNone;
  }
  // A new id: forget the ones silent too long, then, if still full, the one heard from
  // longest ago that does not hold the lease.
  for (int i = count_ - 1; i >= 0; --i) {
    const Entry& e = entries_[static_cast<std::size_t>(i)];
    if (e.id != keep_id && now_s - e.heard_s >= forget_after_s_) Remove(i);
  }
  if (count_ == kMaxClients) {
    int oldest = -1;
    for (int i = 0; i < count_; ++i) {
      const Entry& e = entries_[static_cast<std::size_t>(i)];
      if (e.id != keep_id &&
          (oldest < 0 || e.heard_s < entries_[static_cast<std::size_t>(oldest)].heard_s))
        oldest = i;
    }
    Remove(oldest);  // kMaxClients > 1, so at most one entry is kept
    ++displaced_;
  }
  entries_[static_cast<std::size_t>(count_++)] = Entry{client_id, seq, now_s};
  return RejectCode::kNone;
}

tactus_lcm::command_t ToWire(const control::Command& c, std::int64_t utime) {
  tactus_lcm::command_t w{};
  w.utime = utime;
  w.client_id = c.client_id;
  w.seq = c.seq;
  w.kind = static_cast<std::int8_t>(c.kind);
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 6; ++j) w.joints[f][j] = c.joints[static_cast<std::size_t>(f)][j];
  w.finger_mask = static_cast<std::int8_t>(c.finger_mask);
  const Vector3 v = c.kind == CommandKind::kRotate ? c.rotate.axis_unit : c.displacement_m;
  for (int i = 0; i < 3; ++i) w.vector[i] = v[i];
  w.angle = c.rotate.angle_rad;
  w.max_step = c.rotate.max_step_rad;
  w.bracket_iterations = c.rotate.bracket_iterations;
  w.h_cutoff = c.rotate.h_cutoff;
  w.variable_h = c.rotate.variable_h;
  w.finger_model = static_cast<std::int8_t>(c.rotate.finger_model);
  w.closed_loop = c.rotate.closed_loop;
  SetText(w.name, c.name.data());
  w.value = c.kind == CommandKind::kSwitchFace ? static_cast<double>(c.to_face) : c.value;
  return w;
}

tactus_lcm::command_ack_t MakeAck(std::int64_t client_id, std::int64_t seq, std::int8_t kind,
                                  const Verdict& verdict, std::int64_t utime) {
  tactus_lcm::command_ack_t a{};
  a.utime = utime;
  a.client_id = client_id;
  a.seq = seq;
  a.kind = kind;
  a.accepted = verdict.ok();
  a.code = static_cast<std::int16_t>(verdict.code);
  SetText(a.reason, verdict.ok() ? "accepted" : verdict.reason.data());
  return a;
}

}  // namespace tactus::comms
