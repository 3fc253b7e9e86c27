// tactus sweep / sweep-merge: a scenario over many seeds, one child process
// per seed (docs/scenarios.md "Sweeps").
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "commands.h"
#include "tactus/app/scenario.h"
#include "tactus/app/sweep.h"
#include "tactus/core/error.h"
#include "tactus/core/number_text.h"
#include "tactus/core/log.h"

namespace tactus::cli {
namespace {

// Set by SIGINT/SIGTERM; the sweep polls it and kills its children.
volatile std::sig_atomic_t g_stop = 0;  // a signal handler can reach nothing else
extern "C" void OnStopSignal(int) { g_stop = 1; }

struct SweepArgs {
  std::string file;
  std::string seeds;
  int jobs = 0;
  std::string shard;
  std::string out;
  double timeout_s = 0.0;
  bool csv = false;
  bool quiet = false;
  bool report = false;
  std::optional<double> zero_offset_deg;
  std::optional<double> pad_noise_sigma_v;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

std::string SelfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the tactus binary (/proc/self/exe): " + ec.message());
  return p.string();
}

void Print(const GlobalOptions& g, const app::SweepResult& r, bool quiet) {
  if (g.json)
    std::cout << r.json << '\n';
  else
    std::cout << r.table;
  if (!quiet) log::kProgram.Logf(log::Level::kInfo, "sweep: wrote %s", r.file.c_str());
  for (const std::string& c : r.rerun_commands)
    log::kProgram.Logf(log::Level::kError, "sweep-merge: rerun: %s", c.c_str());
  if (r.interrupted) throw ExitStatus(130, "sweep interrupted; partial result in " + r.file);
  if (r.not_ran > 0)
    throw ExitStatus(
        1, std::to_string(r.not_ran) + " seed(s) did not run to a summary (see " + r.file + ")");
}

void RunSweepCommand(const GlobalOptions& g, const SweepArgs& a) {
  app::SweepSpec spec;
  try {
    spec.seeds = app::ParseSeedList(a.seeds);
    if (!a.shard.empty()) {
      spec.shard = app::ParseShard(a.shard);
      spec.sharded = true;
    }
    const app::Scenario sc = app::LoadScenario(a.file);  // bad files fail here, not 20 times
    spec.scenario_name = sc.name;
  } catch (const InvalidArgument& e) {
    throw UsageError(e.what());
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  if (a.jobs < 0) throw UsageError("--jobs must be >= 1, got " + std::to_string(a.jobs));
  if (a.out.empty()) throw UsageError("--out DIR is required");
  spec.scenario_file = std::filesystem::absolute(a.file).string();
  spec.seeds_text = a.seeds;
  spec.executable = SelfExecutable();
  spec.out_dir = a.out;
  spec.jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  spec.timeout_s = a.timeout_s;
  spec.keep_csv = a.csv;
  if (a.zero_offset_deg)
    spec.child_args.insert(spec.child_args.end(),
                           {"--zero-offset-deg", ExactNumberText(*a.zero_offset_deg)});
  if (a.pad_noise_sigma_v)
    spec.child_args.insert(spec.child_args.end(),
                           {"--pad-noise-sigma-v", ExactNumberText(*a.pad_noise_sigma_v)});
  if (!g.data_dir.empty())
    spec.child_args.insert(spec.child_args.end(), {"--data-dir", g.data_dir});

  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  if (a.quiet) QuietLog();
  app::SweepOptions opt;
  opt.progress = a.quiet ? nullptr : &std::cerr;
  opt.stop = &g_stop;
  const app::SweepResult r = app::RunSweep(spec, opt);
  // The aggregate figure and page (tactus.report on sweep.json), before Print may throw for
  // seeds that did not run: they are part of what the page shows.
  if (a.report && !spec.sharded && RunReportTool(g, a.out) && !a.quiet)
    log::kProgram.Logf(log::Level::kInfo, "sweep: report %s/index.html", a.out.c_str());
  Print(g, r, a.quiet);
}

void RunMergeCommand(const GlobalOptions& g, const MergeArgs& a) {
  app::SweepResult r;
  try {
    r = app::MergeSweeps(a.dirs, a.out);
  } catch (const InvalidArgument& e) {
    throw UsageError(e.what());
  }
  Print(g, r, false);
}

}  // namespace

void RegisterSweepCommands(CLI::App& app, GlobalOptions& g) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "run a scenario over many seeds, one child process per seed, and aggregate");
  cmd->add_option("file", a->file, "scenario YAML (docs/scenarios.md)")->required();
  cmd->add_option("--seeds", a->seeds, "seeds and ranges, e.g. 1-20,25,30-32")->required();
  cmd->add_option("--jobs,-j", a->jobs, "children at once (default: number of cores)");
  cmd->add_option("--shard", a->shard, "run shard i of n (i/n) and write shard-i-of-n.json");
  cmd->add_option("--out", a->out, "output directory (seed-S/ per seed, sweep.json)")->required();
  cmd->add_option("--timeout", a->timeout_s, "wall seconds per child before it is killed (0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--csv", a->csv, "keep each seed's trajectory.csv");
  cmd->add_flag("--quiet", a->quiet, "no progress and no log lines but errors on stderr");
  cmd->add_flag("--report", a->report,
                "an aggregate figure and index.html in --out (error histogram, success by "
                "seed, time per run)");
  cmd->add_option(
      "--zero-offset-deg", a->zero_offset_deg,
      "random joint zero offsets within ±this for every seed (perturb.zero_offset_deg)");
  cmd->add_option("--pad-noise-sigma-v", a->pad_noise_sigma_v,
                  "pad noise sigma for every seed [V]");
  cmd->callback([&g, a] { RunSweepCommand(g, *a); });

  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand(
      "sweep-merge", "merge the shard files of a sharded sweep into one sweep.json");
  merge->add_option("dirs", m->dirs, "directories holding shard-*-of-*.json")->required();
  merge->add_option("--out", m->out, "where sweep.json goes")->required();
  merge->callback([&g, m] { RunMergeCommand(g, *m); });
}

}  // namespace tactus::cli
