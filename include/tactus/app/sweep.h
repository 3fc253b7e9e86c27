#pragma once
/// @file
/// Seed sweeps of a scenario: one child process per seed, at most `jobs` at once, summaries
/// aggregated into `sweep.json`, shardable and mergeable; no seed is ever left out. Set-up errors
/// throw `InvalidArgument`, I/O errors `Error`. How: docs/scenarios.md, "Sweeps".

#include <csignal>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace tactus::app {

/// Parses "1-20,25,30-32": comma-separated seeds and inclusive ranges A-B
/// (A ≤ B), in the order given. @throws InvalidArgument for malformed text, a
/// seed listed twice, or more than 100000 seeds.
std::vector<std::uint64_t> ParseSeedList(const std::string& text);

/// Shard `index` of `count` (1-based, as job arrays number tasks).
struct Shard {
  int index = 1;
  int count = 1;
};

/// Parses "i/n" with 1 ≤ i ≤ n. @throws InvalidArgument otherwise.
Shard ParseShard(const std::string& text);

/// The seeds of one shard: the k-th seed of the list (0-based) belongs to
/// shard (k mod n) + 1, so shards differ in size by at most one and every
/// seed is in exactly one shard.
std::vector<std::uint64_t> ShardSeeds(const std::vector<std::uint64_t>& seeds, Shard shard);

/// Wilson score interval for `successes` of `n` trials at normal quantile `z`
/// (1.96: 95 %). n = 0 gives [0, 1].
struct Interval {
  double low = 0.0;
  double high = 1.0;
};
Interval WilsonInterval(int successes, int n, double z = 1.959963984540054);

/// Value at fraction `q` of sorted `values` by the nearest-rank method
/// (the ⌈q·n⌉-th smallest). Empty: NaN.
double NearestRank(std::vector<double> values, double q);

struct SweepSpec {
  std::string scenario_file;
  std::string scenario_name;         ///< from the loaded scenario
  std::string seeds_text;            ///< as given, e.g. "1-20"
  std::vector<std::uint64_t> seeds;  ///< the whole list (all shards)
  bool sharded = false;              ///< write a shard file instead of sweep.json
  Shard shard;
  std::string executable;               ///< the tactus binary each child runs
  std::vector<std::string> child_args;  ///< appended to every child (overrides, --data-dir)
  std::string out_dir;
  int jobs = 1;            ///< children at once, ≥ 1
  double timeout_s = 0.0;  ///< wall time per child before it is killed; 0: none
  bool keep_csv = false;   ///< let children write trajectory.csv
};

struct SweepOptions {
  std::ostream* progress = nullptr;  ///< done/total, failures, ETA; null: quiet
  /// Polled; when it becomes nonzero the children are killed and the sweep
  /// ends with `interrupted` (the CLI's SIGINT/SIGTERM handler sets it).
  const volatile std::sig_atomic_t* stop = nullptr;
};

struct SweepResult {
  std::string file;   ///< sweep.json or shard-i-of-n.json written
  std::string json;   ///< its content
  std::string table;  ///< a short text table of the runs and the aggregate
  int runs = 0;       ///< seeds in this result
  int not_ran = 0;    ///< crashed, timed out, could not start, or interrupted
  int successes = 0;
  bool interrupted = false;
  /// Merged only: the command that reruns each failed or missing shard.
  std::vector<std::string> rerun_commands;
};

/// Runs the seeds of `spec` (its shard when sharded) and writes the result
/// into `spec.out_dir`. @throws InvalidArgument for a bad spec, Error for I/O.
SweepResult RunSweep(const SweepSpec& spec, const SweepOptions& options);

/// Merges the shard files (`shard-*-of-*.json`) found in `dirs` into
/// `out_dir/sweep.json`. A missing shard's seeds are recorded as `missing`, and
/// every missing or failed shard is named in `shards_to_rerun` with the command
/// that reruns it. @throws InvalidArgument when the shards do not belong to one
/// sweep or a shard is given twice.
SweepResult MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace tactus::app
