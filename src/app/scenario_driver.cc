// The scenario's client: each step's command over memq:// LCM, heartbeats
// while a motion holds the lease, and each step judged from its ack, the
// supervisor's state and its timeout (docs/scenarios.md "Format").
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>

#include <tactus_lcm/command_ack_t.hpp>

#include "scenario_run.h"
#include "tactus/comms/command_codec.h"
#include "tactus/comms/wire.h"

namespace tactus::app {
namespace {

using control::CommandKind;
using control::SupervisorState;

constexpr std::int64_t kScenarioClientId = 7001;  // any nonzero id; one client per run

const char* StateName(SupervisorState s) { return control::SupervisorStateName(s); }

// The planner's refusals that ended a motion: all of them less the refused
// rolls that the supervisor replaced by a regrasp (decision 49).
std::uint64_t UnrecoveredRefusals(const Daemon& daemon) {
  return daemon.plan_refusals() -
         static_cast<std::uint64_t>(daemon.supervisor().reconfigurations().rolls_refused);
}

bool Moving(SupervisorState s) {
  return s == SupervisorState::kMoving || s == SupervisorState::kStopping;
}

// A command that is not a motion is done once accepted and, for hold, e-stop
// and abort, once the supervisor is in the state it asks for.
bool ReachedItsState(CommandKind k, SupervisorState s) {
  switch (k) {
    case CommandKind::kHold:
      return s == SupervisorState::kHolding;
    case CommandKind::kEStop:
      return s == SupervisorState::kFault;
    case CommandKind::kAbort:
      return s == SupervisorState::kAborted;
    default:
      return true;  // enable, reset, set-parameter: done when accepted
  }
}

// A step's trigger: `ready` starts its timeout, `go` sends it.
struct Trigger {
  bool ready = false, go = false;
};
Trigger Evaluate(const ScenarioStep& st, bool prev_sent, bool prev_done, double now,
                 SupervisorState state) {
  switch (st.trigger) {
    case StepTrigger::kAfterPrevious:
      return {prev_done, prev_done};
    case StepTrigger::kAtTime:
      return {prev_sent && now >= st.at_s, prev_sent && now >= st.at_s};
    case StepTrigger::kWhenState:
      return {prev_sent, prev_sent && state == st.when_state};
  }
  return {};
}

}  // namespace

ScenarioDriver::ScenarioDriver(const Scenario& sc, const ScenarioOptions& options, ScenarioRig* rig)
    : sc_(&sc),
      options_(&options),
      rig_(rig),
      reports_(sc.steps.size()),
      run_(sc.steps.size()),
      last_state_(rig->daemon().state()),
      next_frame_s_(options.frame_period_s > 0.0 ? options.frame_period_s : -1.0) {
  for (std::size_t i = 0; i < sc.steps.size(); ++i) {
    reports_[i].name = sc.steps[i].name;
    reports_[i].line = sc.steps[i].line;
    reports_[i].result = "not-run";
  }
  rig->node().Subscribe(rig->daemon().channels().ack,
                        [this](const void* data, std::size_t size) { OnAck(data, size); });
}

void ScenarioDriver::OnAck(const void* data, std::size_t size) {
  tactus_lcm::command_ack_t a{};
  if (comms::DecodeFixed(data, size, &a) != comms::DecodeStatus::kOk ||
      a.client_id != kScenarioClientId)
    return;
  for (auto& s : reports_)
    if (s.seq == a.seq && !s.acked) {
      s.acked = true;
      s.accepted = a.accepted;
      s.code = a.code;
      s.reason = reinterpret_cast<const char*>(a.reason);
    }
}

std::int64_t ScenarioDriver::Publish(control::Command c) {
  c.client_id = kScenarioClientId;
  c.seq = ++seq_;
  // utime 0: reproducible bytes
  rig_->node().Publish(rig_->daemon().channels().command, comms::ToWire(c, 0));
  return c.seq;
}

// How far the run is, 0..1, by simulated time against the steps' budgets (a wait's
// duration, a command's timeout): a finished step counts whole, a step in flight by the
// skill's own progress where it tells (rotate: the completed steps' angle), else by the time
// since it was sent over its timeout.
double ScenarioDriver::Fraction(double now) const {
  const control::Supervisor::Activity a = rig_->daemon().supervisor().activity();
  double total = 0.0, done = 0.0;
  for (std::size_t i = 0; i < run_.size(); ++i) {
    const ScenarioStep& st = sc_->steps[i];
    double budget = st.is_wait ? st.duration_s : st.timeout_s;
    if (!(budget > 0.0) || !std::isfinite(budget)) budget = 1.0;
    total += budget;
    if (run_[i].finished) {
      done += budget;
    } else if (run_[i].sent) {
      double f = std::clamp((now - reports_[i].sent_s) / budget, 0.0, 1.0);
      if (!st.is_wait && a.of.progress >= 0.0 &&
          std::strcmp(a.skill, control::CommandKindName(st.command.kind)) == 0)
        f = std::min(a.of.progress, 1.0);
      done += f * budget;
    }
  }
  return total > 0.0 ? done / total : 1.0;
}

void ScenarioDriver::Progress(double t_s, const std::string& text) const {
  if (options_->progress == nullptr) return;
  const double p = Fraction(t_s);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  char head[96];
  int n = std::snprintf(head, sizeof head, "scenario: [%8.3f s] %3d%% ", t_s,
                        static_cast<int>(std::floor(100.0 * p)));
  // The time left at the wall-clock rate so far (an estimate: steps often end before
  // their timeouts).
  if (p > 0.01 && p < 1.0 && wall_s > 1.0 && n > 0) {
    const int eta_s = static_cast<int>(std::lround(wall_s * (1.0 - p) / p));
    std::snprintf(head + n, sizeof head - static_cast<std::size_t>(n), "(ETA %dm%02ds) ",
                  eta_s / 60, eta_s % 60);
  }
  *options_->progress << head << text << '\n';
}

void ScenarioDriver::KeyFrame(const std::string& label) const {
  if (options_->key_frame) options_->key_frame(label, rig_->daemon());
}

void ScenarioDriver::Start() {
  wall_start_ = std::chrono::steady_clock::now();
  last_line_ = wall_start_;
  Progress(0.0, "'" + sc_->name + "': " + std::to_string(sc_->steps.size()) + " steps, seed " +
                    std::to_string(rig_->config().seed) + ", object " +
                    AcquireObjectName(sc_->object));
  KeyFrame("start");
}

bool ScenarioDriver::BeforeTick() {
  just_sent_.reset();
  const Daemon& daemon = rig_->daemon();
  const double now = daemon.time_s();
  const SupervisorState state = daemon.state();
  if (state != last_state_) {
    Progress(now, std::string("state ") + StateName(last_state_) + " -> " + StateName(state));
    last_state_ = state;
    last_line_ = std::chrono::steady_clock::now();
  } else if (options_->progress != nullptr) {
    // A long motion is one state: a line every few seconds of wall time says what it does.
    const auto wall = std::chrono::steady_clock::now();
    if (wall - last_line_ >= std::chrono::seconds(5)) {
      const control::Supervisor::Activity a = daemon.supervisor().activity();
      Progress(now, std::string(*a.skill != '\0' ? a.skill : StateName(state)) +
                        (*a.of.phase != '\0' ? std::string(": ") + a.of.phase : ""));
      last_line_ = wall;
    }
  }
  JudgeInFlight(now, state);
  // Steps interrupted by a later one no longer block "after previous".
  if (outcome_.empty() && next_ < sc_->steps.size()) SendNextWhenDue(now, state);
  if (Over(now)) return false;
  Heartbeat(now);
  return true;
}

void ScenarioDriver::AfterTick() {
  if (next_frame_s_ > 0.0 && rig_->daemon().time_s() >= next_frame_s_) {
    char label[32];
    std::snprintf(label, sizeof label, "frame%04d", frame_index_++);
    KeyFrame(label);
    next_frame_s_ += options_->frame_period_s;
  }
}

std::optional<std::size_t> ScenarioDriver::InFlight(CommandKind kind) const {
  for (std::size_t i = 0; i < next_; ++i)
    if (!run_[i].finished && !sc_->steps[i].is_wait && sc_->steps[i].command.kind == kind) return i;
  return std::nullopt;
}

void ScenarioDriver::Finish(ScenarioResult* r) {
  if (outcome_.empty()) outcome_ = "completed";
  KeyFrame("end");
  r->outcome = std::move(outcome_);
  r->failed_step = failed_step_;
  r->reason = std::move(reason_);
  r->steps = std::move(reports_);
  r->heartbeats = heartbeats_;
}

// Completion of the steps in flight, until one fails.
void ScenarioDriver::JudgeInFlight(double now, SupervisorState state) {
  for (std::size_t i = 0; i < next_ && outcome_.empty(); ++i) {
    if (run_[i].finished) continue;
    JudgeStep(i, now, state);
    const ScenarioStep& st = sc_->steps[i];
    if (!run_[i].finished && now - run_[i].ready_s > st.timeout_s)
      Fail(i, "timeout", "not complete " + std::to_string(st.timeout_s) + " s after it was due",
           now);
  }
}

void ScenarioDriver::JudgeStep(std::size_t i, double now, SupervisorState state) {
  const ScenarioStep& st = sc_->steps[i];
  const StepReport& rep = reports_[i];
  if (st.is_wait) {
    if (now >= rep.sent_s + st.duration_s) Complete(i, now);
  } else if (!rep.acked) {
    return;
  } else if (!rep.accepted) {
    if (st.expect_rejected)
      Complete(i, now);
    else
      Fail(i, "failed", "refused (code " + std::to_string(rep.code) + "): " + rep.reason, now);
  } else if (st.expect_rejected) {
    Fail(i, "failed", "accepted, but the scenario expects a refusal", now);
  } else if (control::IsMotion(st.command.kind)) {
    JudgeMotion(i, now, state);
  } else if (ReachedItsState(st.command.kind, state)) {
    Complete(i, now);
  }
}

void ScenarioDriver::JudgeMotion(std::size_t i, double now, SupervisorState state) {
  StepRun& sr = run_[i];
  if (Moving(state)) sr.saw_motion = true;
  if (UnrecoveredRefusals(rig_->daemon()) > sr.refusals_at_send && i + 1 == next_ &&
      state == SupervisorState::kIdle) {
    Fail(i, "failed", "planning refused: " + rig_->daemon().last_plan_refusal(), now);
  } else if (sr.saw_motion && state == SupervisorState::kIdle) {
    Complete(i, now);
  } else if (sr.saw_motion && !Moving(state)) {
    if (i + 1 < next_) {  // a later step (hold, e-stop, ...) stopped it on purpose
      StepReport& rep = reports_[i];
      sr.finished = true;
      rep.completed_s = now;
      rep.result = "interrupted";
      rep.detail = std::string("ended in ") + StateName(state) + " after a later step";
    } else {
      Fail(i, "failed", std::string("motion ended in state ") + StateName(state), now);
    }
  }
}

void ScenarioDriver::Complete(std::size_t i, double now) {
  const ScenarioStep& st = sc_->steps[i];
  run_[i].finished = true;
  reports_[i].completed_s = now;
  reports_[i].result = "completed";
  Progress(now, "step " + std::to_string(i + 1) + " " + st.name + " completed");
  char label[64];
  std::snprintf(label, sizeof label, "step%02zu_%s", i + 1, st.name.c_str());
  KeyFrame(label);
}

// Ends step i as `result` (failed | timeout); the first such ends the run with it.
void ScenarioDriver::Fail(std::size_t i, const std::string& result, const std::string& why,
                          double t) {
  run_[i].finished = true;
  reports_[i].result = result;
  reports_[i].detail = why;
  if (!outcome_.empty()) return;
  outcome_ = result;
  failed_step_ = static_cast<int>(i);
  reason_ = "step " + std::to_string(i + 1) + " (" + sc_->steps[i].name + ", line " +
            std::to_string(sc_->steps[i].line) + "): " + why;
  Progress(t, outcome_ + ": " + reason_);
}

void ScenarioDriver::SendNextWhenDue(double now, SupervisorState state) {
  const ScenarioStep& st = sc_->steps[next_];
  const bool prev_sent = next_ == 0 || run_[next_ - 1].sent;
  const bool prev_done = next_ == 0 || run_[next_ - 1].finished;
  StepRun& sr = run_[next_];
  const Trigger trigger = Evaluate(st, prev_sent, prev_done, now, state);
  if (trigger.ready && sr.ready_s < 0) sr.ready_s = now;
  if (trigger.go) {
    Send(now);
  } else if (sr.ready_s >= 0 && now - sr.ready_s > st.timeout_s) {
    Fail(next_, "timeout",
         st.trigger == StepTrigger::kWhenState
             ? std::string("state ") + StateName(st.when_state) + " not reached in " +
                   std::to_string(st.timeout_s) + " s"
             : "not sent in time",
         now);
  }
}

void ScenarioDriver::Send(double now) {
  const ScenarioStep& st = sc_->steps[next_];
  StepReport& rep = reports_[next_];
  run_[next_].sent = true;
  run_[next_].refusals_at_send = UnrecoveredRefusals(rig_->daemon());
  just_sent_ = next_;
  rep.sent_s = now;
  if (!st.is_wait) rep.seq = Publish(st.command);
  Progress(now, "step " + std::to_string(next_ + 1) + "/" + std::to_string(sc_->steps.size()) +
                    " " + st.name +
                    (st.is_wait ? "" : " sent (seq " + std::to_string(rep.seq) + ")"));
  ++next_;
}

// All steps finished (or one failed) and settle_s run since, or max_time_s.
bool ScenarioDriver::Over(double now) {
  bool all_done = next_ == sc_->steps.size();
  for (std::size_t i = 0; i < next_; ++i) all_done = all_done && run_[i].finished;
  if (end_at_s_ < 0 && (all_done || !outcome_.empty())) end_at_s_ = now + sc_->settle_s;
  if (end_at_s_ >= 0 && now >= end_at_s_) return true;
  if (now >= sc_->max_time_s && outcome_.empty()) {
    std::size_t i = 0;
    while (i < sc_->steps.size() && run_[i].finished) ++i;
    Fail(std::min(i, sc_->steps.size() - 1), "timeout",
         "scenario max_time_s " + std::to_string(sc_->max_time_s) + " s reached", now);
    return true;
  }
  return false;
}

// A client holding a motion lease keeps it alive.
void ScenarioDriver::Heartbeat(double now) {
  bool motion_in_flight = false;
  for (std::size_t i = 0; i < next_; ++i)
    motion_in_flight |= !run_[i].finished && !sc_->steps[i].is_wait &&
                        control::IsMotion(sc_->steps[i].command.kind);
  if (motion_in_flight && outcome_.empty() && now >= next_heartbeat_s_) {
    control::Command hb;
    hb.kind = CommandKind::kHeartbeat;
    for (auto& q : hb.joints) q.setZero();  // defined bytes on the wire (only a move reads them)
    Publish(hb);
    ++heartbeats_;
    next_heartbeat_s_ = now + sc_->heartbeat_period_s;
  }
}

}  // namespace tactus::app
