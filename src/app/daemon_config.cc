#include "tactus/app/daemon_config.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "tactus/comms/udpm_receiver.h"
#include "tactus/config/section_reader.h"
#include "tactus/config/yaml.h"
#include "tactus/core/error.h"
#include "tactus/core/units.h"

namespace tactus::app {

const char* BackendName(BackendKind backend) { return config::EnumName(backend, kBackendNames); }
const char* RunModeName(RunMode mode) { return config::EnumName(mode, kRunModeNames); }
const char* AcquireObjectName(AcquireObject object) {
  return config::EnumName(object, kAcquireObjectNames);
}
std::optional<BackendKind> BackendFromName(std::string_view name) {
  return config::EnumFromName<BackendKind>(name, kBackendNames);
}
std::optional<RunMode> RunModeFromName(std::string_view name) {
  return config::EnumFromName<RunMode>(name, kRunModeNames);
}
std::optional<AcquireObject> AcquireObjectFromName(std::string_view name) {
  return config::EnumFromName<AcquireObject>(name, kAcquireObjectNames);
}

namespace {

using config::Field;
using config::kAngleUnits;
using config::kLengthUnits;
using config::Presence;
using config::SectionReader;

// Each section's fields, listed once (key, member, unit, range); the fields
// that need more (paths, lists, checks across fields) are read after the walk.

template <class V>
void VisitFields(V& v, CalibrationSettings& c) {
  v.Quantity("standoff", c.standoff_m, kLengthUnits);
  v.Quantity("transit", c.transit_m, kLengthUnits);
  v.Quantity("coarse_step", c.routine.coarse_step_m, kLengthUnits);
  v.Quantity("fine_step", c.routine.fine_step_m, kLengthUnits);
  v.Quantity("max_travel", c.routine.max_travel_m, kLengthUnits);
  v.Number("threshold_v", c.routine.threshold_v, {0.01, 9.0});
  v.Number("settle_s", c.routine.settle_s, {0.0, 5.0});
  v.Quantity("offset_sigma", c.prior.offset_sigma_rad, kAngleUnits);
  v.Quantity("centre_sigma", c.prior.centre_sigma_m, kLengthUnits);
  v.Quantity("distance_sigma", c.prior.distance_sigma_m, kLengthUnits);
  v.Quantity("touch_sigma", c.prior.touch_sigma_m, kLengthUnits);
  v.Count("max_iterations", c.max_iterations, {1, 1000});
  v.Quantity("max_rms_residual", c.max_rms_residual_m, kLengthUnits);
}

std::string Resolve(const std::string& base_file, const Field& f) {
  const auto p = (std::filesystem::path(base_file).parent_path() / f.String()).lexically_normal();
  if (!std::filesystem::exists(p)) f.Fail("file '" + p.string() + "' does not exist");
  return p.string();
}

// A path relative to `base_file` that need not exist yet (a file to write).
std::string ResolveOut(const std::string& base_file, const Field& f) {
  const std::string v = f.String();
  if (v.empty()) return v;
  const auto p = (std::filesystem::path(base_file).parent_path() / v).lexically_normal();
  if (!std::filesystem::is_directory(p.parent_path().empty() ? "." : p.parent_path()))
    f.Fail("directory '" + p.parent_path().string() + "' does not exist");
  return p.string();
}

constexpr double kMaxZeroOffsetRad = 0.1;  // 5.73°: far beyond a homing error

void ReadCalibration(const std::string& path, const Field& cal, CalibrationSettings* c) {
  if (const std::string load = cal["load"].String(); !load.empty()) {
    c->load_file = Resolve(path, cal["load"]);
    c->initial_offsets_rad = LoadZeroOffsetsFile(c->load_file);
  }
  c->save_file = ResolveOut(path, cal["save"]);
  c->ball_centre_P_m = config::ReadLength3(cal, "ball_centre");
  SectionReader reader(cal);
  VisitFields(reader, *c);
  if (!(c->standoff_m > 0.0 && c->standoff_m <= 0.0508)) cal.Fail("standoff must be in (0, 2] in");
  if (!(c->transit_m > c->standoff_m && c->transit_m <= 0.1016))
    cal.Fail("transit must exceed standoff and be at most 4 in");
  control::CalibrateConfig& r = c->routine;
  r.transit_back_m = c->transit_m - c->standoff_m;
  const double return_m = config::ReadLength(cal, "return");
  if (!(return_m >= c->transit_m && return_m <= 0.1524))
    cal.Fail("return must be at least transit and at most 6 in");
  r.return_back_m = return_m - c->standoff_m;
  if (!(r.coarse_step_m > 0.0 && r.coarse_step_m <= 0.00635))
    cal.Fail("coarse_step must be in (0, 0.25] in");
  if (!(r.fine_step_m > 0.0 && r.fine_step_m <= r.coarse_step_m))
    cal.Fail("fine_step must be positive and at most coarse_step");
  if (!(r.max_travel_m > r.coarse_step_m && r.max_travel_m <= 0.0762))
    cal.Fail("max_travel must exceed coarse_step and be at most 3 in");
  if (!(c->prior.offset_sigma_rad > 0.0 && c->prior.offset_sigma_rad <= kMaxZeroOffsetRad))
    cal.Fail("offset_sigma must be in (0, 5.73] degrees");
  if (!(c->prior.centre_sigma_m >= 0.0)) cal.Fail("centre_sigma must be >= 0 (0: held)");
  if (!(c->prior.distance_sigma_m >= 0.0)) cal.Fail("distance_sigma must be >= 0 (0: held)");
  if (!(c->prior.touch_sigma_m > 0.0)) cal.Fail("touch_sigma must be positive");
  if (!(c->max_rms_residual_m > 0.0)) cal.Fail("max_rms_residual must be positive");
  const Field touches = cal["touches_deg"];
  const auto max_touches = static_cast<std::size_t>(control::kMaxCalibrationTouches);
  if (!touches.IsSequence() || touches.Size() > max_touches)
    touches.Fail("expected a list of at most " + std::to_string(control::kMaxCalibrationTouches) +
                 " [azimuth, elevation, roll] triples");
  for (std::size_t k = 0; k < touches.Size(); ++k) {
    const auto t = touches.At(k).Numbers<3>();
    for (std::size_t i = 0; i < 3; ++i)
      if (!(std::abs(t[i]) <= 90.0)) touches.At(k).At(i).Fail("must be within +-90 degrees");
    c->touches_rad.emplace_back(units::DegreesToRadians(t[0]), units::DegreesToRadians(t[1]),
                                units::DegreesToRadians(t[2]));
  }
}

}  // namespace

kinematics::BenchZeroOffsets LoadZeroOffsetsFile(const std::string& path) {
  const Field root = Field::LoadFile(path);
  const auto q = config::FindQuantity(root, "zero_offsets", {config::kAngleUnits});
  if (!q) root.Fail("missing 'zero_offsets_rad' or 'zero_offsets_deg'");
  const std::vector<double> v = q->field.NumberList();
  if (v.size() != 24)
    q->field.Fail("expected 24 angles (arm by arm, joints 1..6), got " + std::to_string(v.size()));
  kinematics::BenchZeroOffsets out;
  for (std::size_t a = 0; a < 4; ++a)
    for (int j = 0; j < 6; ++j) {
      const std::size_t i = a * 6 + static_cast<std::size_t>(j);
      const double x = q->to_si * v[i];
      if (!(std::abs(x) <= kMaxZeroOffsetRad))
        q->field.At(i).Fail("arm " + std::to_string(a + 1) + " joint " + std::to_string(j + 1) +
                            ": a zero offset must be within +-5.73 degrees, got " +
                            std::to_string(x * 180.0 / 3.14159265358979323846) + " degrees");
      out[a][j] = x;
    }
  return out;
}

void SaveZeroOffsetsFile(const std::string& path, const kinematics::BenchZeroOffsets& offsets,
                         const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << "# Joint zero offsets, true - believed joint, arm by arm (joints 1..6); tactusd\n"
         "# applies them to its encoder zeros at start (config/tactusd.yaml calibration.load).\n"
         "zero_offsets_rad: [\n";
  char buf[64];
  for (std::size_t a = 0; a < offsets.size(); ++a) {
    out << "  ";
    for (int j = 0; j < 6; ++j) {
      std::snprintf(buf, sizeof buf, "%.17g%s", offsets[a][j],
                    a + 1 == offsets.size() && j == 5 ? "" : ", ");
      out << buf;
    }
    out << "   # arm " << a + 1 << '\n';
  }
  out << "]\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!(f << out.str())) throw Error("cannot write the calibration file '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);  // whole or not at all
}

namespace {

// The names the bench's `acquisition` entries give: each grasp and the
// object it grasps (the daemon's full check of the bench comes later).
std::vector<std::string> BenchGraspsAndObjects(const std::string& bench_file) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  const Field acq = Field::LoadFile(bench_file)["acquisition"];
  for (const std::string& grasp : acq.Keys()) {
    add(grasp);
    if (const auto o = acq[grasp].Find("object")) add(o->String());
  }
  return names;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The keys of a per-grasp map (`object: value`): each must name an object or
// a grasp of the bench's `acquisition` (`known`, read once for every map).
std::vector<std::string> GraspKeys(const Field& per, const std::string& value,
                                   const std::string& bench_file,
                                   std::optional<std::vector<std::string>>* known_cache) {
  if (!per.IsMap()) per.Fail("expected a map object or grasp: " + value);
  if (!*known_cache) *known_cache = BenchGraspsAndObjects(bench_file);
  const std::vector<std::string>& known = **known_cache;
  std::vector<std::string> keys = per.Keys();
  for (const std::string& key : keys)
    if (std::find(known.begin(), known.end(), key) == known.end())
      per[key].Fail("unknown object or grasp '" + key + "' (" + bench_file + " has " +
                    Joined(known) + ")");
  return keys;
}

template <class V>
void VisitFields(V& v, DaemonConfig& c) {
  v.Choice("backend", c.backend, kBackendNames);
  v.Count("seed", c.seed, {0, 9.0e15});
  v.Choice("mode", c.mode, kRunModeNames);
}

template <class V>
void VisitFields(V& v, ControlSettings& c) {
  v.Number("rate_hz", c.rate_hz, {10.0, 10000.0});
  v.Count("overrun_hold_after", c.overrun.hold_after, {1, 1e6});
}

template <class V>
void VisitFields(V& v, control::RealtimeConfig& r) {
  v.Flag("enable", r.enable);
  v.Count("priority", r.priority, {1, 99});
  v.Count("cpu", r.cpu, {-1, 1023});
  v.Flag("lock_memory", r.lock_memory);
}

template <class V>
void VisitFields(V& v, control::StreamerConfig& s) {
  v.Count("dt", s.dt_exponent, {1, 8});
  v.Count("buffer_low_segments", s.buffer_low_segments, {1, 500});
  v.Count("buffer_target_segments", s.buffer_target_segments, {1, 510});
  v.Number("stop_time_s", s.stop_time_s, {0.01, 10.0});
}

template <class V>
void VisitFields(V& v, control::MovePlannerConfig& p) {
  v.Number("speed_fraction", p.speed_fraction, {0.01, 1.0});
  v.Number("min_duration_s", p.min_duration_s, {0.0, 60.0});
}

// Section `supervisor`: the supervisor's limits and the acquisition's object and grasp.
template <class V>
void VisitFields(V& v, control::SupervisorConfig& s, AcquireSettings& a) {
  v.Number("lease_timeout_s", s.lease_timeout_s, {0.05, 10.0});
  v.Number("holding_lease_s", s.holding_lease_s, {0.0, 3600.0}, Presence::kOptional);
  v.Count("max_position_error_counts", s.max_position_error_counts, {1, 1e9});
  v.Choice("acquire_object", a.object, kAcquireObjectNames);
  v.Text("acquire_grasp", a.grasp, Presence::kOptional);
  v.Number("max_fingertip_force_n", s.max_fingertip_force_n, {0.1, 1000.0});
  v.Number("plan_timeout_s", s.plan_timeout_s, {0.1, 3600.0}, Presence::kOptional);
  v.Number("pad_fault_confirm_s", s.pads.fault_confirm_s, {0.0, 10.0}, Presence::kOptional);
  v.Number("pad_stuck_after_s", s.pads.stuck_after_s, {0.0, 3600.0}, Presence::kOptional);
  v.Number("pad_stuck_motion_deg", s.pads.stuck_motion_rad, {0.0, 90.0}, Presence::kOptional,
           units::kRadiansPerDegree);
}

template <class V>
void VisitFields(V& v, AcquireSettings& a) {
  v.Flag("close", a.close);
  v.Quantity("tolerance", a.tolerance_m, kLengthUnits);
  v.Number("gain", a.gain, {0.01, 1.0});
  v.Number("object_mass_kg", a.object_mass_kg, {0.0, 50.0}, Presence::kOptional);
  v.Number("object_compliance_mm_per_v", a.object_compliance_m_per_v, {0.0, 1000.0},
           Presence::kOptional, 1e-3);
  v.Flag("measure_compliance", a.measure_compliance, Presence::kOptional);
  v.Count("max_iterations", a.max_iterations, {1, 1000});
  v.Quantity("travel_limit", a.travel_limit_m, kLengthUnits);
  v.Quantity("lift", a.lift_m, kLengthUnits);
}

template <class V>
void VisitFields(V& v, control::ManipulateConfig& m) {
  using M = control::ManipulateConfig;
  v.Choice("reconfigure", m.reconfigure, M::kReconfigureNames);
  v.Choice("roll_together", m.roll_group, M::kRollGroupNames, Presence::kOptional);
  v.Quantity("max_step", m.default_max_step_rad, kAngleUnits);
  v.Quantity("retract", m.retract_m, kLengthUnits);
  v.Quantity("release_open", m.release_open_m, kLengthUnits);
  v.Quantity("regrasp_squeeze", m.regrasp_squeeze_m, kLengthUnits);
  v.Quantity("regrasp_relieve", m.regrasp_relieve_m, kLengthUnits);
  v.Flag("slip_check_after_step", m.slip_check_after_step);
  v.Number("edge_confirm_s", m.edge_confirm_s, {0.0, 1.0}, Presence::kOptional);
}

template <class V>
void VisitFields(V& v, LcmSettings& l) {
  v.Text("url", l.url);
  v.Text("channel_prefix", l.channel_prefix);
  v.Number("status_rate_hz", l.status_rate_hz, {0.1, 1000.0});
  v.Flag("publish_trajectories", l.publish_trajectories, Presence::kOptional);
}

template <class V>
void VisitFields(V& v, comms::CommandLimits& l) {
  v.Number("max_translation_m", l.max_translation_m, {0.0, 1.0});
  v.Number("max_rotation_deg", l.max_rotation_rad, {0.0, 3600.0}, Presence::kRequired,
           units::kRadiansPerDegree);
  v.Number("max_step_deg", l.max_step_rad, {0.1, 180.0}, Presence::kRequired,
           units::kRadiansPerDegree);
  v.Count("max_bracket_iterations", l.max_bracket_iterations, {0, 10000});
  v.Number("forget_client_after_s", l.forget_client_after_s, {1.0, 86400.0}, Presence::kOptional);
}

template <class V>
void VisitFields(V& v, SystemdSettings& s) {
  v.Flag("watchdog", s.watchdog);
}

// Reads section `key` of `root` into `members` by their VisitFields; the
// reader is returned for the section's checks across fields.
template <class... S>
SectionReader ReadSection(const Field& root, std::string_view key, S&... members) {
  SectionReader reader(root[key]);
  VisitFields(reader, members...);
  return reader;
}

// galil: host:port of boards 1..3 and the reply timeout.
void ReadGalil(const Field& galil, GalilSettings* g) {
  const Field boards = galil["boards"];
  if (!boards.IsSequence() || boards.Size() != 3)
    boards.Fail("expected 3 entries host:port (boards 1, 2, 3)");
  for (std::size_t b = 0; b < 3; ++b) {
    const Field e = boards.At(b);
    const std::string hp = e.String();
    const auto colon = hp.rfind(':');
    int port = 0;
    try {
      port = colon == std::string::npos ? 0 : std::stoi(hp.substr(colon + 1));
    } catch (const std::exception&) {
      port = 0;
    }
    if (colon == std::string::npos || colon == 0 || port <= 0 || port > 65535)
      e.Fail("expected host:port, e.g. 127.0.0.1:5023, got '" + hp + "'");
    g->boards[b].host = hp.substr(0, colon);
    g->boards[b].port = static_cast<std::uint16_t>(port);
  }
  const double reply_timeout_s = galil["reply_timeout_s"].NumberIn(0.001, 5.0);
  for (board::GalilTcpConfig& tcp : g->boards)
    tcp.reply_timeout = std::chrono::milliseconds(static_cast<int>(reply_timeout_s * 1000));
}

// streamer: the contour buffer and the joint speed limits, at the control rate.
void ReadStreamer(const Field& root, double rate_hz, control::StreamerConfig* st) {
  const Field s = ReadSection(root, "streamer", *st).section();
  st->sample_time_s = 1.0 / rate_hz;
  if (st->buffer_target_segments <= st->buffer_low_segments)
    s["buffer_target_segments"].Fail("must exceed buffer_low_segments (" +
                                     std::to_string(st->buffer_low_segments) + ")");
  const auto v = s["max_velocity_counts_s"].Numbers<6>();
  const auto a = s["max_accel_counts_s2"].Numbers<6>();
  for (std::size_t j = 0; j < 6; ++j) {
    if (!(v[j] > 0.0)) s["max_velocity_counts_s"].At(j).Fail("must be positive");
    if (!(a[j] > 0.0)) s["max_accel_counts_s2"].At(j).Fail("must be positive");
    st->max_velocity_counts_s[j] = v[j];
    st->max_accel_counts_s2[j] = a[j];
  }
}

void ReadSupervisor(const Field& root, DaemonConfig* c) {
  const Field sup = ReadSection(root, "supervisor", c->supervisor, c->acquire).section();
  const auto home = sup["home_deg"].Numbers<6>();
  for (auto& q : c->supervisor.home)
    for (int j = 0; j < 6; ++j) q[j] = units::DegreesToRadians(home[static_cast<std::size_t>(j)]);
}

// acquire: the controller files and gains (per object or grasp of the bench),
// the object's mass and compliance, and the approach's limits.
void ReadAcquire(const std::string& path, const Field& root, const std::string& bench_file,
                 AcquireSettings* a) {
  const Field acq = ReadSection(root, "acquire", *a).section();
  a->controller_file = Resolve(path, acq["controller"]);
  std::optional<std::vector<std::string>> bench_names;  // the bench's grasps and objects
  if (const auto per = acq.Find("object_controllers"))
    for (const std::string& key : GraspKeys(*per, "controller file", bench_file, &bench_names))
      a->object_controller_files[key] = Resolve(path, (*per)[key]);
  if (const auto per = acq.Find("object_gains"))
    for (const std::string& key : GraspKeys(*per, "gain", bench_file, &bench_names))
      a->object_gains[key] = (*per)[key].NumberIn(0.01, 1.0);
  if (!(a->tolerance_m > 0.0)) acq.Fail("tolerance must be positive");
}

// manipulate: reconfiguration between rotation steps, step size, retract and
// release, regrasp, and the face switch's edge.
void ReadManipulate(const Field& man, control::ManipulateConfig* m) {
  SectionReader reader(man);
  VisitFields(reader, *m);
  if (!(m->default_max_step_rad > 0.0 && m->default_max_step_rad <= units::DegreesToRadians(180.0)))
    man["max_step_deg"].Fail("must be in (0, 180] degrees");
  if (!(m->retract_m > 0.0)) man.Fail("retract must be positive");
  if (!(m->release_open_m > 0.0)) man.Fail("release_open must be positive");
  if (!(m->regrasp_squeeze_m >= 0.0 && m->regrasp_squeeze_m <= 0.0127))
    man.Fail("regrasp_squeeze must be in [0, 0.5] in");
  if (!(m->regrasp_relieve_m >= 0.0 && m->regrasp_relieve_m <= 0.0127))
    man.Fail("regrasp_relieve must be in [0, 0.5] in");
  if (const auto f = man.Find("edge_approach_retries")) {
    m->edge_approach_retries = static_cast<int>(f->Integer());
    if (m->edge_approach_retries < 0 || m->edge_approach_retries > 5)
      f->Fail("must be an integer in 0..5");
  }
}

// lcm: a URL LCM can open, and a channel prefix that is a plain name (the daemon
// subscribes by the channel's name, which LCM reads as a regular expression: with
// `HAND+1_` it would match nothing, e-stop included).
void CheckLcm(const Field& lcm, const LcmSettings& l) {
  for (const char ch : l.channel_prefix)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'))
      lcm["channel_prefix"].Fail("'" + l.channel_prefix +
                                 "': only letters, digits and '_' (LCM matches channel names "
                                 "as regular expressions)");
  const Field url = lcm["url"];
  const auto scheme = l.url.find("://");
  const std::string provider = scheme == std::string::npos ? "" : l.url.substr(0, scheme);
  static const std::array<const char*, 5> kProviders = {"udpm", "mpudpm", "memq", "file", "tcpq"};
  if (std::find_if(kProviders.begin(), kProviders.end(),
                   [&](const char* p) { return provider == p; }) == kProviders.end())
    url.Fail("'" + l.url + "': expected PROVIDER://..., PROVIDER one of udpm, mpudpm, memq, "
             "file, tcpq (e.g. udpm://239.255.76.67:7667?ttl=0)");
  if (provider != "udpm") return;
  // udpm://A.B.C.D:PORT[?options]: the receiver's own parser (comms::ParseUdpmUrl) decides,
  // and the config names the port, which LCM would otherwise default.
  const std::string host = l.url.substr(scheme + 3, l.url.find('?') - scheme - 3);
  std::string why = "no port";
  try {
    if (host.find(':') != std::string::npos) {
      comms::ParseUdpmUrl(l.url);
      return;
    }
  } catch (const Error& e) {
    why = e.what();
  }
  url.Fail("'" + l.url + "': udpm needs a multicast group and a port, "
           "udpm://224.0.0.0-239.255.255.255:PORT (" + why + ")");
}

}  // namespace

DaemonConfig LoadDaemonConfig(const std::string& path) {
  const Field root = Field::LoadFile(path);
  DaemonConfig c;
  c.file = path;
  SectionReader top(root);
  VisitFields(top, c);
  ReadGalil(root["galil"], &c.galil);
  c.bench_file = Resolve(path, root["bench"]);
  c.boards_file = Resolve(path, root["boards"]);
  c.haptics_file = Resolve(path, root["haptics"]);
  c.manipulation_file = Resolve(path, root["manipulation"]);

  ReadSection(root, "control", c.control);
  ReadSection(root, "realtime", c.realtime);
  ReadStreamer(root, c.control.rate_hz, &c.streamer);
  ReadSection(root, "planner", c.planner);
  ReadSupervisor(root, &c);
  ReadAcquire(path, root, c.bench_file, &c.acquire);
  if (const auto man = root.Find("manipulate")) ReadManipulate(*man, &c.manipulate);
  if (const auto cal = root.Find("calibration")) ReadCalibration(path, *cal, &c.calibration);
  CheckLcm(ReadSection(root, "lcm", c.lcm).section(), c.lcm);
  ReadSection(root, "commands", c.commands);
  ReadSection(root, "systemd", c.systemd);

  if (c.backend == BackendKind::kGalil && c.mode == RunMode::kLockstep)
    root["mode"].Fail(
        "lockstep needs in-process boards (sim or fake); real boards keep their own time");
  root.RejectUnknownKeys();  // a misspelt key must not leave its default silently in force
  return c;
}

}  // namespace tactus::app
