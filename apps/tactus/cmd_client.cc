// tactus send | status: an LCM client of a running tactusd.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <tactus_lcm/command_ack_t.hpp>
#include <tactus_lcm/status_t.hpp>

#include "commands.h"
#include "tactus/comms/command_codec.h"
#include "tactus/comms/lcm_node.h"
#include "tactus/comms/wire.h"
#include "tactus/core/error.h"
#include "tactus/core/units.h"

namespace tactus::cli {
namespace {

using json = nlohmann::json;
using control::CommandKind;

struct LcmOptions {
  std::string url = comms::kDefaultLcmUrl;
  std::string prefix;
};

void AddLcm(CLI::App* cmd, LcmOptions& o) {
  cmd->add_option("--lcm-url", o.url, "LCM URL of the daemon (default: udpm, ttl=0)");
  cmd->add_option("--prefix", o.prefix, "channel prefix of the daemon");
}

std::int64_t WallMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string Text(const std::int8_t* field) { return reinterpret_cast<const char*>(field); }

json StatusJson(const tactus_lcm::status_t& s) {
  json joints = json::array(), counts = json::array(), pads = json::array();
  for (int f = 0; f < 4; ++f) {
    joints.push_back(std::vector<double>(s.joints[f], s.joints[f] + 6));
    counts.push_back(std::vector<std::int32_t>(s.motor_counts[f], s.motor_counts[f] + 6));
    pads.push_back(std::vector<double>(s.pad_volts[f], s.pad_volts[f] + 6));
  }
  return {{"state", Text(s.state_name)},
          {"time_s", s.sim_time},
          {"tick", s.tick},
          {"faults", s.faults},
          {"fault_text", Text(s.fault_text)},
          {"lease_client", s.lease_client},
          {"joints_rad", joints},
          {"motor_counts", counts},
          {"pad_volts", pads},
          {"loop",
           {{"ticks", s.loop_ticks},
            {"overruns", s.loop_overruns},
            {"wake_p50_us", static_cast<double>(s.wake_p50_ns) / 1e3},
            {"wake_p99_us", static_cast<double>(s.wake_p99_ns) / 1e3},
            {"wake_max_us", static_cast<double>(s.wake_max_ns) / 1e3},
            {"compute_p99_us", static_cast<double>(s.compute_p99_ns) / 1e3}}}};
}

// --- send -------------------------------------------------------------------

struct SendArgs {
  std::string kind;
  std::int64_t client = 0;
  std::int64_t seq = 0;
  std::vector<double> joints;  // 6 (all fingers) or 24
  bool deg = false;
  std::vector<double> axis;
  double angle = 0.0, max_step = 0.0, h_cutoff = 1e-8, value = 0.0;
  int iterations = 3;
  bool variable_h = false, open_loop = false, no_wait = false;
  std::string finger_model = "CF", name;
  int fingers = 0x0F;
  int timeout_ms = 2000;
  double wait_s = 120.0;
  LcmOptions lcm;
};

void RunSend(const GlobalOptions& g, const SendArgs& a) {
  control::Command c;
  c.kind = control::ParseCommandKind(a.kind.c_str());
  if (c.kind == CommandKind::kNone) {
    std::string kinds;
    for (int i = 1; i < control::kCommandKindCount; ++i)
      kinds +=
          std::string(i > 1 ? ", " : "") + control::CommandKindName(static_cast<CommandKind>(i));
    throw UsageError("unknown command '" + a.kind + "' (one of: " + kinds + ")");
  }
  // A client id and sequence unique enough across invocations by default.
  c.client_id = a.client != 0 ? a.client : 1000000 + static_cast<std::int64_t>(getpid());
  c.seq = a.seq != 0 ? a.seq : WallMicros();
  const double ang = a.deg ? units::kRadiansPerDegree : 1.0;
  if (c.kind == CommandKind::kMove) {
    if (a.joints.size() != 6 && a.joints.size() != 24)
      throw UsageError("--joints: give 6 angles (every finger) or 24 (finger by finger), got " +
                       std::to_string(a.joints.size()));
    for (std::size_t f = 0; f < 4; ++f)
      for (int j = 0; j < 6; ++j)
        c.joints[f][j] = ang * a.joints[a.joints.size() == 6 ? static_cast<std::size_t>(j)
                                                             : f * 6 + static_cast<std::size_t>(j)];
  }
  c.finger_mask = static_cast<std::uint8_t>(a.fingers);
  if (!a.axis.empty()) {
    if (a.axis.size() != 3) throw UsageError("--axis: expected 3 numbers");
    c.displacement_m = Vector3(a.axis[0], a.axis[1], a.axis[2]);
    c.rotate.axis_unit = c.displacement_m;  // normalised by the daemon's check
  }
  c.rotate.angle_rad = a.angle * ang;
  c.rotate.max_step_rad = a.max_step * ang;
  c.rotate.bracket_iterations = a.iterations;
  c.rotate.h_cutoff = a.h_cutoff;
  c.rotate.variable_h = a.variable_h;
  c.rotate.closed_loop = !a.open_loop;
  c.rotate.finger_model = a.finger_model == "PCwF" ? control::FingerModelCode::kPcwf
                          : a.finger_model == "SF" ? control::FingerModelCode::kSf
                                                   : control::FingerModelCode::kCf;
  for (std::size_t i = 0; i < a.name.size() && i + 1 < c.name.size(); ++i) c.name[i] = a.name[i];
  c.value = a.value;
  // switch-face: --fingers is the one finger's bit, --value the face it goes to, --axis the
  // brackets beside the switch.
  if (c.kind == CommandKind::kSwitchFace && a.value >= 1.0 && a.value <= 6.0)
    c.to_face = static_cast<std::uint8_t>(a.value);

  comms::LcmNode node(a.lcm.url);
  const comms::Channels ch = comms::Channels::WithPrefix(a.lcm.prefix);
  std::optional<tactus_lcm::command_ack_t> ack;
  std::optional<tactus_lcm::status_t> status;
  node.Subscribe(ch.ack, [&](const void* d, std::size_t n) {
    tactus_lcm::command_ack_t m{};
    if (comms::DecodeFixed(d, n, &m) == comms::DecodeStatus::kOk && m.client_id == c.client_id &&
        m.seq == c.seq)
      ack = m;
  });
  node.Subscribe(ch.status, [&](const void* d, std::size_t n) {
    tactus_lcm::status_t m{};
    if (comms::DecodeFixed(d, n, &m) == comms::DecodeStatus::kOk) status = m;
  });
  if (!node.Publish(ch.command, comms::ToWire(c, WallMicros())))
    throw tactus::Error("LCM refused to publish");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(a.timeout_ms);
  while (!ack && std::chrono::steady_clock::now() < deadline) node.Handle(20);
  if (!ack)
    throw tactus::Error("no answer from tactusd on " + ch.ack + " within " +
                        std::to_string(a.timeout_ms) + " ms");
  json out{{"command", control::CommandKindName(c.kind)},
           {"client_id", c.client_id},
           {"seq", c.seq},
           {"accepted", ack->accepted != 0},
           {"code", ack->code},
           {"reason", Text(ack->reason)}};
  if (!g.json) std::cout << control::CommandKindName(c.kind) << ": " << Text(ack->reason) << '\n';
  if (ack->accepted && control::IsMotion(c.kind) && !a.no_wait) {
    // Hold the motion lease: heartbeat until the motion ends, showing progress.
    control::Command hb = c;
    hb.kind = CommandKind::kHeartbeat;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.wait_s);
    std::string last_state;
    bool seen_moving = false;
    while (std::chrono::steady_clock::now() < give_up) {
      hb.seq = WallMicros();
      node.Publish(ch.command, comms::ToWire(hb, hb.seq));
      for (int i = 0; i < 5; ++i) node.Handle(20);
      if (!status) continue;
      const std::string state = Text(status->state_name);
      seen_moving |= state == "moving" || state == "stopping";
      if (!g.json && state != last_state)
        std::cerr << "  state: " << state << " at t = " << status->sim_time << " s\n";
      last_state = state;
      if (seen_moving && state != "moving" && state != "stopping") break;
    }
    out["final_state"] = last_state;
  }
  if (g.json) std::cout << out.dump() << '\n';
  if (!ack->accepted) throw tactus::Error(std::string("rejected: ") + Text(ack->reason));
}

// --- status -----------------------------------------------------------------

void RunStatus(const GlobalOptions& g, const LcmOptions& o, bool watch, int timeout_ms) {
  comms::LcmNode node(o.url);
  const comms::Channels ch = comms::Channels::WithPrefix(o.prefix);
  std::optional<tactus_lcm::status_t> status;
  node.Subscribe(ch.status, [&](const void* d, std::size_t n) {
    tactus_lcm::status_t m{};
    if (comms::DecodeFixed(d, n, &m) == comms::DecodeStatus::kOk) status = m;
  });
  do {
    status.reset();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!status && std::chrono::steady_clock::now() < deadline) node.Handle(20);
    if (!status)
      throw tactus::Error("no status from tactusd on " + ch.status + " within " +
                          std::to_string(timeout_ms) + " ms");
    const json j = StatusJson(*status);
    if (g.json) {
      std::cout << j.dump() << std::endl;
    } else {
      std::cout << "state " << j["state"].get<std::string>() << ", t = " << status->sim_time
                << " s, faults 0x" << std::hex << status->faults << std::dec << ", loop p99 wake "
                << j["loop"]["wake_p99_us"].get<double>() << " us, compute p99 "
                << j["loop"]["compute_p99_us"].get<double>() << " us" << std::endl;
    }
    if (watch) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  } while (watch);
}

}  // namespace

void RegisterClientCommands(CLI::App& app, GlobalOptions& g) {
  auto a = std::make_shared<SendArgs>();
  CLI::App* send =
      app.add_subcommand("send", "send one command to a running tactusd and print its answer");
  send->add_option("kind", a->kind,
                   "enable, home, move, acquire, hold, resume, e-stop, abort, reset, ...")
      ->required();
  send->add_option("--client", a->client, "client id (default: from the process id)");
  send->add_option("--seq", a->seq, "sequence number (default: microseconds since the epoch)");
  send->add_option("--joints", a->joints, "move: 6 or 24 joint angles")->delimiter(',');
  send->add_flag("--deg", a->deg, "angles in degrees");
  send->add_option("--fingers", a->fingers, "move: finger mask, bit i = finger i+1 (default 15)");
  send
      ->add_option("--axis", a->axis,
                   "rotate: axis; translate: displacement [m]; switch-face: bracket along the "
                   "edge [m]")
      ->delimiter(',');
  send->add_option("--angle", a->angle, "rotate: angle");
  send->add_option("--max-step", a->max_step, "rotate: max fixed-point rotation per step (default 0: the daemon's manipulate.max_step_deg)");
  send->add_option("--iterations", a->iterations, "rotate: bracket iterations");
  send->add_option("--h-cutoff", a->h_cutoff, "rotate: P. Hall coordinate cutoff");
  send->add_flag("--variable-h", a->variable_h, "rotate: recompute h each iteration");
  send->add_option("--finger-model", a->finger_model, "rotate: PCwF, SF or CF")
      ->check(CLI::IsMember({"PCwF", "SF", "CF"}));
  send->add_flag("--open-loop", a->open_loop, "rotate: plan once from nominal geometry");
  send->add_option("--name", a->name, "set-parameter: name");
  send->add_option("--value", a->value, "set-parameter: value");
  send->add_flag("--no-wait", a->no_wait, "do not hold the motion lease until the motion ends");
  send->add_option("--timeout-ms", a->timeout_ms, "how long to wait for the answer");
  send->add_option("--wait-s", a->wait_s, "motions: how long to hold the lease at most");
  AddLcm(send, a->lcm);
  send->callback([&g, a] { RunSend(g, *a); });

  auto o = std::make_shared<LcmOptions>();
  auto watch = std::make_shared<bool>(false);
  auto timeout = std::make_shared<int>(2000);
  CLI::App* status = app.add_subcommand("status", "print the status of a running tactusd");
  status->add_flag("--watch", *watch, "keep printing, five times a second");
  status->add_option("--timeout-ms", *timeout, "how long to wait for a status message");
  AddLcm(status, *o);
  status->callback([&g, o, watch, timeout] { RunStatus(g, *o, *watch, *timeout); });
}

}  // namespace tactus::cli
