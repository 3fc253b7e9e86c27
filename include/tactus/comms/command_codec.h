#pragma once
/// @file
/// From the wire to `control::Command` and back, with the well-formedness checks (kind, finite
/// numbers, configured ranges, nonzero axis) and the per-client sequence check (e-stop skips it).
/// Comms thread. Checks and refusal codes: docs/interfaces.md, "Commands".

#include <array>
#include <cstdint>

#include <tactus_lcm/command_ack_t.hpp>
#include <tactus_lcm/command_t.hpp>

#include "tactus/control/command.h"

namespace tactus::comms {

/// Ranges a command's values must be in (config/tactusd.yaml, `commands`).
struct CommandLimits {
  double max_joint_abs_rad = 4.7;   ///< |θ| of a move target (the widest joint, 266°)
  double max_translation_m = 0.15;  ///< |displacement| of a translate
  double max_rotation_rad = 4.0 * 3.14159265358979;  ///< |angle| of a rotate (two turns)
  double max_step_rad = 1.0;                         ///< max fixed-point rotation per step
  int max_bracket_iterations = 100;
  double max_face_bracket_m = 0.0254;  ///< |bracket| of a switch-face (1 in; the face is 5.75 in)
  double max_value_abs = 1e9;  ///< set-parameter values
  double forget_client_after_s = 30.0;  ///< a silent client's sequence record (SequenceTracker)
};

struct Verdict {
  control::RejectCode code = control::RejectCode::kNone;
  std::array<char, 120> reason{};  ///< NUL-terminated, names the field and value
  bool ok() const { return code == control::RejectCode::kNone; }
};

/// Checks a decoded command and fills `out`. Real-time safe (no allocation).
Verdict CheckCommand(const tactus_lcm::command_t& wire, const CommandLimits& limits,
                     control::Command* out);

/// Last sequence number per client, for a bounded number of clients, so that a
/// replayed or reordered command is refused. The table never locks a client out: an id
/// silent for `forget_after_s` is forgotten, and when the table is full a new id takes
/// the place of the one heard from longest ago — never the lease holder's, which the
/// caller names. A forgotten client that speaks again is a new one (its next number is
/// taken as it comes). Policy: docs/interfaces.md, "Clients". No allocation.
class SequenceTracker {
 public:
  static constexpr int kMaxClients = 32;
  explicit SequenceTracker(double forget_after_s = 30.0) : forget_after_s_(forget_after_s) {}

  /// kNone (and records seq) if seq is newer than the client's last one;
  /// kDuplicate / kOutOfOrder otherwise; kBadClient for id 0. `now_s` is the caller's
  /// monotonic clock; `keep_id` (0: none) is never forgotten.
  control::RejectCode Check(std::int64_t client_id, std::int64_t seq, double now_s,
                            std::int64_t keep_id = 0);

  int size() const { return count_; }
  /// Ids forgotten so far: silent too long, or the oldest when a new one needed the place.
  std::int64_t forgotten() const { return forgotten_; }
  std::int64_t displaced() const { return displaced_; }

 private:
  struct Entry {
    std::int64_t id = 0;
    std::int64_t last_seq = 0;
    double heard_s = 0.0;
  };
  void Remove(int i);

  std::array<Entry, kMaxClients> entries_{};
  int count_ = 0;
  double forget_after_s_;
  std::int64_t forgotten_ = 0;  ///< of which displaced_ were taken for a new id
  std::int64_t displaced_ = 0;
};

/// A wire command for clients (`tactus send`, tests).
tactus_lcm::command_t ToWire(const control::Command& command, std::int64_t utime);

/// The ack for a command.
tactus_lcm::command_ack_t MakeAck(std::int64_t client_id, std::int64_t seq, std::int8_t kind,
                                  const Verdict& verdict, std::int64_t utime);

}  // namespace tactus::comms
