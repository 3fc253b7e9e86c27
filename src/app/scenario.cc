// The scenario runner: tactusd in lockstep, driven over memq:// LCM as a
// client would drive it, measured from the simulated bench's ground truth
// (docs/scenarios.md). The parts are in scenario_run.h.
#include "tactus/app/scenario.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "scenario_run.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

// What the daemon reports at the end of the run.
void CollectDaemonReport(const ScenarioRig& rig, ScenarioResult* r) {
  const Daemon& daemon = rig.daemon();
  r->sim_time_s = daemon.time_s();
  r->ticks = daemon.tick();
  r->final_state = daemon.state();
  r->faults = daemon.supervisor().faults();
  r->ode_messages = rig.bench().ode_message_count();
  r->loop = control::Summarize(daemon.loop_stats());
  const Daemon::CalibrationReport calibration = daemon.calibration();
  r->controller_zero_offsets_rad = calibration.applied_rad;
  r->calibrations = calibration.runs;
  r->reconfigurations = daemon.supervisor().reconfigurations();
  const contact::GraspComplianceFit& fit = daemon.supervisor().compliance_fit();
  r->compliance_used_m_per_v = daemon.supervisor().object_compliance_m_per_v();
  r->compliance_measured = fit.valid();
  r->compliance_measured_m_per_v = fit.compliance_m_per_v();
  r->compliance_samples = fit.samples();
  r->compliance_seed_index_per_v = fit.seed_index_per_v();
}

// `--lcmlog FILE`: every message on the run's channels, written as lcm-logger writes what it
// hears on udpm (a lockstep run talks over memq://, which no logger can hear), each stamped
// with the run's sim time in µs (lockstep has no wall clock). The handlers own the file, so
// the messages of the rig's last steps are written too; it closes with the node.
struct LcmLogRecorder {
  struct File {
    explicit File(const std::string& path) : log(path, "w") {}
    lcm::LogFile log;
    std::uint64_t messages = 0;
  };
  std::shared_ptr<File> file;

  LcmLogRecorder(const std::string& path, ScenarioRig& rig) {
    if (path.empty()) return;
    file = std::make_shared<File>(path);
    if (!file->log.good()) throw Error("cannot write the LCM log " + path);
    const comms::Channels& ch = rig.daemon().channels();
    const Daemon* daemon = &rig.daemon();
    for (const std::string& name : {ch.command, ch.ack, ch.status, ch.event, ch.trajectory,
                                    ch.object, ch.skill, ch.sim_truth})
      rig.node().Subscribe(name, [f = file, name, daemon](const void* data, std::size_t size) {
        lcm::LogEvent e{};
        e.timestamp = std::llround(daemon->time_s() * 1e6);
        e.channel = name;
        e.datalen = static_cast<std::int32_t>(size);
        e.data = const_cast<void*>(data);
        if (f->log.writeEvent(&e) == 0) ++f->messages;
      });
  }
  std::uint64_t messages() const { return file ? file->messages : 0; }
};

// `--live URL`: every message on the run's channels republished on a second LCM (UDP
// multicast, for tactus-view and lcm-spy), and the lockstep run held back to `rate` times
// real time: the run itself stays the lockstep run, tick for tick (a viewer only listens).
class LiveRelay {
 public:
  LiveRelay(const std::string& url, double rate, ScenarioRig& rig) : rate_(rate) {
    if (url.empty()) return;
    if (!(rate > 0.0) || !std::isfinite(rate))
      throw InvalidArgument("--live-rate must be > 0, got " + std::to_string(rate));
    lcm_ = std::make_shared<lcm::LCM>(url);
    if (!lcm_->good()) throw Error("cannot start LCM on " + url + " for --live");
    const comms::Channels& ch = rig.daemon().channels();
    for (const std::string& name : {ch.command, ch.ack, ch.status, ch.event, ch.trajectory,
                                    ch.object, ch.skill, ch.sim_truth})
      rig.node().Subscribe(name, [out = lcm_, name](const void* data, std::size_t size) {
        out->publish(name, data, static_cast<unsigned>(size));
      });
    start_ = std::chrono::steady_clock::now();
  }
  // After a tick at sim time t_s: wait until the wall clock has caught up with it.
  void Pace(double t_s) const {
    if (!lcm_) return;
    std::this_thread::sleep_until(start_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                               std::chrono::duration<double>(t_s / rate_)));
  }

 private:
  std::shared_ptr<lcm::LCM> lcm_;
  double rate_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void JudgeSuccess(const Scenario& sc, ScenarioResult* r) {
  r->success = true;
  auto unmet = [&](const std::string& why) {
    r->success = false;
    r->success_detail += (r->success_detail.empty() ? "" : "; ") + why;
  };
  if (sc.success.completed && r->outcome != "completed") unmet("outcome " + r->outcome);
  if (sc.success.not_dropped && r->dropped) unmet("dropped (" + r->drop_cause + ")");
  for (const auto& o : r->face_switches)
    if (!o.completed)
      unmet("finger " + std::to_string(o.finger) + " is on face " + std::to_string(o.final_face) +
            ", not face " + std::to_string(o.to_face));
  if (r->rotation_error_rad && !(std::abs(*r->rotation_error_rad) <= sc.success.max_error_rad))
    unmet("rotation error " + std::to_string(*r->rotation_error_rad) + " rad over " +
          std::to_string(sc.success.max_error_rad) + " rad");
}

ScenarioResult RunScenario(const Scenario& sc, const ScenarioOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  ScenarioRig rig(sc);
  const LcmLogRecorder lcmlog(options.lcmlog_path, rig);
  const LiveRelay live(options.live_url, options.live_rate, rig);
  ScenarioDriver driver(sc, options, &rig);
  TrajectoryCsv csv(options.csv_path, sc.csv_period_s, rig.period_s());
  ScenarioProbes probes(sc, rig.model(), rig.bench().truth(), rig.period_s());

  driver.Start();
  while (driver.BeforeTick()) {
    if (const auto sent = driver.just_sent()) probes.OnSent(sc.steps[*sent], rig.bench().truth());
    rig.daemon().StepLockstep();
    driver.AfterTick();
    const double t_s = rig.daemon().time_s();
    if (probes.Observe(sc, t_s, rig.bench().truth(), rig.daemon(), driver))
      driver.Progress(t_s, "object dropped: " + probes.drop().result().reason);
    csv.Observe(rig.daemon());
    live.Pace(t_s);
  }

  ScenarioResult r;
  r.seed = rig.config().seed;
  r.zero_offsets_rad = rig.zero_offsets_rad();
  r.csv_file = csv.file();
  r.lcmlog_file = options.lcmlog_path;
  r.lcmlog_messages = lcmlog.messages();
  driver.Finish(&r);
  probes.Finish(sc, rig.daemon(), rig.bench().truth(), &r);
  JudgeSuccess(sc, &r);
  CollectDaemonReport(rig, &r);
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.json = BuildSummaryJson(sc, rig, probes, r);
  return r;
}

}  // namespace tactus::app
