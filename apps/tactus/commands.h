#pragma once
// The `tactus` command-line tool is a set of command groups, one file each
// (cmd_<group>.cc), registered in main.cc. A command prints one JSON object
// with --json, or readable text without it.
//
// Exit codes: 0 success, 1 runtime failure, 2 bad input (usage, values,
// config, unreachable pose) — see UsageError.

#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace tactus::cli {

/// Bad input from the user: printed as "tactus: error: <what>", exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The command already printed its output (e.g. a scenario's JSON summary) and
/// ends with `code`; `what` goes to stderr only, so stdout stays one JSON object.
class ExitStatus : public std::runtime_error {
 public:
  ExitStatus(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

/// Options every command shares.
struct GlobalOptions {
  bool json = false;
  /// Root of config/ and models/; default: the source or install data dir.
  std::string data_dir;
};

/// For `--quiet`: from here on only errors reach stderr (docs/logging.md).
void QuietLog();

/// Default path of a file under the data dir (config/testbed.yaml, ...).
std::string DataPath(const GlobalOptions& g, const std::string& relative);

/// The project's Python: $TACTUS_PYTHON, else .venv (scripts/bootstrap.sh), else python3.
std::string ProjectPython(const GlobalOptions& g);
/// Runs it with `args` (stdout discarded); false, after a warning naming `what` and the
/// Python, when it failed.
bool RunProjectPython(const GlobalOptions& g, const std::vector<std::string>& args,
                      const std::string& what);
/// The report tool (scripts/tactus_report.py: plots and index.html) on a folder.
bool RunReportTool(const GlobalOptions& g, const std::string& dir);

void RegisterKinematicsCommands(CLI::App& app, GlobalOptions& g);
void RegisterPlanningCommands(CLI::App& app, GlobalOptions& g);
void RegisterFuzzyCommands(CLI::App& app, GlobalOptions& g);
void RegisterClientCommands(CLI::App& app, GlobalOptions& g);
void RegisterManipulationCommands(CLI::App& app, GlobalOptions& g);
void RegisterScenarioCommands(CLI::App& app, GlobalOptions& g);
void RegisterRenderCommands(CLI::App& app, GlobalOptions& g);
void RegisterSweepCommands(CLI::App& app, GlobalOptions& g);

}  // namespace tactus::cli
