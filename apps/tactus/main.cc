// tactus: the command-line tool. Thin: parse, dispatch to a command group,
// map errors to exit codes.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "tactus/config/data_path.h"
#include "tactus/core/error.h"
#include "tactus/core/log.h"

namespace tactus::cli {

std::string DataPath(const GlobalOptions& g, const std::string& relative) {
  if (!g.data_dir.empty()) return (std::filesystem::path(g.data_dir) / relative).string();
  return config::DataPath(relative, TACTUS_SOURCE_DATA_DIR, TACTUS_INSTALL_DATA_DIR);
}

void QuietLog() { log::SetThreshold(log::Level::kError); }

std::string ProjectPython(const GlobalOptions& g) {
  const char* env_python = std::getenv("TACTUS_PYTHON");
  if (env_python != nullptr && *env_python != '\0') return env_python;
  const std::string venv = DataPath(g, ".venv/bin/python");
  return std::filesystem::exists(venv) ? venv : "python3";
}

bool RunProjectPython(const GlobalOptions& g, const std::vector<std::string>& args,
                      const std::string& what) {
  const std::string python = ProjectPython(g);
  const auto quote = [](const std::string& s) {
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string cmd = quote(python);
  for (const std::string& a : args) cmd += " " + quote(a);
  if (std::system((cmd + " > /dev/null").c_str()) == 0) return true;
  log::kProgram.Logf(log::Level::kWarning,
                     "%s failed: it needs %s with the tactus package (scripts/bootstrap.sh makes "
                     ".venv)",
                     what.c_str(), python.c_str());
  return false;
}

bool RunReportTool(const GlobalOptions& g, const std::string& dir) {
  return RunProjectPython(g, {DataPath(g, "scripts/tactus_report.py"), dir},
                          "the report tool on " + dir);
}

}  // namespace tactus::cli

int main(int argc, char** argv) {
  using tactus::cli::GlobalOptions;
  using tactus::log::Level;
  // One-shot commands: no wall clock on their lines; `--quiet` raises the
  // threshold where a command has it.
  tactus::log::Configure({.program = "tactus", .wall_clock = false});
  CLI::App app{"tactus: kinematics, planning and control tools for the tactus hand"};
  app.require_subcommand(1);
  app.fallthrough();  // --json and --data-dir may follow the subcommand, as in `tactus fk ...
                      // --json`
  GlobalOptions g;
  app.add_flag("--json", g.json, "print one JSON object");
  app.add_option("--data-dir", g.data_dir,
                 "root of config/ and models/ (default: $TACTUS_DATA_DIR, the source tree, "
                 "or the install prefix)");
  tactus::cli::RegisterKinematicsCommands(app, g);
  tactus::cli::RegisterPlanningCommands(app, g);
  tactus::cli::RegisterFuzzyCommands(app, g);
  tactus::cli::RegisterManipulationCommands(app, g);
  tactus::cli::RegisterRenderCommands(app, g);
  tactus::cli::RegisterClientCommands(app, g);
  tactus::cli::RegisterScenarioCommands(app, g);
  tactus::cli::RegisterSweepCommands(app, g);

  auto report = [&](const std::string& what, int code) {
    tactus::log::kProgram.Write(Level::kError, std::nullopt, what);
    if (g.json) std::cout << nlohmann::json{{"error", what}}.dump() << '\n';
    return code;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version are "errors" with exit code 0.
    if (e.get_exit_code() == 0) return app.exit(e);
    return report(e.what(), 2);
  } catch (const tactus::cli::ExitStatus& e) {
    tactus::log::kProgram.Write(Level::kNotice, std::nullopt, e.what());
    return e.code();
  } catch (const tactus::cli::UsageError& e) {
    return report(e.what(), 2);
  } catch (const tactus::ConfigError& e) {
    return report(e.what(), 2);
  } catch (const tactus::InvalidArgument& e) {
    return report(e.what(), 2);
  } catch (const std::exception& e) {
    return report(e.what(), 1);
  }
  return 0;
}
