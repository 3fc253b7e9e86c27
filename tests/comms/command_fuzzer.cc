// libFuzzer target for the daemon's command handler, the part that faces the
// network: guarded decoding, the well-formedness checks, sequence tracking
// and the ack. Two kinds of input: raw bytes as they come off the wire, and
// bytes poured into a correctly framed command_t (right size and
// fingerprint), so that every check is exercised with arbitrary field values.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "tactus/comms/command_codec.h"
#include "tactus/comms/wire.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tactus;
  static comms::SequenceTracker tracker;  // state across inputs, as in the daemon
  if (size == 0) return 0;
  static const std::size_t kSize =
      static_cast<std::size_t>(tactus_lcm::command_t().getEncodedSize());
  std::vector<std::uint8_t> bytes;
  if ((data[0] & 1u) == 0) {
    bytes.assign(data + 1, data + size);
  } else {
    bytes.assign(kSize, 0);
    const std::int64_t hash = tactus_lcm::command_t::getHash();
    for (int i = 0; i < 8; ++i)
      bytes[static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(static_cast<std::uint64_t>(hash) >> (56 - 8 * i));
    std::memcpy(bytes.data() + 8, data + 1, std::min(size - 1, kSize - 8));
  }
  tactus_lcm::command_t wire{};
  if (comms::DecodeFixed(bytes.data(), bytes.size(), &wire) != comms::DecodeStatus::kOk) return 0;
  control::Command command;
  comms::Verdict v = comms::CheckCommand(wire, comms::CommandLimits{}, &command);
  if (v.ok()) {
    // Invariants of an accepted command.
    if (command.kind == control::CommandKind::kRotate &&
        !(std::abs(command.rotate.axis_unit.norm() - 1.0) < 1e-9))
      __builtin_trap();
    for (const auto& q : command.joints)
      if (command.kind == control::CommandKind::kMove && !q.allFinite()) __builtin_trap();
    if (command.kind != control::CommandKind::kEStop) {
      static double now_s = 0.0;  // 10 ms between inputs: ids are forgotten too
      now_s += 0.01;
      v.code = tracker.Check(command.client_id, command.seq, now_s);
    }
  }
  if (v.reason.back() != '\0') __builtin_trap();  // always NUL-terminated
  const tactus_lcm::command_ack_t ack = comms::MakeAck(wire.client_id, wire.seq, wire.kind, v, 0);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(ack.getEncodedSize()));
  if (ack.encode(out.data(), 0, static_cast<int>(out.size())) != static_cast<int>(out.size()))
    __builtin_trap();
  return 0;
}
