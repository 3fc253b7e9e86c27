// libFuzzer on the YAML loaders users write for: the daemon config (LoadDaemonConfig) and, built
// with TACTUS_FUZZ_SCENARIO, scenarios (LoadScenario). The input is written as the file the
// loader reads, beside links to the rest of config/, so that relative references resolve. Any
// exception other than tactus::Error (what the programs report and exit 2 on), any crash,
// leak or sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tactus/app/daemon_config.h"
#include "tactus/app/scenario.h"
#include "tactus/core/error.h"

namespace fs = std::filesystem;

namespace {
fs::path g_input;
fs::path g_root;  // removed at exit (links only: remove_all does not follow them)
void RemoveRoot() {
  std::error_code ignored;
  fs::remove_all(g_root, ignored);
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A private copy of config/'s layout: links to every entry, and a real folder for the input.
  char pattern[] = "/tmp/tactus-config-fuzz-XXXXXX";
  const fs::path root = mkdtemp(pattern);
  g_root = root;
  std::atexit(RemoveRoot);
  const fs::path dir = root / "config";
  fs::create_directory(dir);
  const fs::path config = fs::path(TACTUS_SOURCE_DIR) / "config";
  for (const auto& entry : fs::directory_iterator(config))
    if (entry.path().filename() != "scenarios")
      fs::create_symlink(entry.path(), dir / entry.path().filename());
  fs::create_symlink(fs::path(TACTUS_SOURCE_DIR) / "models", root / "models");
#ifdef TACTUS_FUZZ_SCENARIO
  fs::create_directory(dir / "scenarios");
  g_input = dir / "scenarios" / "fuzz.yaml";
#else
  fs::remove(dir / "tactusd.yaml");
  g_input = dir / "tactusd.yaml";
#endif
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::ofstream(g_input, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
#ifdef TACTUS_FUZZ_SCENARIO
    (void)tactus::app::LoadScenario(g_input.string());
#else
    (void)tactus::app::LoadDaemonConfig(g_input.string());
#endif
  } catch (const tactus::Error&) {
    // A refusal with a message: what a bad file must get.
  }
  return 0;
}
