// Seed sweeps and the perturbations they run with: seed lists, shards, the
// Wilson interval, random zero offsets (bounds, determinism, what the
// controller believes), and real sweeps of the tactus binary — parallel
// children, shard + merge equal to the unsharded run, failed children recorded,
// bad input refused with exit code 2.
#include "tactus/app/sweep.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "scenario_files.h"

#include "tactus/app/daemon.h"
#include "tactus/app/scenario.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

using namespace testing_files;  // Source, WriteScenario, ExpectRefused
using json = nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// Runs the tactus binary; returns its exit code.
int RunCli(const std::string& args) {
  const std::string cmd = std::string(TACTUS_CLI) + " " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(SweepTest, SeedListsExpandInOrderAndBadOnesAreRefused) {
  EXPECT_EQ(ParseSeedList("1-3,25,30-32"), (std::vector<std::uint64_t>{1, 2, 3, 25, 30, 31, 32}));
  EXPECT_EQ(ParseSeedList("7"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(ParseSeedList("5,2"), (std::vector<std::uint64_t>{5, 2}));
  const struct {
    const char* text;
    const char* message;
  } bad[] = {{"", "empty"},
             {"3-1", "backwards"},
             {"1,1", "listed twice"},
             {"1-3,2", "twice"},
             {"x", "not a seed"},
             {"1-", "not a seed"},
             {"-3", "not a seed"},
             {"1,,2", "not a seed"},
             {"2,", "trailing comma"},
             {"1-200000", "more than"},
             {"1.5", "not a seed"}};
  for (const auto& c : bad) {
    try {
      ParseSeedList(c.text);
      ADD_FAILURE() << "'" << c.text << "' accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.text;
    }
  }
}

TEST(SweepTest, ShardsPartitionTheSeedListEvenly) {
  EXPECT_EQ(ParseShard("2/3").index, 2);
  EXPECT_EQ(ParseShard("2/3").count, 3);
  for (const char* bad : {"3/2", "0/2", "1/0", "1", "a/b", "1/2/3", "-1/2", ""})
    EXPECT_THROW(ParseShard(bad), InvalidArgument) << bad;
  const auto seeds = ParseSeedList("1-20,25,30-32");
  for (int n = 1; n <= 7; ++n) {
    std::multiset<std::uint64_t> all;
    std::size_t smallest = seeds.size(), largest = 0;
    for (int i = 1; i <= n; ++i) {
      const auto part = ShardSeeds(seeds, {i, n});
      EXPECT_EQ(part, ShardSeeds(seeds, {i, n}));  // deterministic
      all.insert(part.begin(), part.end());
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
    }
    EXPECT_EQ(all, std::multiset<std::uint64_t>(seeds.begin(), seeds.end())) << n;  // each once
    EXPECT_LE(largest - smallest, 1u) << n;
  }
}

TEST(SweepTest, WilsonIntervalMatchesHandComputedValues) {
  // p = 0.5, n = 10: centre 0.5, half-width 1.96/1.384·√(0.025 + 0.0096) = 0.2634.
  const Interval half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 1e-4);
  EXPECT_NEAR(half.high, 0.7634, 1e-4);
  // 0 of 10: [0, z²/(n + z²)] = [0, 0.2775]; 10 of 10 mirrors it.
  EXPECT_NEAR(WilsonInterval(0, 10).low, 0.0, 1e-12);
  EXPECT_NEAR(WilsonInterval(0, 10).high, 0.2775, 1e-4);
  EXPECT_NEAR(WilsonInterval(10, 10).low, 0.7225, 1e-4);
  EXPECT_NEAR(WilsonInterval(10, 10).high, 1.0, 1e-12);
  EXPECT_EQ(WilsonInterval(0, 0).high, 1.0);
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(NearestRank(v, 0.95), 19.0);
  EXPECT_EQ(NearestRank(v, 0.5), 10.0);
  EXPECT_TRUE(std::isnan(NearestRank({}, 0.5)));
}

TEST(SweepTest, ZeroOffsetsStayWithinTheirBoundAndDependOnTheSeed) {
  const double bound = 0.5 * M_PI / 180.0;
  double largest = 0.0, sum = 0.0;
  int count = 0;
  std::set<double> firsts;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const auto a = DrawZeroOffsets(seed, bound);
    const auto b = DrawZeroOffsets(seed, bound);
    firsts.insert(a[0][0]);
    for (std::size_t f = 0; f < 4; ++f)
      for (int j = 0; j < 6; ++j) {
        ASSERT_EQ(a[f][j], b[f][j]) << "seed " << seed;
        ASSERT_LE(std::abs(a[f][j]), bound) << "seed " << seed;
        largest = std::max(largest, std::abs(a[f][j]));
        sum += a[f][j];
        ++count;
      }
  }
  EXPECT_EQ(firsts.size(), 100u);                  // every seed draws another set
  EXPECT_GT(largest, 0.98 * bound);                // the bound is reached, not shrunk
  EXPECT_LT(std::abs(sum / count), 0.05 * bound);  // centred (2400 draws)
  EXPECT_EQ(DrawZeroOffsets(3, 0.0)[2][4], 0.0);
}

// What the controller believes minus the simulator's truth, for every joint,
// after a short wait (the arms holding still).
struct Belief {
  control::BenchJoints gap;  // true − believed
  ScenarioResult result;
};
Belief TrueMinusBelieved(const std::string& perturb) {
  const Scenario sc = LoadScenario(WriteScenario("perturb_belief", "seed: 9\n" + perturb + R"(
steps:
  - wait: {duration_s: 0.02}
limits: {settle_s: 0}
)"));
  ScenarioOptions opt;
  Belief b;
  bool seen = false;
  opt.key_frame = [&](const std::string& label, const Daemon& d) {
    if (label != "step01_wait") return;
    seen = true;
    for (std::size_t a = 0; a < 4; ++a)
      b.gap[a] = d.sim()->bench().joints(static_cast<int>(a)) - d.supervisor().joints()[a];
  };
  b.result = RunScenario(sc, opt);
  EXPECT_TRUE(seen);
  return b;
}

// The simulated arm's true joint is what the controller believes + the offset.
TEST(SweepTest, PerturbedControllerBelievesTrueJointsMinusTheOffsets) {
  // The unperturbed run is the baseline: its own small gap (~5e-4 rad at joint 2 while the
  // arms settle) is not the perturbation.
  const Belief base = TrueMinusBelieved("");
  const Belief pert = TrueMinusBelieved("perturb: {zero_offset_deg: 0.5}");
  const auto expected = DrawZeroOffsets(9, 0.5 * M_PI / 180.0);
  for (std::size_t a = 0; a < 4; ++a)
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(pert.result.zero_offsets_rad[a][j], expected[a][j]);
      EXPECT_EQ(base.result.zero_offsets_rad[a][j], 0.0);
      // Within encoder resolution (~1e-4 rad at the joint), far below the 8.7e-3 bound.
      EXPECT_NEAR(pert.gap[a][j] - base.gap[a][j], expected[a][j], 3e-4)
          << "arm " << a << " joint " << j + 1 << "; unperturbed gap " << base.gap[a][j];
    }
  const json j = json::parse(pert.result.json);
  EXPECT_NEAR(j["provenance"]["config"]["perturb"]["zero_offset_bound_rad"].get<double>(),
              0.5 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(j["provenance"]["config"]["perturb"]["zero_offsets_rad"][1][2].get<double>(),
            expected[1][2]);
  EXPECT_TRUE(
      json::parse(base.result.json)["provenance"]["config"]["perturb"]["zero_offset_bound_rad"]
          .is_null());
}

TEST(SweepTest, PerturbAndSuccessSectionsAreValidated) {
  const std::vector<testing_files::BadScenario> bad = {
      {"big_offset", "perturb: {zero_offset_deg: 10}\nsteps: [enable]\n", "zero_offset_deg"},
      {"neg_offset", "perturb: {zero_offset_deg: -1}\nsteps: [enable]\n", "[0, 0.1] rad"},
      {"two_noises",
       "sim: {pad_noise_sigma_v: 0.01}\nperturb: {pad_noise_sigma_v: 0.01}\nsteps: [enable]\n",
       "one place"},
      {"perturb_key", "perturb: {zero_offsets_deg: 1}\nsteps: [enable]\n", "unknown key"},
      {"success_key", "success: {max_err_deg: 1}\nsteps: [enable]\n", "unknown key"},
      {"neg_error", "success: {max_error_deg: -1}\nsteps: [enable]\n", "max_error_deg"},
  };
  testing_files::ExpectRefused(bad);
  const Scenario ok = LoadScenario(WriteScenario(
      "success_ok", "success: {max_error_deg: 2, not_dropped: false}\nsteps: [enable]\n"));
  EXPECT_NEAR(ok.success.max_error_rad, 2 * M_PI / 180.0, 1e-15);
  EXPECT_FALSE(ok.success.not_dropped);
  EXPECT_TRUE(ok.success.completed);
}

// One sweep of the tactus binary shared by the sweep cases below.
class SweepRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = WriteScenario("sweep_acquire", R"(object: ball
perturb: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}
steps:
  - enable
  - acquire: {timeout_s: 30}
limits: {max_time_s: 40, settle_s: 0.1}
)");
    dir_ = testing_files::ProcessTempDir() + "sweep_full";
    fs::remove_all(dir_);
    full_ = RunSweep(Spec(dir_), {});
  }
  static SweepSpec Spec(const std::string& out) {
    SweepSpec s;
    s.scenario_file = scenario_;
    s.scenario_name = "sweep_acquire";
    s.seeds_text = "2-3,7";
    s.seeds = ParseSeedList(s.seeds_text);
    s.executable = TACTUS_CLI;
    s.out_dir = out;
    s.jobs = 2;
    s.timeout_s = 60;
    return s;
  }
  static json Comparable(json j) {
    j.erase("wall_time_s");
    j["aggregate"].erase("wall_time_s");
    j.erase("shards_to_rerun");  // merged only
    for (auto& r : j["runs"]) r.erase("wall_time_s");
    return j;
  }
  static inline std::string scenario_, dir_;
  static inline SweepResult full_;
};

TEST_F(SweepRunTest, ThreeSeedsRunInParallelChildrenAndAggregate) {
  EXPECT_EQ(full_.runs, 3);
  EXPECT_EQ(full_.not_ran, 0);
  const json j = ReadJson(fs::path(dir_) / "sweep.json");
  ASSERT_EQ(j["runs"].size(), 3u);
  const std::uint64_t seeds[] = {2, 3, 7};
  std::set<double> first_offsets;
  for (std::size_t k = 0; k < 3; ++k) {
    const json& r = j["runs"][k];
    EXPECT_EQ(r["seed"], seeds[k]);
    EXPECT_EQ(r["status"], "ran") << r.dump();
    EXPECT_EQ(r["exit_code"], 0) << r.dump();
    EXPECT_EQ(r["outcome"], "completed") << r.dump();
    EXPECT_EQ(r["dropped"], false) << r.dump();
    EXPECT_EQ(r["success"], true) << r.dump();
    EXPECT_GT(r["sim_time_s"].get<double>(), 1.0);
    // Each child wrote its summary and its stderr where the sweep says.
    const fs::path seed_dir = fs::path(dir_) / ("seed-" + std::to_string(seeds[k]));
    const json summary = ReadJson(seed_dir / "summary.json");
    EXPECT_EQ(summary["provenance"]["seed"], seeds[k]);
    EXPECT_FALSE(fs::exists(seed_dir / "trajectory.csv"));
    first_offsets.insert(
        summary["provenance"]["config"]["perturb"]["zero_offsets_rad"][0][0].get<double>());
    std::ifstream log(seed_dir / "log.txt");
    std::stringstream text;
    text << log.rdbuf();
    EXPECT_THAT(text.str(), HasSubstr("seed " + std::to_string(seeds[k])));
  }
  EXPECT_EQ(first_offsets.size(), 3u);  // each seed its own calibration error
  EXPECT_EQ(j["aggregate"]["successes"], 3);
  EXPECT_EQ(j["aggregate"]["success_rate"], 1.0);
  EXPECT_NEAR(j["aggregate"]["success_wilson95"][0].get<double>(), 0.4385, 1e-4);  // 3 of 3
  EXPECT_THAT(full_.table, HasSubstr("success 3/3"));
}

TEST_F(SweepRunTest, ShardsMergedEqualTheUnshardedSweepAndEachSeedIsReproducible) {
  const std::string dir = testing_files::ProcessTempDir() + "sweep_shards";
  fs::remove_all(dir);
  for (int i = 1; i <= 2; ++i) {
    SweepSpec s = Spec(dir);
    s.sharded = true;
    s.shard = {i, 2};
    s.jobs = 1;
    const SweepResult r = RunSweep(s, {});
    EXPECT_EQ(r.runs, i == 1 ? 2 : 1);
    EXPECT_TRUE(fs::exists(fs::path(dir) / ("shard-" + std::to_string(i) + "-of-2.json")));
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "sweep.json"));
  const SweepResult merged = MergeSweeps({dir}, dir);
  EXPECT_TRUE(merged.rerun_commands.empty());
  EXPECT_EQ(ReadJson(fs::path(dir) / "sweep.json")["shards_to_rerun"], json::array());
  EXPECT_EQ(Comparable(ReadJson(fs::path(dir) / "sweep.json")),
            Comparable(ReadJson(fs::path(dir_) / "sweep.json")));
  // The same seed in another process gives the same summary (machine fields aside).
  for (const char* seed : {"seed-2", "seed-7"}) {
    json a = ReadJson(fs::path(dir) / seed / "summary.json");
    json b = ReadJson(fs::path(dir_) / seed / "summary.json");
    for (json* j : {&a, &b}) {
      j->erase("wall_time_s");
      j->erase("loop");
    }
    EXPECT_EQ(a, b) << seed;
  }
  // A shard given twice is refused; a missing one is merged as "missing" seeds and named
  // with the command that reruns it, which reruns exactly that shard.
  const std::string lonely = testing_files::ProcessTempDir() + "sweep_lonely";
  fs::remove_all(lonely);
  fs::create_directories(lonely);
  fs::copy_file(fs::path(dir) / "shard-1-of-2.json", fs::path(lonely) / "shard-1-of-2.json");
  EXPECT_THROW(MergeSweeps({dir, lonely}, lonely), InvalidArgument);
  const SweepResult partial = MergeSweeps({lonely}, lonely);
  EXPECT_EQ(partial.runs, 3);
  EXPECT_EQ(partial.not_ran, 1);
  const json pj = ReadJson(fs::path(lonely) / "sweep.json");
  ASSERT_EQ(pj["shards_to_rerun"].size(), 1u);
  const json& missing = pj["shards_to_rerun"][0];
  EXPECT_EQ(missing["shard"], "2/2");
  EXPECT_EQ(missing["reason"], "missing");
  EXPECT_EQ(missing["seeds"], json::array({3}));
  EXPECT_EQ(pj["runs"][1]["seed"], 3);
  EXPECT_EQ(pj["runs"][1]["status"], "missing");
  EXPECT_EQ(pj["runs"][1]["success"], false);
  ASSERT_EQ(partial.rerun_commands.size(), 1u);
  const std::string cmd = partial.rerun_commands[0];
  EXPECT_NE(cmd.find(" sweep "), std::string::npos) << cmd;
  EXPECT_NE(cmd.find("--shard 2/2"), std::string::npos) << cmd;
  EXPECT_NE(cmd.find("--seeds 2-3,7"), std::string::npos) << cmd;
  EXPECT_EQ(RunCli("sweep-merge " + lonely + " --out " + lonely), 1);
  // Run the named command (into the lonely directory) and merge again: nothing missing.
  const std::string rerun = cmd.substr(0, cmd.find(" --out ")) + " --out " + lonely + " --quiet" +
                            cmd.substr(cmd.find(" --jobs "));
  ASSERT_EQ(std::system((rerun + " > /dev/null").c_str()), 0) << rerun;
  const SweepResult whole = MergeSweeps({lonely}, lonely);
  EXPECT_TRUE(whole.rerun_commands.empty());
  EXPECT_EQ(Comparable(ReadJson(fs::path(lonely) / "sweep.json")),
            Comparable(ReadJson(fs::path(dir_) / "sweep.json")));
}

TEST_F(SweepRunTest, ChildrenThatFailOrAreKilledAreRecordedNotDropped) {
  // A child that exits 1 without a summary, one killed by the timeout, and a
  // scenario that fails (exit 1, with its summary).
  const std::string dir = testing_files::ProcessTempDir() + "sweep_failing";
  fs::remove_all(dir);
  SweepSpec s = Spec(dir);
  s.executable = "/bin/false";
  const SweepResult r = RunSweep(s, {});
  EXPECT_EQ(r.runs, 3);
  EXPECT_EQ(r.not_ran, 3);
  EXPECT_EQ(r.successes, 0);
  json j = ReadJson(fs::path(dir) / "sweep.json");
  for (const auto& run : j["runs"]) {
    EXPECT_EQ(run["status"], "error");
    EXPECT_EQ(run["exit_code"], 1);
    EXPECT_EQ(run["success"], false);
    EXPECT_TRUE(run["summary"].is_null());
  }
  EXPECT_EQ(j["aggregate"]["success_wilson95"][1].get<double>() < 0.6, true);

  SweepSpec t = Spec(dir + "_timeout");
  t.seeds_text = "1";
  t.seeds = {1};
  t.timeout_s = 0.05;
  RunSweep(t, {});
  j = ReadJson(fs::path(dir + "_timeout") / "sweep.json");
  EXPECT_EQ(j["runs"][0]["status"], "timeout");
  EXPECT_EQ(j["runs"][0]["signal"], SIGKILL);
  EXPECT_TRUE(j["runs"][0]["exit_code"].is_null());

  SweepSpec f = Spec(dir + "_illegal");
  f.scenario_file = Source("config/scenarios/illegal_acquire.yaml");
  f.seeds_text = "1";
  f.seeds = {1};
  const SweepResult fr = RunSweep(f, {});
  EXPECT_EQ(fr.not_ran, 0);
  j = ReadJson(fs::path(dir + "_illegal") / "sweep.json");
  EXPECT_EQ(j["runs"][0]["status"], "ran");
  EXPECT_EQ(j["runs"][0]["exit_code"], 1);
  EXPECT_EQ(j["runs"][0]["outcome"], "failed");
  EXPECT_EQ(j["runs"][0]["success"], false);
  EXPECT_THAT(j["runs"][0]["success_detail"].get<std::string>(), HasSubstr("outcome failed"));
}

TEST(SweepCliTest, BadInputExitsWithCode2) {
  const std::string out = testing_files::ProcessTempDir() + "sweep_bad";
  fs::remove_all(out);  // a previous run's result must not pass for this one
  const std::string file = Source("config/scenarios/illegal_acquire.yaml");
  EXPECT_EQ(RunCli("sweep " + file + " --seeds 3-1 --out " + out), 2);
  EXPECT_EQ(RunCli("sweep " + file + " --seeds 1-2 --shard 3/2 --out " + out), 2);
  EXPECT_EQ(RunCli("sweep /nonexistent.yaml --seeds 1 --out " + out), 2);
  EXPECT_EQ(RunCli("sweep " + file + " --seeds 1,x --out " + out), 2);
  EXPECT_EQ(RunCli("scenario " + file + " --zero-offset-deg 9"), 2);
  EXPECT_FALSE(fs::exists(fs::path(out) / "sweep.json"));
  // And a good one through the CLI: exit 0 although the scenario fails (it ran).
  EXPECT_EQ(RunCli("sweep " + file + " --seeds 4 --jobs 1 --out " + out), 0);
  EXPECT_EQ(ReadJson(fs::path(out) / "sweep.json")["runs"][0]["outcome"], "failed");
}

}  // namespace
}  // namespace tactus::app
