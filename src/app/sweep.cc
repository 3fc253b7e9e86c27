// Seed sweeps: one `tactus scenario` child per seed, aggregated (docs/scenarios.md "Sweeps").
#include "tactus/app/sweep.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tactus/app/scenario.h"
#include "tactus/core/error.h"
#include "tactus/core/number_text.h"

extern char** environ;

namespace tactus::app {
namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxSeeds = 100000;
constexpr auto kPollPeriod = std::chrono::milliseconds(20);
constexpr double kKillGrace_s = 2.0;  // SIGTERM, then SIGKILL after this

std::uint64_t ParseSeed(const std::string& item, const std::string& text) {
  if (item.empty() || item.size() > 15 ||
      !std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw InvalidArgument("seed list '" + text + "': '" + item +
                          "' is not a seed (a non-negative integer, at most 15 digits)");
  return std::stoull(item);
}

std::string SeedDir(std::uint64_t seed) { return "seed-" + std::to_string(seed); }

std::string ShardFileName(Shard s) {
  return "shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".json";
}

// One child in flight.
struct Child {
  std::size_t slot = 0;  // index into the runs
  pid_t pid = -1;
  Clock::time_point start;
  bool timed_out = false;
  bool killed = false;  // interrupted by the stop flag
  Clock::time_point term_sent;
};

// What one seed produced, read back from its summary.
json RunEntry(std::uint64_t seed, const std::string& status, int exit_code, int signal,
              double wall_s, const fs::path& dir) {
  json e = {{"seed", seed},
            {"status", status},
            {"exit_code", exit_code >= 0 ? json(exit_code) : json(nullptr)},
            {"signal", signal > 0 ? json(signal) : json(nullptr)}};
  json summary;
  const fs::path sfile = dir / SeedDir(seed) / "summary.json";
  if (status == "ran") {
    std::ifstream in(sfile);
    summary = json::parse(in, nullptr, false);
    if (summary.is_discarded() || !summary.is_object()) {
      e["status"] = "bad-summary";
      summary = json();
    }
  }
  const json obj = summary.is_object() ? summary.value("object", json::object()) : json::object();
  auto get = [](const json& j, const char* key) {
    return j.contains(key) ? j[key] : json(nullptr);
  };
  e["outcome"] = get(summary, "outcome");
  e["success"] = summary.is_object() && summary.contains("success")
                     ? summary["success"].value("passed", false)
                     : false;
  e["success_detail"] = summary.is_object() && summary.contains("success")
                            ? summary["success"].value("detail", "")
                            : "no summary (" + e["status"].get<std::string>() + ")";
  e["rotation_about_axis_rad"] = get(obj, "rotation_about_axis_rad");
  e["rotation_commanded_rad"] = get(obj, "rotation_commanded_rad");
  e["rotation_error_rad"] = get(obj, "rotation_error_rad");
  e["off_axis_rotation_rad"] = get(obj, "off_axis_rotation_rad");
  e["dropped"] = get(obj, "dropped");
  e["drop_cause"] = get(obj, "drop_cause");
  e["dropped_at_s"] = get(obj, "dropped_at_s");
  e["sim_time_s"] = get(summary, "sim_time_s");
  e["summary"] = summary.is_object() ? json((fs::path(SeedDir(seed)) / "summary.json").string())
                                     : json(nullptr);
  e["log"] = (fs::path(SeedDir(seed)) / "log.txt").string();
  e["wall_time_s"] = wall_s;
  return e;
}

// p50, p90 and max by nearest rank (and the total, for wall time) of `values`.
json Quantiles(const std::vector<double>& values, bool total) {
  json q = {{"n", values.size()}};
  if (values.empty()) return q;
  q["p50"] = NearestRank(values, 0.5);
  q["p90"] = NearestRank(values, 0.9);
  q["max"] = *std::max_element(values.begin(), values.end());
  if (total) {
    double sum = 0.0;
    for (const double v : values) sum += v;
    q["total"] = sum;
  }
  return q;
}

json Aggregate(const json& runs) {
  int n = 0, ran = 0, successes = 0, drops = 0;
  std::vector<double> abs_err, wall, sim;
  std::map<std::string, int> outcomes, statuses, causes;
  for (const auto& r : runs) {
    ++n;
    ++statuses[r["status"].get<std::string>()];
    if (r["status"] == "ran") {
      ++ran;
      if (r["wall_time_s"].is_number()) wall.push_back(r["wall_time_s"].get<double>());
      if (r["sim_time_s"].is_number()) sim.push_back(r["sim_time_s"].get<double>());
    }
    if (r["success"].get<bool>()) ++successes;
    if (r["outcome"].is_string()) ++outcomes[r["outcome"].get<std::string>()];
    if (r["dropped"].is_boolean() && r["dropped"].get<bool>()) {
      ++drops;
      if (r["drop_cause"].is_string()) ++causes[r["drop_cause"].get<std::string>()];
    }
    if (r["rotation_error_rad"].is_number())
      abs_err.push_back(std::abs(r["rotation_error_rad"].get<double>()));
  }
  const Interval w = WilsonInterval(successes, n);
  json err = {{"n", abs_err.size()}};
  if (!abs_err.empty()) {
    double sum = 0.0;
    for (const double e : abs_err) sum += e;
    err["mean_abs_rad"] = sum / static_cast<double>(abs_err.size());
    err["median_abs_rad"] = NearestRank(abs_err, 0.5);
    err["p95_abs_rad"] = NearestRank(abs_err, 0.95);
    err["max_abs_rad"] = *std::max_element(abs_err.begin(), abs_err.end());
  }
  return {{"runs", n},
          {"ran", ran},
          {"statuses", statuses},
          {"outcomes", outcomes},
          {"successes", successes},
          {"success_rate", n > 0 ? json(static_cast<double>(successes) / n) : json(nullptr)},
          {"success_wilson95", {w.low, w.high}},
          {"rotation_error", err},
          {"drops", drops},
          {"drop_causes", causes},
          {"wall_time_s", Quantiles(wall, true)},
          {"sim_time_s", Quantiles(sim, false)}};
}

std::string Fixed(const json& v, double scale, int decimals) {
  if (!v.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v.get<double>() * scale);
  return buf;
}

std::string Table(const json& doc) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  std::ostringstream t;
  char line[256];
  std::snprintf(line, sizeof line, "%8s  %-11s %-10s %9s %8s %-13s %8s %8s  %s\n", "seed", "status",
                "outcome", "rot[deg]", "err[deg]", "dropped", "sim[s]", "wall[s]", "success");
  t << line;
  for (const auto& r : doc["runs"]) {
    const std::string dropped =
        !r["dropped"].is_boolean() ? "-"
        : r["dropped"].get<bool>()
            ? r["drop_cause"].is_string() ? r["drop_cause"].get<std::string>() : "yes"
            : "no";
    std::snprintf(line, sizeof line, "%8llu  %-11s %-10s %9s %8s %-13s %8s %8s  %s\n",
                  static_cast<unsigned long long>(r["seed"].get<std::uint64_t>()),
                  r["status"].get<std::string>().c_str(),
                  r["outcome"].is_string() ? r["outcome"].get<std::string>().c_str() : "-",
                  Fixed(r["rotation_about_axis_rad"], kDeg, 2).c_str(),
                  Fixed(r["rotation_error_rad"], kDeg, 2).c_str(), dropped.c_str(),
                  Fixed(r["sim_time_s"], 1.0, 2).c_str(), Fixed(r["wall_time_s"], 1.0, 1).c_str(),
                  r["success"].get<bool>() ? "yes" : "no");
    t << line;
  }
  const json& a = doc["aggregate"];
  const int n = a["runs"].get<int>();
  std::snprintf(line, sizeof line, "success %d/%d = %s %% (Wilson 95 %%: %s-%s %%); drops %d",
                a["successes"].get<int>(), n, Fixed(a["success_rate"], 100.0, 1).c_str(),
                Fixed(a["success_wilson95"][0], 100.0, 1).c_str(),
                Fixed(a["success_wilson95"][1], 100.0, 1).c_str(), a["drops"].get<int>());
  t << line;
  const json& e = a["rotation_error"];
  if (e["n"].get<int>() > 0)
    t << "; |error| mean " << Fixed(e["mean_abs_rad"], kDeg, 2) << " deg, median "
      << Fixed(e["median_abs_rad"], kDeg, 2) << " deg, p95 " << Fixed(e["p95_abs_rad"], kDeg, 2)
      << " deg";
  const int not_ran = n - a["ran"].get<int>();
  if (not_ran > 0) t << "; " << not_ran << " seed(s) did not run to a summary";
  t << '\n';
  const json& w = a["wall_time_s"];
  const json& st = a["sim_time_s"];
  if (w["n"].get<int>() > 0)
    t << "per run: wall median " << Fixed(w["p50"], 1.0, 1) << " s, p90 " << Fixed(w["p90"], 1.0, 1)
      << " s, max " << Fixed(w["max"], 1.0, 1) << " s; sim median " << Fixed(st["p50"], 1.0, 1)
      << " s, p90 " << Fixed(st["p90"], 1.0, 1) << " s, max " << Fixed(st["max"], 1.0, 1)
      << " s\n";
  for (const auto& r : doc.value("shards_to_rerun", json::array()))
    t << "shard " << r["shard"].get<std::string>() << " " << r["reason"].get<std::string>()
      << "; rerun: " << r["command"].get<std::string>() << '\n';
  return t.str();
}

SweepResult Finish(const json& doc, const fs::path& file) {
  SweepResult r;
  r.file = file.string();
  r.json = doc.dump(2);
  std::ofstream out(file);
  out << r.json << '\n';
  if (!out) throw Error("cannot write " + file.string());
  r.table = Table(doc);
  const json& a = doc["aggregate"];
  r.runs = a["runs"].get<int>();
  r.not_ran = r.runs - a["ran"].get<int>();
  r.successes = a["successes"].get<int>();
  return r;
}

// The part of a sweep file that says which sweep it is (the same in every shard).
json Header(const SweepSpec& s) {
  return {{"scenario", s.scenario_name},
          {"scenario_file", fs::path(s.scenario_file).filename().string()},
          {"scenario_sha256", Sha256File(s.scenario_file)},
          {"seeds", s.seeds_text},
          {"seed_count", s.seeds.size()},
          {"child_args", s.child_args},
          {"timeout_s", s.timeout_s > 0.0 ? json(s.timeout_s) : json(nullptr)}};
}

// The command line that runs `shard` of `spec` again, as argv: recorded in each
// shard file so that the merge can name it for a failed or missing shard.
json RerunArgv(const SweepSpec& s, Shard shard) {
  json argv = json::array({s.executable});
  json options = json::array();
  for (std::size_t i = 0; i < s.child_args.size(); ++i) {
    if (s.child_args[i] == "--data-dir" && i + 1 < s.child_args.size()) {
      argv.push_back("--data-dir");  // the CLI's global option: before the subcommand
      argv.push_back(s.child_args[++i]);
    } else {
      options.push_back(s.child_args[i]);
    }
  }
  for (const std::string& a :
       {std::string("sweep"), s.scenario_file, std::string("--seeds"), s.seeds_text,
        std::string("--shard"), std::to_string(shard.index) + "/" + std::to_string(shard.count),
        std::string("--out"), fs::absolute(s.out_dir).string(), std::string("--jobs"),
        std::to_string(s.jobs)})
    argv.push_back(a);
  if (s.timeout_s > 0.0) argv.insert(argv.end(), {"--timeout", ExactNumberText(s.timeout_s)});
  if (s.keep_csv) argv.push_back("--csv");
  for (const auto& o : options) argv.push_back(o);
  return argv;
}

// argv as one line for a POSIX shell: each word single-quoted unless plain.
std::string ShellLine(const json& argv) {
  std::string line;
  for (const auto& a : argv) {
    const std::string w = a.get<std::string>();
    const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) ||
             (c != '\0' && std::strchr("-_./=:,+@%", c) != nullptr);
    });
    if (!line.empty()) line += ' ';
    if (plain) {
      line += w;
    } else {
      line += '\'';
      for (const char c : w) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
      line += '\'';
    }
  }
  return line;
}

std::string Eta(double seconds) {
  char buf[32];
  if (seconds >= 3600)
    std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  else if (seconds >= 60)
    std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60);
  else
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  return buf;
}

// Per seed: status, exit code, signal, wall time; filled as children end.
struct Slot {
  std::string status = "not-run";
  int exit_code = -1, signal = 0;
  double wall_s = 0.0;
};

// The children of one sweep, one per seed, at most `spec.jobs` at once,
// polled every kPollPeriod; `spec` and `options` must outlive it.
class ChildPool {
 public:
  ChildPool(const SweepSpec& spec, const SweepOptions& options, std::vector<std::uint64_t> seeds,
            fs::path dir)
      : spec_(&spec),
        options_(&options),
        seeds_(std::move(seeds)),
        dir_(std::move(dir)),
        start_(Clock::now()),
        slots_(seeds_.size()) {}

  // Runs every seed (or until the stop flag), then returns.
  void Run();
  // The sweep (or shard) file, written.
  SweepResult Write() const;

 private:
  bool StopRequested() const { return options_->stop != nullptr && *options_->stop != 0; }
  void Report(const std::string& text) const {
    if (options_->progress != nullptr)
      *options_->progress << "sweep: " << text << '\n' << std::flush;
  }
  void Announce() const;
  void StopAll();
  void Spawn(std::size_t k);
  bool Poll(Child* c, Clock::time_point now);
  void Ended(const Child& c, pid_t got, int st, double age, Clock::time_point now);

  const SweepSpec* spec_;
  const SweepOptions* options_;
  std::vector<std::uint64_t> seeds_;
  fs::path dir_;
  Clock::time_point start_;
  std::vector<Slot> slots_;
  std::vector<Child> running_;
  std::size_t next_ = 0, done_ = 0;
  int failures_ = 0;
  bool interrupted_ = false;
};

void ChildPool::Announce() const {
  const SweepSpec& spec = *spec_;
  Report("'" + spec.scenario_name + "', " + std::to_string(seeds_.size()) + " seed(s)" +
         (spec.sharded ? " (shard " + std::to_string(spec.shard.index) + "/" +
                             std::to_string(spec.shard.count) + " of " +
                             std::to_string(spec.seeds.size()) + ")"
                       : "") +
         ", " + std::to_string(spec.jobs) + " at once, into " + dir_.string());
}

void ChildPool::Run() {
  Announce();
  while (next_ < seeds_.size() || !running_.empty()) {
    if (StopRequested() && !interrupted_) StopAll();
    while (!interrupted_ && next_ < seeds_.size() &&
           running_.size() < static_cast<std::size_t>(spec_->jobs))
      Spawn(next_++);
    if (interrupted_) next_ = seeds_.size();  // the rest stay not-run
    const auto now = Clock::now();
    for (auto it = running_.begin(); it != running_.end();)
      it = Poll(&*it, now) ? running_.erase(it) : std::next(it);
    if (!running_.empty()) std::this_thread::sleep_for(kPollPeriod);
  }
}

void ChildPool::StopAll() {
  interrupted_ = true;
  Report("interrupted: stopping " + std::to_string(running_.size()) + " child(ren)");
  for (auto& c : running_) {
    ::kill(c.pid, SIGTERM);
    c.killed = true;
    c.term_sent = Clock::now();
  }
}

// `tactus scenario FILE --seed S --json --out DIR [--no-csv] <child args>`.
std::vector<std::string> ChildArgs(const SweepSpec& spec, std::uint64_t seed,
                                   const fs::path& sdir) {
  std::vector<std::string> args = {spec.executable, "scenario",           spec.scenario_file,
                                   "--seed",        std::to_string(seed), "--json",
                                   "--out",         sdir.string()};
  if (!spec.keep_csv) args.push_back("--no-csv");
  args.insert(args.end(), spec.child_args.begin(), spec.child_args.end());
  return args;
}

void ChildPool::Spawn(std::size_t k) {
  const SweepSpec& spec = *spec_;
  const std::uint64_t seed = seeds_[k];
  const fs::path sdir = dir_ / SeedDir(seed);
  fs::create_directories(sdir);
  fs::remove(sdir / "summary.json");  // never read a previous run's summary
  std::vector<std::string> args = ChildArgs(spec, seed, sdir);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = (sdir / "log.txt").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Child c;
  c.slot = k;
  c.start = Clock::now();
  const int rc = posix_spawn(&c.pid, spec.executable.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    slots_[k].status = "spawn-failed";
    slots_[k].exit_code = 127;
    std::ofstream(log) << "sweep: cannot start " << spec.executable << ": " << std::strerror(rc)
                       << '\n';
    ++done_;
    ++failures_;
    Report("seed " + std::to_string(seed) + ": cannot start " + spec.executable);
    return;
  }
  running_.push_back(c);
}

// True when the child has ended (and is recorded); else kills it once past
// its timeout, or past the grace after a SIGTERM.
bool ChildPool::Poll(Child* c, Clock::time_point now) {
  int st = 0;
  const pid_t got = ::waitpid(c->pid, &st, WNOHANG);
  const double age = std::chrono::duration<double>(now - c->start).count();
  if (got != 0) {
    Ended(*c, got, st, age, now);
    return true;
  }
  if (!c->timed_out && !c->killed && spec_->timeout_s > 0.0 && age > spec_->timeout_s) {
    ::kill(c->pid, SIGKILL);
    c->timed_out = true;
  }
  if (c->killed && std::chrono::duration<double>(now - c->term_sent).count() > kKillGrace_s)
    ::kill(c->pid, SIGKILL);
  return false;
}

void ChildPool::Ended(const Child& c, pid_t got, int st, double age, Clock::time_point now) {
  Slot& s = slots_[c.slot];
  s.wall_s = age;
  if (got < 0) {
    s.status = "lost";
  } else if (WIFEXITED(st)) {
    s.exit_code = WEXITSTATUS(st);
    // 0: completed, 1: failed or timed out in sim time, both with a summary.
    const bool summary = fs::exists(dir_ / SeedDir(seeds_[c.slot]) / "summary.json");
    s.status = (s.exit_code == 0 || s.exit_code == 1) && summary ? "ran" : "error";
  } else if (WIFSIGNALED(st)) {
    s.signal = WTERMSIG(st);
    s.status = c.timed_out ? "timeout" : "crashed";
  }
  // Ctrl-C at a terminal reaches the children too, perhaps before we saw the flag.
  if (c.killed || (!WIFEXITED(st) && StopRequested())) s.status = "interrupted";
  ++done_;
  if (s.status != "ran") ++failures_;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta =
      elapsed / static_cast<double>(done_) * static_cast<double>(seeds_.size() - done_);
  char age_text[32];
  std::snprintf(age_text, sizeof age_text, "%.1f s", age);
  Report("[" + std::to_string(done_) + "/" + std::to_string(seeds_.size()) + "] seed " +
         std::to_string(seeds_[c.slot]) + " " + s.status +
         (s.exit_code >= 0 ? " (exit " + std::to_string(s.exit_code) + ")" : "") +
         (s.signal > 0 ? " (signal " + std::to_string(s.signal) + ")" : "") + " in " + age_text +
         "; " + std::to_string(failures_) + " failed; ETA " + Eta(eta));
}

SweepResult ChildPool::Write() const {
  const SweepSpec& spec = *spec_;
  json runs = json::array();
  for (std::size_t k = 0; k < seeds_.size(); ++k)
    runs.push_back(RunEntry(seeds_[k], slots_[k].status, slots_[k].exit_code, slots_[k].signal,
                            slots_[k].wall_s, dir_));
  json doc = {{"sweep", Header(spec)}};
  if (spec.sharded) {
    doc["shard"] = {{"index", spec.shard.index}, {"count", spec.shard.count}, {"seeds", seeds_}};
    doc["rerun_command"] = RerunArgv(spec, spec.shard);
  }
  doc["runs"] = runs;
  doc["aggregate"] = Aggregate(runs);
  doc["interrupted"] = interrupted_;
  doc["wall_time_s"] = std::chrono::duration<double>(Clock::now() - start_).count();
  SweepResult r = Finish(doc, dir_ / (spec.sharded ? ShardFileName(spec.shard) : "sweep.json"));
  r.interrupted = interrupted_;
  return r;
}

}  // namespace

std::vector<std::uint64_t> ParseSeedList(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  if (text.empty()) throw InvalidArgument("seed list is empty (e.g. 1-20,25)");
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto dash = item.find('-');
    std::uint64_t lo = 0, hi = 0;
    if (dash == std::string::npos) {
      lo = hi = ParseSeed(item, text);
    } else {
      lo = ParseSeed(item.substr(0, dash), text);
      hi = ParseSeed(item.substr(dash + 1), text);
      if (hi < lo)
        throw InvalidArgument("seed list '" + text + "': range '" + item + "' runs backwards");
    }
    if (hi - lo >= kMaxSeeds || seeds.size() + (hi - lo + 1) > kMaxSeeds)
      throw InvalidArgument("seed list '" + text + "': more than " + std::to_string(kMaxSeeds) +
                            " seeds");
    for (std::uint64_t s = lo; s <= hi; ++s) {
      if (!seen.insert(s).second)
        throw InvalidArgument("seed list '" + text + "': seed " + std::to_string(s) +
                              " is listed twice");
      seeds.push_back(s);
    }
  }
  if (!text.empty() && text.back() == ',')
    throw InvalidArgument("seed list '" + text + "': trailing comma");
  return seeds;
}

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 ||
        !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw InvalidArgument("shard '" + text + "': expected i/n with 1 <= i <= n");
    return std::stoi(s);
  };
  if (slash == std::string::npos)
    throw InvalidArgument("shard '" + text + "': expected i/n with 1 <= i <= n");
  Shard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw InvalidArgument("shard '" + text + "': expected i/n with 1 <= i <= n");
  return s;
}

std::vector<std::uint64_t> ShardSeeds(const std::vector<std::uint64_t>& seeds, Shard shard) {
  std::vector<std::uint64_t> out;
  for (std::size_t k = 0; k < seeds.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index - 1)
      out.push_back(seeds[k]);
  return out;
}

Interval WilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = n, p = successes / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double NearestRank(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

SweepResult RunSweep(const SweepSpec& spec, const SweepOptions& options) {
  if (spec.jobs < 1) throw InvalidArgument("--jobs must be >= 1, got " + std::to_string(spec.jobs));
  if (spec.seeds.empty()) throw InvalidArgument("no seeds to run");
  if (spec.out_dir.empty()) throw InvalidArgument("no output directory");
  const fs::path dir = spec.out_dir;
  fs::create_directories(dir);
  ChildPool pool(spec, options, spec.sharded ? ShardSeeds(spec.seeds, spec.shard) : spec.seeds,
                 dir);
  pool.Run();
  return pool.Write();
}

SweepResult MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<json> shards;
  std::vector<std::string> names;
  if (out_dir.empty()) throw InvalidArgument("sweep-merge: no output directory (--out)");
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw InvalidArgument("sweep-merge: '" + d + "' is not a directory");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("shard-", 0) == 0 && e.path().extension() == ".json") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f);
      json j = json::parse(in, nullptr, false);
      if (j.is_discarded() || !j.contains("shard") || !j.contains("sweep") || !j.contains("runs"))
        throw InvalidArgument("sweep-merge: '" + f.string() + "' is not a shard file");
      shards.push_back(std::move(j));
      names.push_back(f.string());
    }
  }
  if (shards.empty()) throw InvalidArgument("sweep-merge: no shard-*.json files found");
  fs::create_directories(out_dir);
  const json& header = shards.front()["sweep"];
  const int count = shards.front()["shard"]["count"].get<int>();
  std::vector<int> seen(static_cast<std::size_t>(count) + 1, 0);
  std::map<std::uint64_t, json> by_seed;
  bool interrupted = false;
  double wall = 0.0;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const json& s = shards[i];
    if (s["sweep"] != header)
      throw InvalidArgument("sweep-merge: '" + names[i] + "' belongs to another sweep than '" +
                            names[0] + "' (scenario, seeds or overrides differ)");
    const int index = s["shard"]["index"].get<int>();
    if (s["shard"]["count"].get<int>() != count || index < 1 || index > count)
      throw InvalidArgument("sweep-merge: '" + names[i] + "' is shard " + std::to_string(index) +
                            "/" + std::to_string(s["shard"]["count"].get<int>()) +
                            ", expected n = " + std::to_string(count));
    if (seen[static_cast<std::size_t>(index)]++ != 0)
      throw InvalidArgument("sweep-merge: shard " + std::to_string(index) + "/" +
                            std::to_string(count) + " given twice ('" + names[i] + "')");
    // Paths in a run are relative to its shard file's directory; keep them valid from out_dir.
    const fs::path from = fs::path(names[i]).parent_path();
    const bool same_dir = fs::weakly_canonical(from) == fs::weakly_canonical(out_dir);
    for (json r : s["runs"]) {
      if (!same_dir)
        for (const char* key : {"summary", "log"})
          if (r[key].is_string())
            r[key] =
                fs::relative(fs::absolute(from / r[key].get<std::string>()), fs::absolute(out_dir))
                    .string();
      by_seed[r["seed"].get<std::uint64_t>()] = r;
    }
    interrupted = interrupted || s.value("interrupted", false);
    wall = std::max(wall, s.value("wall_time_s", 0.0));
  }
  // A missing shard's seeds get a "missing" run each; a shard with a seed that did not run
  // to a summary is named too, with the command that reruns it.
  const std::vector<std::uint64_t> seeds = ParseSeedList(header["seeds"].get<std::string>());
  json rerun = json::array();
  const json* argv0 = nullptr;
  for (const json& s : shards)
    if (s.contains("rerun_command")) argv0 = &s["rerun_command"];
  auto command = [&](const std::string& label) {
    if (argv0 == nullptr)
      return "(the shard files name no command: rerun with --shard " + label + ")";
    json argv = *argv0;
    for (std::size_t i = 0; i + 1 < argv.size(); ++i)
      if (argv[i] == "--shard") argv[i + 1] = label;
    return ShellLine(argv);
  };
  for (int k = 1; k <= count; ++k) {
    const std::vector<std::uint64_t> own = ShardSeeds(seeds, {k, count});
    const std::string label = std::to_string(k) + "/" + std::to_string(count);
    if (seen[static_cast<std::size_t>(k)] == 0) {
      for (const std::uint64_t seed : own) {
        json e = RunEntry(seed, "missing", -1, 0, 0.0, out_dir);
        e["success_detail"] = "shard " + label + " is missing";
        e["log"] = nullptr;
        e["wall_time_s"] = nullptr;
        by_seed[seed] = e;
      }
      rerun.push_back(
          {{"shard", label}, {"reason", "missing"}, {"seeds", own}, {"command", command(label)}});
      continue;
    }
    json failed = json::array();
    for (const std::uint64_t seed : own) {
      const auto it = by_seed.find(seed);
      if (it != by_seed.end() && it->second["status"] != "ran") failed.push_back(seed);
    }
    if (!failed.empty())
      rerun.push_back({{"shard", label},
                       {"reason", "failed"},
                       {"seeds", own},
                       {"failed_seeds", failed},
                       {"command", command(label)}});
  }
  // Runs in the order of the seed list, as the unsharded sweep writes them.
  json runs = json::array();
  for (const std::uint64_t seed : seeds) {
    const auto it = by_seed.find(seed);
    if (it == by_seed.end())
      throw InvalidArgument("sweep-merge: seed " + std::to_string(seed) + " is in no shard");
    runs.push_back(it->second);
  }
  json doc = {{"sweep", header}, {"runs", runs}};
  doc["aggregate"] = Aggregate(runs);
  doc["interrupted"] = interrupted;
  doc["wall_time_s"] = wall;  // the longest shard: they ran side by side
  doc["shards_to_rerun"] = rerun;
  SweepResult r = Finish(doc, fs::path(out_dir) / "sweep.json");
  r.interrupted = interrupted;
  for (const auto& e : rerun) r.rerun_commands.push_back(e["command"].get<std::string>());
  return r;
}

}  // namespace tactus::app
