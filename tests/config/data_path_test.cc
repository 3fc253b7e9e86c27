// Where the apps find config/ and models/ (config::DataPath).
#include "tactus/config/data_path.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace tactus::config {
namespace {

namespace fs = std::filesystem;

class DataPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("TACTUS_DATA_DIR");
    exe_dir_ = fs::read_symlink("/proc/self/exe").parent_path();
    root_ = fs::temp_directory_path() / ("tactus_data_path_" + std::to_string(getpid()));
    fs::create_directories(root_ / "config");
    std::ofstream(root_ / "config" / "x.yaml") << "a: 1\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path exe_dir_, root_;
};

TEST_F(DataPathTest, AnAbsoluteSourceRootIsTakenAsItIs) {
  EXPECT_EQ(DataPath("config/x.yaml", root_.string(), "/nonexistent"),
            (root_ / "config/x.yaml").string());
}

TEST_F(DataPathTest, ARelativeSourceRootIsTakenFromTheExecutable) {
  const fs::path rel = root_.lexically_relative(exe_dir_);
  ASSERT_TRUE(rel.is_relative());
  EXPECT_EQ(fs::path(DataPath("config/x.yaml", rel.string(), "/nonexistent")),
            (root_ / "config/x.yaml").lexically_normal());
}

TEST_F(DataPathTest, FallsBackToTheInstallRootWhenTheSourceHasNoSuchFile) {
  const fs::path rel = root_.lexically_relative(exe_dir_);
  EXPECT_EQ(DataPath("config/missing.yaml", rel.string(), "/opt/share/tactus"),
            "/opt/share/tactus/config/missing.yaml");
}

TEST_F(DataPathTest, TheEnvironmentOverridesBoth) {
  setenv("TACTUS_DATA_DIR", "/somewhere", 1);
  EXPECT_EQ(DataPath("config/x.yaml", root_.string(), "/opt"), "/somewhere/config/x.yaml");
  unsetenv("TACTUS_DATA_DIR");
}

}  // namespace
}  // namespace tactus::config
