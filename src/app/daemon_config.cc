#include "tactus/app/daemon_config.h"

#include <filesystem>

#include "tactus/config/yaml.h"
#include "tactus/core/error.h"
#include "tactus/core/units.h"

namespace tactus::app {
namespace {

using config::Field;

std::string Resolve(const std::string& base_file, const Field& f) {
  const auto p = (std::filesystem::path(base_file).parent_path() / f.String()).lexically_normal();
  if (!std::filesystem::exists(p)) f.Fail("file '" + p.string() + "' does not exist");
  return p.string();
}

}  // namespace

DaemonConfig LoadDaemonConfig(const std::string& path) {
  const Field root = Field::LoadFile(path);
  DaemonConfig c;
  c.file = path;
  c.backend = root["backend"].OneOf({"sim", "fake", "galil"});
  const Field galil = root["galil"];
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
    c.galil_hosts[b] = hp.substr(0, colon);
    c.galil_ports[b] = static_cast<std::uint16_t>(port);
  }
  c.galil_reply_timeout_s = galil["reply_timeout_s"].NumberIn(0.001, 5.0);
  c.seed = static_cast<std::uint64_t>(root["seed"].NumberIn(0, 9.0e15));
  c.mode = root["mode"].OneOf({"lockstep", "realtime"});
  c.bench_file = Resolve(path, root["bench"]);
  c.boards_file = Resolve(path, root["boards"]);
  c.haptics_file = Resolve(path, root["haptics"]);
  c.manipulation_file = Resolve(path, root["manipulation"]);

  const Field control = root["control"];
  c.rate_hz = control["rate_hz"].NumberIn(10.0, 10000.0);
  c.overrun.hold_after = static_cast<std::uint32_t>(control["overrun_hold_after"].NumberIn(1, 1e6));

  const Field rt = root["realtime"];
  c.realtime.enable = rt["enable"].Bool();
  c.realtime.priority = static_cast<int>(rt["priority"].NumberIn(1, 99));
  c.realtime.cpu = static_cast<int>(rt["cpu"].NumberIn(-1, 1023));
  c.realtime.lock_memory = rt["lock_memory"].Bool();

  const Field s = root["streamer"];
  c.streamer.dt_exponent = static_cast<int>(s["dt"].NumberIn(1, 8));
  c.streamer.sample_time_s = 1.0 / c.rate_hz;
  c.streamer.buffer_low_segments = static_cast<int>(s["buffer_low_segments"].NumberIn(1, 500));
  c.streamer.buffer_target_segments =
      static_cast<int>(s["buffer_target_segments"].NumberIn(1, 510));
  if (c.streamer.buffer_target_segments <= c.streamer.buffer_low_segments)
    s["buffer_target_segments"].Fail("must exceed buffer_low_segments (" +
                                     std::to_string(c.streamer.buffer_low_segments) + ")");
  c.streamer.stop_time_s = s["stop_time_s"].NumberIn(0.01, 10.0);
  const auto v = s["max_velocity_counts_s"].Numbers<6>();
  const auto a = s["max_accel_counts_s2"].Numbers<6>();
  for (std::size_t j = 0; j < 6; ++j) {
    if (!(v[j] > 0.0)) s["max_velocity_counts_s"].At(j).Fail("must be positive");
    if (!(a[j] > 0.0)) s["max_accel_counts_s2"].At(j).Fail("must be positive");
    c.streamer.max_velocity_counts_s[j] = v[j];
    c.streamer.max_accel_counts_s2[j] = a[j];
  }

  const Field p = root["planner"];
  c.planner.speed_fraction = p["speed_fraction"].NumberIn(0.01, 1.0);
  c.planner.min_duration_s = p["min_duration_s"].NumberIn(0.0, 60.0);

  const Field sup = root["supervisor"];
  c.supervisor.lease_timeout_s = sup["lease_timeout_s"].NumberIn(0.05, 10.0);
  c.supervisor.max_position_error_counts =
      static_cast<std::int32_t>(sup["max_position_error_counts"].NumberIn(1, 1e9));
  const auto home = sup["home_deg"].Numbers<6>();
  for (auto& q : c.supervisor.home)
    for (int j = 0; j < 6; ++j) q[j] = units::DegreesToRadians(home[static_cast<std::size_t>(j)]);
  c.acquire_object = sup["acquire_object"].String();
  c.supervisor.max_fingertip_force_n = sup["max_fingertip_force_n"].NumberIn(0.1, 1000.0);

  const Field acq = root["acquire"];
  c.acquire_close = acq["close"].Bool();
  c.acquire_controller_file = Resolve(path, acq["controller"]);
  if (const auto per = acq.Find("object_controllers")) {
    if (!per->IsMap()) per->Fail("expected a map object: controller file");
    for (const std::string& object : per->Keys()) {
      if (object != "ball" && object != "cube")
        (*per)[object].Fail("unknown object '" + object + "' (ball | cube)");
      c.acquire_object_controller_files[object] = Resolve(path, (*per)[object]);
    }
  }
  c.acquire_tolerance_m = config::ReadLength(acq, "tolerance");
  c.acquire_gain = acq["gain"].NumberIn(0.01, 1.0);
  c.acquire_max_iterations = static_cast<int>(acq["max_iterations"].NumberIn(1, 1000));
  c.acquire_travel_limit_m = config::ReadLength(acq, "travel_limit");
  c.acquire_lift_m = config::ReadLength(acq, "lift");
  if (!(c.acquire_tolerance_m > 0.0)) acq.Fail("tolerance must be positive");

  if (const auto man = root.Find("manipulate")) {
    const std::string r = (*man)["reconfigure"].OneOf({"regrasp", "none"});
    c.manipulate.reconfigure = r == "none" ? control::ManipulateConfig::Reconfigure::kNone
                                           : control::ManipulateConfig::Reconfigure::kRegrasp;
    c.manipulate.default_max_step_rad = config::ReadAngle(*man, "max_step");
    if (!(c.manipulate.default_max_step_rad > 0.0 &&
          c.manipulate.default_max_step_rad <= units::DegreesToRadians(180.0)))
      (*man)["max_step_deg"].Fail("must be in (0, 180] degrees");
    c.manipulate.retract_m = config::ReadLength(*man, "retract");
    c.manipulate.release_open_m = config::ReadLength(*man, "release_open");
    if (!(c.manipulate.retract_m > 0.0)) (*man).Fail("retract must be positive");
    if (!(c.manipulate.release_open_m > 0.0)) (*man).Fail("release_open must be positive");
    c.manipulate.regrasp_squeeze_m = config::ReadLength(*man, "regrasp_squeeze");
    if (!(c.manipulate.regrasp_squeeze_m >= 0.0 && c.manipulate.regrasp_squeeze_m <= 0.0127))
      (*man).Fail("regrasp_squeeze must be in [0, 0.5] in");
    c.manipulate.regrasp_relieve_m = config::ReadLength(*man, "regrasp_relieve");
    if (!(c.manipulate.regrasp_relieve_m >= 0.0 && c.manipulate.regrasp_relieve_m <= 0.0127))
      (*man).Fail("regrasp_relieve must be in [0, 0.5] in");
    c.manipulate.slip_check_after_step = (*man)["slip_check_after_step"].Bool();
    if (const auto f = man->Find("edge_confirm_s"))
      c.manipulate.edge_confirm_s = f->NumberIn(0.0, 1.0);
  }

  const Field lcm = root["lcm"];
  c.lcm_url = lcm["url"].String();
  c.channel_prefix = lcm["channel_prefix"].String();
  c.status_rate_hz = lcm["status_rate_hz"].NumberIn(0.1, 1000.0);

  const Field cmd = root["commands"];
  c.command_limits.max_translation_m = cmd["max_translation_m"].NumberIn(0.0, 1.0);
  c.command_limits.max_rotation_rad =
      units::DegreesToRadians(cmd["max_rotation_deg"].NumberIn(0.0, 3600.0));
  c.command_limits.max_step_rad = units::DegreesToRadians(cmd["max_step_deg"].NumberIn(0.1, 180.0));
  c.command_limits.max_bracket_iterations =
      static_cast<int>(cmd["max_bracket_iterations"].NumberIn(0, 10000));

  c.watchdog = root["systemd"]["watchdog"].Bool();
  if (c.backend == "galil" && c.mode == "lockstep")
    root["mode"].Fail(
        "lockstep needs in-process boards (sim or fake); real boards keep their own time");
  return c;
}

}  // namespace tactus::app
