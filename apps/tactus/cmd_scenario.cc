// tactus scenario: run a headless scenario (docs/scenarios.md) in-process, in
// lockstep, and print its summary.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "tactus/app/daemon.h"
#include "tactus/app/scenario.h"
#include "tactus/comms/lcm_node.h"
#include "tactus/core/error.h"
#include "tactus/core/log.h"
#include "tactus/render/image.h"
#include "tactus/render/renderer.h"
#include "tactus/render/scene.h"

namespace tactus::cli {
namespace {

struct ScenarioArgs {
  std::string file;
  std::string csv;
  std::string lcmlog;
  std::string mcap;
  bool live = false;
  std::string live_url = comms::kDefaultLcmUrl;
  double live_rate = 1.0;
  std::string out;
  std::string render_dir;
  std::string report_dir;
  std::string camera = "finger1";  // close on the grasp (perspective: the whole bench)
  double frame_period_s = 0.0;
  bool quiet = false;
  bool no_csv = false;
  std::optional<std::uint64_t> seed;
  std::optional<double> zero_offset_deg;
  std::optional<double> pad_noise_sigma_v;
};

// Key frames of a run, drawn from the simulator's ground truth (the true
// joints and object pose, not what the controller believes).
class KeyFrameWriter {
 public:
  KeyFrameWriter(const GlobalOptions& g, const std::string& dir, const std::string& camera,
                 const std::string& object)
      : dir_(dir),
        camera_(camera),
        object_(object),
        scene_(render::LoadBenchScene(DataPath(g, "config/testbed.yaml"),
                                      DataPath(g, "config/render.yaml"))),
        renderer_(scene_, 640, 480) {
    std::filesystem::create_directories(dir_);
    bool known = false;
    for (const auto& n : render::CameraPresetNames()) known |= n == camera_;
    if (!known) throw UsageError("--camera: unknown preset '" + camera_ + "'");
  }

  void operator()(const std::string& label, const app::Daemon& daemon) {
    if (daemon.sim() == nullptr) return;
    const auto& bench = daemon.sim()->bench();
    render::BenchPose pose;
    for (int a = 0; a < 4; ++a) pose.q[static_cast<std::size_t>(a)] = bench.joints(a);
    pose.object = object_;
    pose.X_PO = bench.truth().X_PO;
    render::Image image;
    if (renderer_.Render(pose, render::CameraPreset(scene_, pose, camera_), &image) !=
        render::RenderStatus::kOk)
      return;
    const std::string file = (dir_ / (label + ".png")).string();
    render::WritePng(image, file);
    files_.push_back(file);
    // frames.json: the frames in the order they were drawn, with their sim time (the
    // report shows them so; file names alone sort "end" first). Rewritten whole after
    // every frame, so that a run cut short still has an index of what it drew: n frames
    // write O(n²) bytes of JSON, small beside the n PNGs rendered and written.
    index_.push_back(
        nlohmann::json{{"label", label}, {"file", label + ".png"}, {"time_s", daemon.time_s()},
                       {"camera", camera_}});
    std::ofstream(dir_ / "frames.json") << nlohmann::json(index_).dump(1) << '\n';
  }
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::filesystem::path dir_;
  std::string camera_, object_;
  render::BenchScene scene_;
  render::Renderer renderer_;
  std::vector<std::string> files_;
  std::vector<nlohmann::json> index_;
};

void PrintText(const app::ScenarioResult& r) {
  std::cout << "outcome: " << r.outcome;
  if (!r.reason.empty()) std::cout << " — " << r.reason;
  std::cout << "\nsteps:";
  for (const auto& s : r.steps) std::cout << ' ' << s.name << '=' << s.result;
  // The rotation about the commanded axis, unwrapped (a full turn reads 360°, not its net
  // angle), with the net rotation beside it.
  char rotation[160];
  const double deg = 180.0 / std::numbers::pi;
  if (r.rotation_about_axis_rad && r.rotation_axis_P)
    std::snprintf(rotation, sizeof rotation, "%.2f° about (%.3g, %.3g, %.3g) (net %.2f°)",
                  *r.rotation_about_axis_rad * deg, r.rotation_axis_P->x(),
                  r.rotation_axis_P->y(), r.rotation_axis_P->z(), r.rotation_angle_rad * deg);
  else
    std::snprintf(rotation, sizeof rotation, "%.2f°", r.rotation_angle_rad * deg);
  std::cout << "\nobject: translation " << 1000.0 * r.translation_m.norm() << " mm, rotation "
            << rotation
            << (r.dropped ? ", DROPPED: " + r.drop_reason : ", not dropped") << "\nmax pad force "
            << r.max_pad_force_n << " N; final state "
            << control::SupervisorStateName(r.final_state) << "; sim " << r.sim_time_s << " s in "
            << r.wall_time_s << " s wall\n";
 if (r.link_contact_ticks > 0) {
    std::cout << "LINK CONTACTS on " << r.link_contact_ticks << " ticks:";
    for (const auto& p : r.link_contacts)
      std::cout << "\n  " << p.what << " from " << p.first_s << " s to " << p.last_s << " s, "
                << 1000.0 * p.max_depth_m << " mm deep";
    std::cout << '\n';
  }
  if (!r.csv_file.empty()) std::cout << "trajectory: " << r.csv_file << '\n';
  if (!r.lcmlog_file.empty())
    std::cout << "LCM log: " << r.lcmlog_file << " (" << r.lcmlog_messages << " messages)\n";
}

void RunScenarioCommand(const GlobalOptions& g, const ScenarioArgs& a) {
  app::Scenario sc;
  try {
    sc = app::LoadScenario(a.file);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  // Command-line overrides (a sweep runs one child per seed this way).
  if (a.seed) sc.seed = *a.seed;
  if (a.zero_offset_deg) {
    if (!(*a.zero_offset_deg >= 0.0 && *a.zero_offset_deg <= 5.7))
      throw UsageError("--zero-offset-deg: must be in [0, 5.7], got " +
                       std::to_string(*a.zero_offset_deg));
    sc.perturb_zero_offset_rad = *a.zero_offset_deg * M_PI / 180.0;
  }
  if (a.pad_noise_sigma_v) {
    if (!(*a.pad_noise_sigma_v >= 0.0 && *a.pad_noise_sigma_v <= 1.0))
      throw UsageError("--pad-noise-sigma-v: must be in [0, 1], got " +
                       std::to_string(*a.pad_noise_sigma_v));
    sc.pad_noise_sigma_v = *a.pad_noise_sigma_v;
  }
  if (a.quiet) QuietLog();
  app::ScenarioOptions opt;
  opt.progress = a.quiet ? nullptr : &std::cerr;
  opt.csv_path = a.csv;
  opt.lcmlog_path = a.lcmlog;
  if (a.live) opt.live_url = a.live_url;
  opt.live_rate = a.live_rate;
  // --mcap: the run as an LCM log first (beside the MCAP file unless --lcmlog names one),
  // converted by the Python package's recorder once the run is over.
  std::string mcap_log;
  if (!a.mcap.empty()) {
    if (opt.lcmlog_path.empty()) opt.lcmlog_path = a.mcap + ".lcmlog";
    mcap_log = opt.lcmlog_path;
  }
  std::filesystem::path out;
  if (!a.out.empty()) {
    out = a.out;
    std::filesystem::create_directories(out);
    if (opt.csv_path.empty() && !a.no_csv) opt.csv_path = (out / "trajectory.csv").string();
  }
  std::string render_dir = a.render_dir;
  if (!a.report_dir.empty()) {
    // A report folder: summary, trajectory, key frames, then plots and index.html.
    out = a.report_dir;
    std::filesystem::create_directories(out);
    if (opt.csv_path.empty()) opt.csv_path = (out / "trajectory.csv").string();
    if (render_dir.empty()) render_dir = (out / "frames").string();
  }
  std::shared_ptr<KeyFrameWriter> frames;
  if (!render_dir.empty()) {
    frames = std::make_shared<KeyFrameWriter>(g, render_dir, a.camera,
                                              app::AcquireObjectName(sc.object));
    opt.key_frame = [frames](const std::string& label, const app::Daemon& d) {
      (*frames)(label, d);
    };
    opt.frame_period_s = a.frame_period_s;
  }
  app::ScenarioResult r = app::RunScenario(sc, opt);
  if (!a.mcap.empty()) {
    const bool ok = RunProjectPython(
        g, {"-m", "tactus.record", "--from-log", mcap_log, "--out", a.mcap, "--data-dir",
            DataPath(g, ".")},
        "tactus.record (--mcap " + a.mcap + ")");
    if (a.lcmlog.empty()) {  // only the MCAP was asked for
      std::filesystem::remove(mcap_log);
      r.lcmlog_file.clear();
    }
    if (ok) log::kProgram.Logf(log::Level::kInfo, "scenario: MCAP %s", a.mcap.c_str());
  }
  if (!r.lcmlog_file.empty())
    log::kProgram.Logf(log::Level::kInfo, "scenario: LCM log %s, %llu messages",
                       r.lcmlog_file.c_str(), static_cast<unsigned long long>(r.lcmlog_messages));
  if (frames)
    log::kProgram.Logf(log::Level::kInfo, "scenario: %zu frames in %s", frames->files().size(),
                       render_dir.c_str());
  if (!out.empty()) {
    std::ofstream f(out / "summary.json");
    f << r.json << '\n';
    if (!f) throw Error("cannot write " + (out / "summary.json").string());
  }
  if (!a.report_dir.empty()) {
    if (RunReportTool(g, out.string()))
      log::kProgram.Logf(log::Level::kInfo, "scenario: report %s",
                         (out / "index.html").string().c_str());
    else
      log::kProgram.Logf(log::Level::kWarning,
                         "the report's plots were not made; summary, trajectory and frames are "
                         "in %s",
                         out.string().c_str());
  }
  if (g.json) {
    std::cout << r.json << '\n';
  } else {
    PrintText(r);
  }
  if (r.outcome != "completed") throw ExitStatus(1, "scenario " + r.outcome + ": " + r.reason);
}

}  // namespace

void RegisterScenarioCommands(CLI::App& app, GlobalOptions& g) {
  auto a = std::make_shared<ScenarioArgs>();
  CLI::App* cmd = app.add_subcommand(
      "scenario",
      "run a scenario file headless (lockstep, in-process daemon) and print its summary");
  cmd->add_option("file", a->file, "scenario YAML (docs/scenarios.md)")->required();
  cmd->add_option("--csv", a->csv, "write the trajectory CSV here");
  cmd->add_option("--mcap", a->mcap,
                  "record the run as MCAP with Foxglove schemas here (tactus.record, .venv)");
  cmd->add_flag("--live", a->live,
                "also publish the run's LCM messages on --live-url, run at real time: watch it "
                "with tactus-view");
  cmd->add_option("--live-url", a->live_url, "with --live: the LCM URL (default tactus's, ttl=0)");
  cmd->add_option("--live-rate", a->live_rate,
                  "with --live: run at this many times real time (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--lcmlog", a->lcmlog,
                  "record the run's LCM messages here (lcm-logger's format, sim-time stamps)");
  cmd->add_option("--out", a->out,
                  "write summary.json (and trajectory.csv unless --csv) into this directory");
  cmd->add_option("--render", a->render_dir,
                  "write key frames (start, after each step, end) as PNG into this directory");
  cmd->add_option("--report", a->report_dir,
                  "write a report folder: summary, trajectory, key frames, plots, index.html");
  cmd->add_option("--camera", a->camera,
                  "camera preset for --render (finger1..4, perspective, top; default finger1, "
                  "close on the grasp)");
  cmd->add_option("--frame-period", a->frame_period_s,
                  "with --render: also a frame every this many seconds of sim time")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", a->quiet, "no progress and no log lines but errors on stderr");
  cmd->add_flag("--no-csv", a->no_csv, "with --out: do not write trajectory.csv");
  cmd->add_option("--seed", a->seed, "override the scenario's seed");
  cmd->add_option("--zero-offset-deg", a->zero_offset_deg,
                  "override perturb.zero_offset_deg: random joint zero offsets within ±this");
  cmd->add_option("--pad-noise-sigma-v", a->pad_noise_sigma_v, "override the pad noise sigma [V]");
  cmd->callback([&g, a] { RunScenarioCommand(g, *a); });
}

}  // namespace tactus::cli
