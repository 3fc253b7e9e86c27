#include "tactus/app/daemon.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include <tactus_lcm/command_ack_t.hpp>
#include <tactus_lcm/event_t.hpp>
#include <tactus_lcm/status_t.hpp>

#include "daemon_build.h"
#include "tactus/app/daemon_log.h"
#include "tactus/comms/wire.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

using control::kFingers;
using control::SupervisorState;

std::int64_t WallMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int64_t SteadyNanos() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The arms are at rest, or will be without another command: neither moving
// nor stopping.
bool AtRest(SupervisorState s) {
  return s != SupervisorState::kMoving && s != SupervisorState::kStopping;
}

// The haptics layer's pad state as the kernel's health check needs it.
control::PadCondition PadConditionOf(haptics::PadState s) {
  switch (s) {
    case haptics::PadState::kUnloaded: return control::PadCondition::kUnloaded;
    case haptics::PadState::kLoaded: return control::PadCondition::kLoaded;
    case haptics::PadState::kSaturated: return control::PadCondition::kSaturated;
    case haptics::PadState::kDead: return control::PadCondition::kDead;
    case haptics::PadState::kFault: return control::PadCondition::kImplausible;
  }
  return control::PadCondition::kImplausible;
}

}  // namespace

Daemon::Daemon(const DaemonConfig& config, std::shared_ptr<comms::LcmNode> node,
               const sim::SimModel* sim_model)
    : config_(config),
      node_(std::move(node)),
      channels_(comms::Channels::WithPrefix(config.lcm.channel_prefix)),
      bench_(LoadControllerBench(config)),
      map_(board::AxisMap::LoadFile(config.boards_file)),
      haptics_(LoadFingertips(config)),
      period_s_(1.0 / config.control.rate_hz),
      backend_(config, period_s_, sim_model),
      streamer_(std::make_unique<control::ContourStreamer>(config_.streamer, map_, bench_.drive)),
      planner_(std::make_unique<control::MovePlanner>(config_.planner, *streamer_, config_.streamer,
                                                      bench_.drive)) {
  const ManipulationFiles files = LoadManipulationFiles(config_);
  const Acquisition acquisition = ResolveAcquisition(config_, bench_);
  const HeldObject held = HeldObjectFor(config_, acquisition, files);
  const control::SupervisorConfig sc = SupervisorConfigFor(config_, bench_, acquisition);
  supervisor_ = std::make_unique<control::Supervisor>(sc, streamer_.get(), &map_, &bench_.drive,
                                                      backend_.boards());
  if (config_.acquire.close) {
    const AcquireSettings& a = config_.acquire;
    SlipController slip = LoadSlipController(
        a.ControllerFileFor(acquisition.grasp, AcquireObjectName(a.object)));
    supervisor_->SetAcquisition(AcquireConfigFor(config_, bench_, acquisition, held, slip));
    slip_ = std::move(slip.controller);
    slip_ws_ = std::move(slip.workspace);
    supervisor_->SetCalibration(
        CalibrationRoutineFor(config_, bench_, files.manip.ball_radius_m, sc.acquire));
  }
  supervisor_->SetManipulation(held.WithRegraspPolicy(config_.manipulate));
  planner_service_ = std::make_unique<PlannerService>(
      PlannerPartsFor(config_, bench_, *streamer_, *planner_, haptics_, files, held));
  plan_requests_ = &supervisor_->plan_requests();
  retired_plans_ = &supervisor_->retired_plans();
  events_ = &supervisor_->events();
  PrimeSupervisor();
  node_->Subscribe(channels_.command,
                   [this](const void* d, std::size_t n) { OnCommandBytes(d, n); });
}

// The board backend stops its I/O threads before its boards go.
Daemon::~Daemon() = default;

void Daemon::PrimeSupervisor() {
  // The boards' first records, so that a command in the very first tick
  // already knows where the arms are.
  control::Supervisor::Records records{};
  const control::Supervisor::Boards& boards = backend_.boards();
  for (std::size_t b = 0; b < boards.size(); ++b)
    if (!boards[b]->ReadRecord(records[b]).ok())
      throw Error("board " + std::to_string(b + 1) + " does not answer at start-up");
  supervisor_->Tick(0.0, records);
}

void Daemon::PublishAck(std::int64_t client, std::int64_t seq, std::int8_t kind,
                        const comms::Verdict& v) {
  node_->Publish(channels_.ack, comms::MakeAck(client, seq, kind, v, WallMicros()));
}

// Comms thread: decode (guarded), check, sequence, queue for the control thread.
void Daemon::OnCommandBytes(const void* data, std::size_t size) {
  tactus_lcm::command_t wire{};
  if (comms::DecodeFixed(data, size, &wire) != comms::DecodeStatus::kOk) {
    ++decode_failures_;  // nothing decodable to answer
    return;
  }
  control::Command c;
  comms::Verdict v = comms::CheckCommand(wire, config_.commands, &c);
  c.received_ns = SteadyNanos();
  if (v.ok() && c.kind != control::CommandKind::kEStop) {
    const control::RejectCode code =
        sequences_.Check(c.client_id, c.seq, static_cast<double>(c.received_ns) * 1e-9,
                         lease_client_.load(std::memory_order_relaxed));
    if (code != control::RejectCode::kNone) {
      v.code = code;
      std::snprintf(v.reason.data(), v.reason.size(), "%s (seq %lld)",
                    control::RejectCodeName(code), static_cast<long long>(c.seq));
    }
  }
  if (v.ok() && !commands_.TryPush(c)) {
    v.code = control::RejectCode::kBusy;
    std::snprintf(v.reason.data(), v.reason.size(), "%s", control::RejectCodeName(v.code));
  }
  if (!v.ok()) PublishAck(wire.client_id, wire.seq, wire.kind, v);
}

// Control thread: real-time safe.
void Daemon::ControlTick() {
  const double now = time_s();
  control::Supervisor::Records records{};
  int lost_board = -1;
  board::BoardStatus lost_why = board::BoardStatus::kOk;
  const bool lost = !ReadBoards(&records, &lost_board, &lost_why);
  if (lost) supervisor_->ReportBoardLost(now, lost_board, lost_why);
  ServeCommands(now);
  ServePlanReplies();
  if (!lost) supervisor_->Tick(now, records);
  PublishTouches();

  StatusPod pod;
  pod.tick = tick_;
  pod.time_s = now;
  pod.state = supervisor_->state();
  pod.faults = supervisor_->faults();
  pod.lease_client = supervisor_->lease_client();
  lease_client_.store(pod.lease_client, std::memory_order_relaxed);
  std::memcpy(pod.fault_text, supervisor_->fault_text(), sizeof pod.fault_text);
  ObservePads(records, lost, now, &pod);
  ObserveActivity(&pod);
  if (tick_ % 100 == 0)
    loop_summary_ = control::Summarize(loop_stats_);  // a few µs: not every tick
  pod.loop = loop_summary_;
  status_.Publish(pod);
  ++tick_;
  ticks_done_.store(tick_, std::memory_order_release);
}

// Every board's record, even after one fails; false when any failed (the first
// failed board and why in `board`, `why`).
bool Daemon::ReadBoards(control::Supervisor::Records* records, int* board,
                        board::BoardStatus* why) {
  bool all = true;
  const control::Supervisor::Boards& boards = backend_.boards();
  for (std::size_t b = 0; b < boards.size(); ++b) {
    const board::BoardResult r = boards[b]->ReadRecord((*records)[b]);
    if (r.ok()) continue;
    if (all) {
      *board = static_cast<int>(b);
      *why = r.status;
    }
    all = false;
  }
  return all;
}

void Daemon::ServeCommands(double now) {
  control::Command c;
  while (commands_.TryPop(&c)) {
    const control::RejectCode code = supervisor_->OnCommand(c, now);
    // Receipt (decoded on the comms thread) to action (the supervisor decided
    // and, for a stop, the streamer already ramps): what a client waits for.
    if (c.received_ns != 0) command_latency_.Record(SteadyNanos() - c.received_ns);
    acks_.TryPush({c.client_id, c.seq, static_cast<std::int8_t>(c.kind), code});
  }
}

void Daemon::ServePlanReplies() {
  control::PlanReply reply;
  while (plan_replies_.TryPop(&reply)) {
    // An estimate is applied only if the supervisor was still waiting for it
    // (it then goes to idle); one that comes after a hold or a stop is dropped.
    const bool waiting = supervisor_->state() == SupervisorState::kMoving;
    supervisor_->OnPlan(reply);
    if (reply.zero_offsets != nullptr && waiting && supervisor_->state() == SupervisorState::kIdle)
      ApplyZeroOffsets(*reply.zero_offsets);
  }
}

// The pads through the axis map, each fingertip read (allocation-free), and
// what the supervisor and the status need of them.
void Daemon::ObservePads(const control::Supervisor::Records& records, bool lost, double now,
                         StatusPod* pod) {
  board::BoardAnalogVolts volts{};
  for (std::size_t b = 0; b < records.size(); ++b)
    for (int ch = 0; ch < board::kAnalogCount; ++ch)
      volts[b][static_cast<std::size_t>(ch)] = records[b].analog_v(ch);
  board::BenchPadVolts pads{};
  map_.GatherPads(volts, pads);
  supervisor_->ObservePads(pads);
  std::array<double, kFingers> max_force{}, max_volts{};
  std::array<bool, kFingers> in_contact{}, at_edge{}, on_face{};
  control::BenchPadConditions conditions{};
  for (std::size_t f = 0; f < kFingers; ++f) {
    haptics::PadVolts v{};
    for (std::size_t p = 0; p < v.size(); ++p) v[p] = pads[f][p];
    haptics::FingertipReading reading;
    haptics::ReadFingertip(haptics_.fingers[f], v, &reading);
    for (std::size_t p = 0; p < v.size(); ++p) conditions[f][p] = PadConditionOf(reading.state[p]);
    max_force[f] = reading.max_force_n;
    max_volts[f] = reading.max_volts;
    in_contact[f] = reading.in_contact;
    at_edge[f] = reading.edge == haptics::EdgeState::kEdge;
    on_face[f] = reading.edge == haptics::EdgeState::kFace;
    pod->max_force_n[f] = reading.max_force_n;
    pod->in_contact[f] = reading.in_contact;
    pod->centroid_m[f][0] = reading.in_contact ? reading.centroid_m.x() : 0.0;
    pod->centroid_m[f][1] = reading.in_contact ? reading.centroid_m.y() : 0.0;
  }
  supervisor_->ObservePadVolts(max_volts);
  if (!lost) supervisor_->ObservePadHealth(conditions, now);
  if (!lost) supervisor_->ObserveContacts(in_contact, now);
  if (!lost) supervisor_->ObserveEdges(at_edge, on_face, now);
  if (!lost) supervisor_->ObserveForces(max_force, now);
  for (std::size_t f = 0; f < kFingers; ++f) {
    for (int j = 0; j < board::kJointsPerArm; ++j) {
      pod->joints[f][j] = supervisor_->joints()[f][j];
      pod->counts[f][j] = supervisor_->counts()[f][static_cast<std::size_t>(j)];
    }
    for (std::size_t p = 0; p < board::kPadsPerFinger; ++p) pod->pad_volts[f][p] = pads[f][p];
  }
}

// The supervisor's calibration touches for the planner's estimate, whenever
// their count changes. The supervisor asks for the estimate ticks after the
// last touch (the fingers return from the ball first), so the planner reads
// the complete set.
void Daemon::PublishTouches() {
  const int n = supervisor_->calibration_touch_count();
  if (n == touches_published_) return;
  CalibrationTouchesPod pod;
  pod.count = std::min(n, CalibrationTouchesPod::kMax);
  for (int i = 0; i < pod.count; ++i) {
    const control::CalibrationTouch& t = supervisor_->calibration_touch(i);
    pod.finger[i] = t.finger;
    for (int j = 0; j < board::kJointsPerArm; ++j) pod.q_rad[i][j] = t.q_rad[j];
  }
  touches_.Publish(pod);
  touches_published_ = n;
}

void Daemon::ApplyZeroOffsets(const control::BenchJoints& delta_rad) {
  // The supervisor waits for this reply with nothing streaming, and the
  // planner thread touches the drives only for a request the supervisor has
  // not sent yet: no copy is in use. Allocation-free.
  for (std::size_t a = 0; a < bench_.drive.size(); ++a)
    kinematics::ApplyJointZeroOffsets(&bench_.drive[a], delta_rad[a]);
  streamer_->SetDrives(bench_.drive);
  planner_->SetDrives(bench_.drive);
}

// Planner thread: the supervisor's requests through the planner service.
void Daemon::PlannerStep() {
  control::PlanRequest req;
  while (plan_requests_->TryPop(&req)) {
    const control::PlanReply reply = req.kind == control::CommandKind::kCalibrate
                                         ? planner_service_->Serve(req, CalibrationTouches())
                                         : planner_service_->Serve(req);
    while (!plan_replies_.TryPush(reply)) std::this_thread::yield();
    // The supervisor has it; this thread alone frees it (Retire, below), so it is read here
    // safely while it streams.
    if (reply.trajectory != nullptr && config_.lcm.publish_trajectories)
      PublishPlan(req, *reply.trajectory);
  }
  const control::BenchTrajectory* done = nullptr;
  while (retired_plans_->TryPop(&done)) planner_service_->Retire(done);
}

// Planner thread: a released plan on TACTUS_TRAJECTORY, chunked under the message cap. It
// encodes into its own buffer (LcmNode::Publish's is the comms thread's); LCM's publish
// itself is thread-safe. In real time the chunks are paced, one a millisecond, so that a
// receiver's socket buffer drains between them (a burst of a 2 MB plan overflows the
// default 208 KiB; docs/interfaces.md).
void Daemon::PublishPlan(const control::PlanRequest& req, const control::BenchTrajectory& plan) {
  const char* kind = req.roll_mask != 0 ? "reconfigure" : control::CommandKindName(req.kind);
  std::vector<unsigned char> bytes;
  for (const tactus_lcm::trajectory_t& m :
       comms::TrajectoryChunks(req.id, kind, plan, WallMicros())) {
    bytes.resize(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    node_->PublishBytes(channels_.trajectory, bytes.data(), bytes.size());
    if (config_.mode == RunMode::kRealtime && m.chunk + 1 < m.chunks)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::vector<kinematics::SphereTouch> Daemon::CalibrationTouches() const {
  std::vector<kinematics::SphereTouch> touches;
  CalibrationTouchesPod pod;
  if (!touches_.Read(&pod)) return touches;
  for (int i = 0; i < pod.count; ++i)
    touches.push_back({pod.finger[i], Eigen::Map<const JointVector>(pod.q_rad[i])});
  return touches;
}

planning::TouchedOrientation Daemon::TouchCubeNow() const {
  StatusPod pod;
  if (!status_.Read(&pod)) {
    planning::TouchedOrientation none;
    none.why = "no status yet";
    return none;
  }
  control::BenchJoints joints;
  board::BenchPadVolts pads{};
  for (std::size_t f = 0; f < kFingers; ++f) {
    joints[f] = Eigen::Map<const JointVector>(pod.joints[f]);
    for (std::size_t p = 0; p < board::kPadsPerFinger; ++p) pads[f][p] = pod.pad_volts[f][p];
  }
  return planner_service_->TouchCube(joints, pads);
}

void Daemon::PublishStatus(const StatusPod& pod) {
  tactus_lcm::status_t s{};
  s.utime = WallMicros();
  s.tick = pod.tick;
  s.sim_time = pod.time_s;
  s.state = static_cast<std::int8_t>(pod.state);
  comms::SetText(s.state_name, control::SupervisorStateName(pod.state));
  s.faults = static_cast<std::int32_t>(pod.faults);
  s.lease_client = pod.lease_client;
  comms::SetText(s.fault_text, pod.fault_text);
  for (std::size_t f = 0; f < kFingers; ++f) {
    for (int j = 0; j < board::kJointsPerArm; ++j) {
      s.joints[f][j] = pod.joints[f][j];
      s.motor_counts[f][j] = pod.counts[f][j];
    }
    for (int p = 0; p < board::kPadsPerFinger; ++p) s.pad_volts[f][p] = pod.pad_volts[f][p];
    s.max_force[f] = pod.max_force_n[f];
    s.in_contact[f] = pod.in_contact[f];
    // Contact location on the fingertip chart: arc length over r_f (docs/haptics.md).
    const double r_f = bench_.tip_radius_m[f];
    s.contact[f][0] = pod.centroid_m[f][0] / r_f;
    s.contact[f][1] = pod.centroid_m[f][1] / r_f;
  }
  s.loop_ticks = static_cast<std::int64_t>(pod.loop.ticks);
  s.loop_overruns = static_cast<std::int64_t>(pod.loop.overruns);
  s.wake_p50_ns = pod.loop.wake_p50_ns;
  s.wake_p99_ns = pod.loop.wake_p99_ns;
  s.wake_max_ns = pod.loop.wake_max_ns;
  s.compute_p50_ns = pod.loop.compute_p50_ns;
  s.compute_p99_ns = pod.loop.compute_p99_ns;
  s.compute_max_ns = pod.loop.compute_max_ns;
  node_->Publish(channels_.status, s);
  PublishStatusCompanions(pod, s.utime);
}

void Daemon::PublishEvents() {
  control::SupervisorEvent e;
  while (events_->TryPop(&e)) {
    tactus_lcm::event_t m{};
    m.utime = WallMicros();
    m.seq = ++event_seq_;
    m.sim_time = e.time_s;
    m.from_state = static_cast<std::int8_t>(e.from);
    m.to_state = static_cast<std::int8_t>(e.to);
    comms::SetText(m.text, e.text.data());
    node_->Publish(channels_.event, m);
    kDaemonLog.Write(log::Level::kInfo, e.time_s, e.text.data());
  }
}

void Daemon::CommsStep(int timeout_ms) {
  for (int i = 0; i < 64 && node_->Handle(i == 0 ? timeout_ms : 0) > 0; ++i) {
  }
  AckItem a;
  while (acks_.TryPop(&a)) {
    comms::Verdict v;
    v.code = a.code;
    std::snprintf(v.reason.data(), v.reason.size(), "%s", control::RejectCodeName(a.code));
    PublishAck(a.client_id, a.seq, a.kind, v);
  }
  PublishEvents();
  StatusPod pod;
  if (status_.Read(&pod) && pod.time_s >= next_status_s_) {
    PublishStatus(pod);
    // On a fixed schedule, so the rate is the configured one (from the time read, a late
    // read delayed every later status: 19.0 Hz at 20); a step more than a period late skips
    // rather than bursts.
    const double period = 1.0 / config_.lcm.status_rate_hz;
    next_status_s_ += period;
    if (next_status_s_ <= pod.time_s) next_status_s_ = pod.time_s + period;
  }
}

void Daemon::StepLockstep() {
  CommsStep(0);
  // Lockstep has no deadlines; it still measures what a tick costs.
  const auto start = std::chrono::steady_clock::now();
  ControlTick();
  loop_stats_.compute.Record(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start)
          .count());
  ++loop_stats_.ticks;
  PlannerStep();
  StepBoards();
}

void Daemon::RunLockstep(std::int64_t max_ticks, const std::atomic<bool>& stop) {
  for (std::int64_t k = 0; (max_ticks <= 0 || k < max_ticks) && !stop.load(); ++k) StepLockstep();
}

// Lockstep: the caller's thread is the control thread, so it may command the
// supervisor directly.
void Daemon::StopAndSettle(int max_ticks) {
  for (int k = 0; k < max_ticks; ++k) {
    const auto s = supervisor_->state();
    if (s == SupervisorState::kMoving) supervisor_->Hold(time_s(), "hold: the daemon is stopping");
    if (AtRest(s)) return;
    StepLockstep();
  }
}

void Daemon::RunRealtime(const std::atomic<bool>& stop, const std::function<void()>& ready,
                         const std::function<void()>& alive) {
  std::atomic<bool> stop_workers{false};
  std::atomic<bool> settle{false};
  std::atomic<bool> realtime_applied{false};
  std::thread control([&] {
    rt_report_ = control::ApplyRealtime(config_.realtime);
    realtime_applied.store(true, std::memory_order_release);
    control::PeriodicTimer timer(static_cast<std::int64_t>(period_s_ * 1e9),
                                 config_.control.overrun);
    timer.Start();
    while (!stop_workers.load(std::memory_order_acquire)) {
      const bool ok = timer.Wait();
      timer.BeginTick();
      if (!ok) supervisor_->Hold(time_s(), "hold: control ticks overran their deadlines");
      if (settle.load(std::memory_order_acquire))
        supervisor_->Hold(time_s(), "hold: the daemon is stopping");
      ControlTick();
      StepBoards();
      if (tick_ % 100 == 99) loop_stats_ = timer.stats();  // ~8 KB copy: not every tick
    }
    loop_stats_ = timer.stats();
  });
  std::thread planner([&] {
    while (!stop_workers.load(std::memory_order_acquire)) {
      PlannerStep();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  // Ready once the OS has granted or refused the real-time settings, so that `ready` can
  // say which (realtime_report()).
  while (!realtime_applied.load(std::memory_order_acquire))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (ready) ready();
  std::int64_t last_ticks = 0;
  // At rest as the control thread last published it (the comms thread reads
  // the status snapshot, never the supervisor).
  auto settled = [this] {
    StatusPod pod;
    return status_.Read(&pod) && AtRest(pod.state);
  };
  // Waiting for commands at most half a status period: the status leaves within it.
  const int wait_ms =
      std::clamp(static_cast<int>(500.0 / config_.lcm.status_rate_hz), 1, 10);
  for (int grace = 0;;) {
    CommsStep(wait_ms);
    const std::int64_t t = ticks_done_.load(std::memory_order_acquire);
    if (t != last_ticks && alive) alive();  // the control loop made progress
    last_ticks = t;
    if (stop.load()) {
      settle.store(true, std::memory_order_release);  // SIGTERM: controlled stop first
      if (settled() || ++grace > 500) break;
    }
  }
  stop_workers.store(true, std::memory_order_release);
  control.join();
  planner.join();
  CommsStep(0);  // last acks and events
}

}  // namespace tactus::app
