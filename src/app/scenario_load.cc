// Loading and validating a scenario file (docs/scenarios.md "Format").
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tactus/app/scenario.h"
#include "tactus/comms/command_codec.h"
#include "tactus/config/yaml.h"
#include "tactus/core/error.h"
#include "tactus/core/units.h"

namespace tactus::app {
namespace {

using config::Field;
using control::CommandKind;
using control::SupervisorState;

int LineOf(const Field& f) { return f.node().Mark().line + 1; }

// Unknown keys are errors: a misspelt `timeout_s` must not be silently ignored.
void CheckKeys(const Field& f, const std::vector<const char*>& allowed) {
  if (!f.IsMap()) f.Fail("expected a map");
  for (const std::string& k : f.Keys()) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      f[k].Fail("unknown key '" + k + "' (allowed: " + list + ")");
    }
  }
}

// 6 angles (every finger alike) or 24 (finger by finger), `name_deg` or `name_rad`.
control::BenchJoints ReadBenchJoints(const Field& parent, std::string_view name) {
  const auto q = config::FindQuantity(parent, name, {config::kAngleUnits});
  if (!q) parent.Fail("missing '" + std::string(name) + "_deg' or '" + std::string(name) + "_rad'");
  const std::vector<double> v = q->field.NumberList();
  if (v.size() != 6 && v.size() != 24)
    q->field.Fail("expected 6 angles (every finger) or 24 (finger by finger), got " +
                  std::to_string(v.size()));
  control::BenchJoints out{};
  for (std::size_t f = 0; f < out.size(); ++f)
    for (int j = 0; j < 6; ++j)
      out[f][j] =
          q->to_si *
          v[v.size() == 6 ? static_cast<std::size_t>(j) : f * 6 + static_cast<std::size_t>(j)];
  return out;
}

// A step's fingers: a list of 1-based finger numbers (e.g. [1, 3, 4]) with
// at least `min_count` different ones, or, for `move`, the command's bit mask
// 1..15 (bit 0 = finger 1) as the LCM command carries it.
std::uint8_t ReadFingers(const Field& f, int min_count) {
  std::uint8_t mask = 0;
  if (f.IsSequence()) {
    for (std::size_t i = 0; i < f.Size(); ++i) {
      const Field e = f.At(i);
      const int n = static_cast<int>(e.NumberIn(1, 4));
      if (e.Number() != n) e.Fail("expected a finger number 1..4");
      mask = static_cast<std::uint8_t>(mask | (1u << (n - 1)));
    }
  } else {
    mask = static_cast<std::uint8_t>(f.NumberIn(1, 15));
    if (f.Number() != mask) f.Fail("expected a list of finger numbers or a mask 1..15");
  }
  int count = 0;
  for (int b = 0; b < 4; ++b) count += (mask >> b) & 1;
  if (count < min_count)
    f.Fail(min_count == 3 ? "a hand needs at least three different fingers"
                          : "expected at least one finger");
  return mask;
}

SupervisorState ParseState(const Field& f) {
  std::vector<std::string> names;
  for (int s = 0; s <= static_cast<int>(SupervisorState::kAborted); ++s)
    names.emplace_back(control::SupervisorStateName(static_cast<SupervisorState>(s)));
  const std::string v = f.OneOf(names);
  return static_cast<SupervisorState>(std::find(names.begin(), names.end(), v) - names.begin());
}

std::string KindList() {
  std::string kinds = "wait";
  for (int i = 1; i < control::kCommandKindCount; ++i) {
    const auto k = static_cast<CommandKind>(i);
    if (k != CommandKind::kHeartbeat) kinds += std::string(", ") + control::CommandKindName(k);
  }
  return kinds;
}

// What a step written without options lacks, when it needs some.
const char* RequiredOptions(const ScenarioStep& s) {
  if (s.is_wait) return "wait: needs {duration_s: ...}";
  switch (s.command.kind) {
    case CommandKind::kMove:
      return "move: needs {joints_deg: [...]}";
    case CommandKind::kTranslate:
      return "translate: needs {displacement_in: [x, y, z]} (or displacement_m)";
    case CommandKind::kRotate:
      return "rotate: needs {axis: [...], angle_deg: ...}";
    case CommandKind::kSwitchFace:
      return "switch-face: needs {finger: 1..4, to_face: 1..6}";
    default:
      return nullptr;
  }
}

// A step's command: a bare name, or a map with one key (the name) and its
// options. Sets the name and the kind; returns the options, if any.
std::optional<Field> ReadStepCommand(const Field& item, ScenarioStep* s) {
  std::optional<Field> opts;
  Field name_field = item;
  if (item.IsMap()) {
    const auto keys = item.Keys();
    if (keys.size() != 1)
      item.Fail(
          "a step is a command name, or a map with exactly one key (the command) and its options; "
          "got " +
          std::to_string(keys.size()) + " keys");
    s->name = keys[0];
    name_field = item[keys[0]];
    if (!name_field.node().IsNull()) opts = name_field;
  } else {
    s->name = item.String();
  }
  if (s->name == "wait") {
    s->is_wait = true;
  } else {
    s->command.kind = control::ParseCommandKind(s->name.c_str());
    if (s->command.kind == CommandKind::kNone || s->command.kind == CommandKind::kHeartbeat)
      name_field.Fail("unknown command '" + s->name + "' (one of: " + KindList() + ")");
  }
  if (!opts)
    if (const char* need = RequiredOptions(*s)) item.Fail(need);
  return opts;
}

// The options a step of this kind takes: its own, then its trigger and
// timeout, then (commands only) the ack it expects.
std::vector<const char*> StepKeys(const ScenarioStep& s) {
  std::vector<const char*> keys;
  if (s.is_wait) {
    keys = {"duration_s"};
  } else {
    switch (s.command.kind) {
      case CommandKind::kMove:
        keys = {"joints_deg", "joints_rad", "fingers"};
        break;
      case CommandKind::kSetParameter:
        keys = {"name", "value"};
        break;
      case CommandKind::kRotate:
        keys = {"axis",         "angle_deg",    "angle_rad",  "max_step_deg",
                "max_step_rad", "finger_model", "closed_loop"};
        break;
      case CommandKind::kTranslate:
        keys = {"displacement_m", "displacement_in", "finger_model"};
        break;
      case CommandKind::kAcquire:
      case CommandKind::kCalibrate:
        keys = {"fingers"};
        break;
      case CommandKind::kSwitchFace:
        keys = {"finger", "to_face", "bracket_in", "bracket_m"};
        break;
      default:
        break;
    }
  }
  keys.insert(keys.end(), {"at_s", "when_state", "after", "timeout_s"});
  if (!s.is_wait) keys.push_back("expect");
  return keys;
}

// When the step is sent (at most one trigger), its timeout and the ack it expects.
void ReadTrigger(const Field& o, ScenarioStep* s) {
  int triggers = 0;
  if (const auto f = o.Find("at_s")) {
    s->trigger = StepTrigger::kAtTime;
    s->at_s = f->NumberIn(0.0, 1e6);
    ++triggers;
  }
  if (const auto f = o.Find("when_state")) {
    s->trigger = StepTrigger::kWhenState;
    s->when_state = ParseState(*f);
    ++triggers;
  }
  if (const auto f = o.Find("after")) {
    f->OneOf({"previous"});
    ++triggers;
  }
  if (triggers > 1) o.Fail("give at most one of at_s, when_state, after");
  if (const auto f = o.Find("timeout_s")) s->timeout_s = f->NumberIn(1e-3, 1e6);
  if (const auto f = o.Find("expect"))
    s->expect_rejected = f->OneOf({"accepted", "rejected"}) == "rejected";
}

void ReadMove(const Field& o, control::Command* c) {
  c->joints = ReadBenchJoints(o, "joints");
  if (const auto f = o.Find("fingers")) c->finger_mask = ReadFingers(*f, 1);
}

// The hand (the seed ran most trials with 1, 3, 4); calibrate: the fingers that touch.
void ReadHand(const Field& o, control::Command* c) {
  if (const auto f = o.Find("fingers")) {
    if (!f->IsSequence()) f->Fail("expected a list of finger numbers, e.g. [1, 3, 4]");
    c->finger_mask = ReadFingers(*f, c->kind == CommandKind::kAcquire ? 3 : 1);
  }
}

// The finger model a rotation or translation plans with (default CF).
void ReadFingerModel(const Field& o, control::Command* c) {
  const std::string model =
      o.Has("finger_model") ? o["finger_model"].OneOf({"PCwF", "SF", "CF"}) : "CF";
  c->rotate.finger_model = model == "PCwF" ? control::FingerModelCode::kPcwf
                           : model == "SF" ? control::FingerModelCode::kSf
                                           : control::FingerModelCode::kCf;
}

// One fixed-point rotation of the held object (docs/interfaces.md).
void ReadRotate(const Field& o, control::Command* c) {
  const auto a = o["axis"].Numbers<3>();
  const Vector3 axis(a[0], a[1], a[2]);
  if (!(axis.norm() > 1e-9)) o["axis"].Fail("axis must have nonzero length");
  c->rotate.axis_unit = axis.normalized();
  c->rotate.angle_rad = config::ReadAngle(o, "angle");
  c->rotate.max_step_rad = (o.Has("max_step_deg") || o.Has("max_step_rad"))
                               ? config::ReadAngle(o, "max_step")
                               : std::abs(c->rotate.angle_rad);
  if (const auto f = o.Find("closed_loop")) c->rotate.closed_loop = f->Bool();
  ReadFingerModel(o, c);
}

// One finger over an edge onto the next face of the held cube (seed 6.3.2).
void ReadSwitchFace(const Field& o, control::Command* c) {
  const Field f = o["finger"];
  const int n = static_cast<int>(f.NumberIn(1, 4));
  if (f.Number() != n) f.Fail("expected a finger number 1..4");
  c->finger_mask = static_cast<std::uint8_t>(1u << (n - 1));
  const Field t = o["to_face"];
  const int face = static_cast<int>(t.NumberIn(1, 6));
  if (t.Number() != face) t.Fail("expected a face number 1..6 (planning/cube.h)");
  c->to_face = static_cast<std::uint8_t>(face);
  // The Lie-bracket motion along the edge on each face beside the switch
  // (seed Figs. 6.16-6.17), palm frame; the comms layer's limit.
  if (o.Has("bracket_in") || o.Has("bracket_m")) {
    c->displacement_m = config::ReadLength3(o, "bracket");
    const double limit = comms::CommandLimits{}.max_face_bracket_m;
    if (!c->displacement_m.allFinite() || c->displacement_m.norm() > limit)
      o[o.Has("bracket_in") ? "bracket_in" : "bracket_m"].Fail(
          "must be finite and at most " + std::to_string(units::MetresToInches(limit)) +
          " in long");
  }
}

// One fixed-point translation of the held object, in the palm frame.
void ReadTranslate(const Field& o, control::Command* c) {
  c->displacement_m = config::ReadLength3(o, "displacement");
  if (!c->displacement_m.allFinite()) o.Fail("displacement must be finite");
  ReadFingerModel(o, c);
}

void ReadSetParameter(const Field& o, control::Command* c) {
  const std::string n = o["name"].String();
  if (n.empty() || n.size() + 1 > c->name.size())
    o["name"].Fail("must have 1 to " + std::to_string(c->name.size() - 1) + " characters");
  std::copy(n.begin(), n.end(), c->name.begin());
  // Modes by name, as in tactusd.yaml; the wire carries the name's index.
  using M = control::ManipulateConfig;
  const Field v = o["value"];
  if (n == "reconfigure")
    c->value =
        static_cast<double>(v.IndexOf({M::kReconfigureNames.begin(), M::kReconfigureNames.end()}));
  else if (n == "roll_together")
    c->value =
        static_cast<double>(v.IndexOf({M::kRollGroupNames.begin(), M::kRollGroupNames.end()}));
  else
    c->value = v.Number();
}

// The options of the step's own kind.
void ReadCommandOptions(const Field& o, control::Command* c) {
  using Reader = void (*)(const Field&, control::Command*);
  constexpr std::pair<CommandKind, Reader> kReaders[] = {
      {CommandKind::kMove, ReadMove},
      {CommandKind::kAcquire, ReadHand},
      {CommandKind::kCalibrate, ReadHand},
      {CommandKind::kRotate, ReadRotate},
      {CommandKind::kSwitchFace, ReadSwitchFace},
      {CommandKind::kTranslate, ReadTranslate},
      {CommandKind::kSetParameter, ReadSetParameter}};
  for (const auto& [kind, read] : kReaders)
    if (kind == c->kind) read(o, c);
}

ScenarioStep ReadStep(const Field& item) {
  ScenarioStep s;
  s.line = LineOf(item);
  const std::optional<Field> opts = ReadStepCommand(item, &s);
  if (!opts) return s;
  const Field& o = *opts;
  CheckKeys(o, StepKeys(s));
  ReadTrigger(o, &s);
  if (s.is_wait) s.duration_s = o["duration_s"].NumberIn(0.0, 1e6);
  ReadCommandOptions(o, &s.command);
  return s;
}

// sim: the bench's overrides and the fixed encoder errors.
void ReadSimOverrides(const Field& sim, Scenario* sc) {
  CheckKeys(
      sim, {"pad_noise_sigma_v", "pad_noise_sigma_mv", "zero_offset_error_deg",
            "zero_offset_error_rad", "finger_type", "oracle_zero_offset_fraction", "object_yaw_deg",
            "object_yaw_rad", "object_mass_kg", "object_stiffness_n_m", "ode_stepper",
            "pad_profile", "link_collisions", "object_radius_m", "object_radius_in",
            "object_half_extents_m", "object_half_extents_in", "object_friction"});
  if (sim.Has("object_radius_m") || sim.Has("object_radius_in")) {
    sc->object_radius_m = config::ReadLength(sim, "object_radius");
    if (!(*sc->object_radius_m >= 0.02 && *sc->object_radius_m <= 0.25))
      sim.Fail("object_radius: must be within [0.02, 0.25] m, got " +
               std::to_string(*sc->object_radius_m) + " m");
  }
  if (sim.Has("object_half_extents_m") || sim.Has("object_half_extents_in")) {
    sc->object_half_extents_m = config::ReadLength3(sim, "object_half_extents");
    if (!(sc->object_half_extents_m->minCoeff() >= 0.01 &&
          sc->object_half_extents_m->maxCoeff() <= 0.25))
      sim.Fail("object_half_extents: each must be within [0.01, 0.25] m");
  }
  if (const auto f = sim.Find("object_friction")) sc->object_friction = f->NumberIn(0.05, 3.0);
  if (const auto f = sim.Find("pad_profile")) sc->pad_profile = f->String();
  if (const auto f = sim.Find("link_collisions")) sc->link_collisions = f->Bool();
  if (const auto f = sim.Find("object_mass_kg")) sc->object_mass_kg = f->NumberIn(0.01, 20.0);
  if (const auto f = sim.Find("object_stiffness_n_m"))
    sc->object_stiffness_n_m = f->NumberIn(100.0, 1.0e7);
  if (const auto q = config::FindQuantity(sim, "object_yaw", {config::kAngleUnits})) {
    const double yaw = q->to_si * q->field.Number();
    if (!(std::abs(yaw) <= std::numbers::pi))
      q->field.Fail("must be within ±180 deg, got " + std::to_string(yaw) + " rad");
    sc->object_yaw_rad = yaw;
  }
  if (const auto f = sim.Find("finger_type")) sc->finger_type = f->OneOf({"compliant", "rigid"});
  if (const auto f = sim.Find("ode_stepper"))
    sc->ode_stepper = f->OneOf({"quick", "exact"}) == "exact" ? sim::OdeStepper::kExact
                                                              : sim::OdeStepper::kQuick;
  if (const auto f = sim.Find("oracle_zero_offset_fraction"))
    sc->oracle_zero_offset_fraction = f->NumberIn(0.0, 1.0);
  if (const auto q = config::FindQuantity(sim, "pad_noise_sigma", {config::kVoltageUnits})) {
    sc->pad_noise_sigma_v = q->to_si * q->field.Number();
    if (!(*sc->pad_noise_sigma_v >= 0.0 && *sc->pad_noise_sigma_v <= 1.0))
      q->field.Fail("must be in [0, 1] V, got " + std::to_string(*sc->pad_noise_sigma_v) + " V");
  }
  if (config::FindQuantity(sim, "zero_offset_error", {config::kAngleUnits})) {
    sc->zero_offset_error_rad = ReadBenchJoints(sim, "zero_offset_error");
    const auto q = config::FindQuantity(sim, "zero_offset_error", {config::kAngleUnits});
    for (const auto& arm : sc->zero_offset_error_rad)
      for (int j = 0; j < 6; ++j)
        if (std::abs(arm[j]) > 0.5)  // 28.6°: past any plausible homing error
          q->field.Fail("each error must be within ±0.5 rad (28.6 deg), got " +
                        std::to_string(arm[j]) + " rad");
  }
}

// perturb: random calibration error and sensor noise, drawn from the seed (docs/scenarios.md).
void ReadPerturb(const Field& per, Scenario* sc) {
  CheckKeys(per, {"zero_offset_deg", "zero_offset_rad", "pad_noise_sigma_v", "pad_noise_sigma_mv"});
  if (const auto q = config::FindQuantity(per, "zero_offset", {config::kAngleUnits})) {
    const double bound = q->to_si * q->field.Number();
    if (!(bound >= 0.0 && bound <= 0.1))  // 5.7°: a homing error, not a different robot
      q->field.Fail("must be in [0, 0.1] rad ([0, 5.73] deg), got " + std::to_string(bound) +
                    " rad");
    sc->perturb_zero_offset_rad = bound;
  }
  if (const auto q = config::FindQuantity(per, "pad_noise_sigma", {config::kVoltageUnits})) {
    if (sc->pad_noise_sigma_v)
      q->field.Fail("pad noise is given in sim: already; give it in one place");
    const double sigma = q->to_si * q->field.Number();
    if (!(sigma >= 0.0 && sigma <= 1.0))
      q->field.Fail("must be in [0, 1] V, got " + std::to_string(sigma) + " V");
    sc->pad_noise_sigma_v = sigma;
  }
}

void ReadSuccess(const Field& suc, Scenario::Success* success) {
  CheckKeys(suc, {"completed", "not_dropped", "max_error_deg", "max_error_rad"});
  if (const auto f = suc.Find("completed")) success->completed = f->Bool();
  if (const auto f = suc.Find("not_dropped")) success->not_dropped = f->Bool();
  if (const auto q = config::FindQuantity(suc, "max_error", {config::kAngleUnits})) {
    success->max_error_rad = q->to_si * q->field.Number();
    if (!(success->max_error_rad >= 0.0))
      q->field.Fail("must be >= 0, got " + std::to_string(success->max_error_rad));
  }
}

// report: the measurement axis, the drop cues and the CSV's spacing.
void ReadReport(const Field& rep, Scenario* sc) {
  CheckKeys(rep, {"rotation_axis", "drop_below_m", "drop_below_in", "drop_below_lifted_m",
                  "drop_below_lifted_in", "drop_min_fingers", "drop_grace_s", "csv_period_s"});
  if (config::FindQuantity(rep, "drop_below_lifted", {config::kLengthUnits})) {
    sc->drop_below_lifted_m = config::ReadLength(rep, "drop_below_lifted");
    if (!(sc->drop_below_lifted_m > 0.0))
      rep.Fail("drop_below_lifted must be > 0, got " + std::to_string(sc->drop_below_lifted_m));
  }
  if (const auto f = rep.Find("drop_min_fingers"))
    sc->drop_min_fingers = static_cast<int>(f->NumberIn(1, 4));
  if (const auto f = rep.Find("rotation_axis")) {
    const auto a = f->Numbers<3>();
    const Vector3 v(a[0], a[1], a[2]);
    if (!(v.norm() > 1e-9)) f->Fail("axis must have nonzero length");
    sc->rotation_axis_P = v.normalized();
  }
  if (config::FindQuantity(rep, "drop_below", {config::kLengthUnits}))
    sc->drop_below_m = config::ReadLength(rep, "drop_below");
  if (const auto f = rep.Find("drop_grace_s")) sc->drop_grace_s = f->NumberIn(0.0, 10.0);
  if (const auto f = rep.Find("csv_period_s")) sc->csv_period_s = f->NumberIn(1e-4, 10.0);
}

void ReadLimits(const Field& lim, Scenario* sc) {
  CheckKeys(lim, {"max_time_s", "heartbeat_period_s", "settle_s"});
  if (const auto f = lim.Find("max_time_s")) sc->max_time_s = f->NumberIn(1e-3, 1e6);
  if (const auto f = lim.Find("heartbeat_period_s"))
    sc->heartbeat_period_s = f->NumberIn(1e-3, 10.0);
  if (const auto f = lim.Find("settle_s")) sc->settle_s = f->NumberIn(0.0, 60.0);
}

}  // namespace

Scenario LoadScenario(const std::string& path) {
  const Field root = Field::LoadFile(path);
  CheckKeys(root, {"name", "description", "daemon_config", "object", "grasp", "seed",
                   "cube_orientation", "sim", "perturb", "report", "success", "limits", "steps"});
  Scenario sc;
  sc.file = path;
  sc.name = root["name"].String();
  if (const auto f = root.Find("description")) sc.description = f->String();
  {
    const Field f = root["daemon_config"];
    const auto p = (std::filesystem::path(path).parent_path() / f.String()).lexically_normal();
    if (!std::filesystem::exists(p)) f.Fail("file '" + p.string() + "' does not exist");
    sc.daemon_config_file = p.string();
  }
  if (const auto f = root.Find("object"))
    sc.object = static_cast<AcquireObject>(
        f->IndexOf({kAcquireObjectNames.begin(), kAcquireObjectNames.end()}));
  if (const auto f = root.Find("grasp")) {
    sc.grasp = f->String();  // the daemon checks it against the bench's acquisitions
    if (sc.grasp.empty()) f->Fail("must name an acquisition of the bench, got ''");
  }
  if (const auto f = root.Find("seed"))
    sc.seed = static_cast<std::uint64_t>(f->NumberIn(0, 9.0e15));
  if (const auto f = root.Find("cube_orientation"))
    sc.cube_orientation = f->OneOf({"touch", "dead_reckoning"}) == "touch"
                              ? planning::CubeOrientationOptions::Source::kTouch
                              : planning::CubeOrientationOptions::Source::kDeadReckoning;

  if (const auto sim = root.Find("sim")) ReadSimOverrides(*sim, &sc);
  if (const auto per = root.Find("perturb")) ReadPerturb(*per, &sc);
  if (const auto suc = root.Find("success")) ReadSuccess(*suc, &sc.success);
  if (const auto rep = root.Find("report")) ReadReport(*rep, &sc);
  if (const auto lim = root.Find("limits")) ReadLimits(*lim, &sc);
  const Field steps = root["steps"];
  if (!steps.IsSequence() || steps.Size() == 0) steps.Fail("expected a non-empty list of steps");
  for (std::size_t i = 0; i < steps.Size(); ++i) sc.steps.push_back(ReadStep(steps.At(i)));
  return sc;
}

}  // namespace tactus::app
