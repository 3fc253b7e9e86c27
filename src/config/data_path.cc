#include "tactus/config/data_path.h"

#include <cstdlib>
#include <filesystem>

namespace tactus::config {

std::string DataPath(const std::string& relative, const std::string& source_root,
                     const std::string& install_root) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TACTUS_DATA_DIR"); env != nullptr && *env != '\0')
    return (fs::path(env) / relative).string();
  fs::path root(source_root);
  if (root.is_relative()) {
    // Relative to the running executable (the build tree may have been moved with it).
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    root = ec ? fs::path() : (exe.parent_path() / root).lexically_normal();
  }
  if (!root.empty()) {
    const fs::path source = root / relative;
    if (fs::exists(source)) return source.string();
  }
  return (fs::path(install_root) / relative).string();
}

}  // namespace tactus::config
