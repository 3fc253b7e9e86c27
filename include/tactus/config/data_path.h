#pragma once
/// @file
/// Where the apps find config/ and models/: $TACTUS_DATA_DIR when set, else
/// the source tree the binary was built from when it still exists, else the
/// install prefix's share/tactus (`--data-dir` of the tactus CLI overrides all three).

#include <string>

namespace tactus::config {

/// `relative` (e.g. "config/tactusd.yaml") under the first of those roots. A relative
/// `source_root` is taken from the running executable's directory (how the apps are
/// built: cmake/TactusHelpers.cmake), an absolute one as it is.
std::string DataPath(const std::string& relative, const std::string& source_root,
                     const std::string& install_root);

}  // namespace tactus::config
