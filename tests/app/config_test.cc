#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tactus/app/daemon.h"
#include "tactus/app/daemon_config.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

std::string Source(const std::string& rel) { return std::string(TACTUS_SOURCE_DIR) + "/" + rel; }

TEST(DaemonConfigTest, TheShippedConfigLoads) {
  const DaemonConfig c = LoadDaemonConfig(Source("config/tactusd.yaml"));
  EXPECT_EQ(c.control.rate_hz, 1000.0);
  EXPECT_EQ(c.streamer.dt_exponent, 3);
  EXPECT_NEAR(c.streamer.segment_time_s(), 0.008, 1e-12);
  EXPECT_EQ(c.supervisor.lease_timeout_s, 0.25);
  EXPECT_NE(c.lcm.url.find("ttl=0"), std::string::npos);
  EXPECT_EQ(c.backend, BackendKind::kSim);
  EXPECT_EQ(c.mode, RunMode::kRealtime);
  EXPECT_EQ(c.acquire.object, AcquireObject::kBall);
  EXPECT_EQ(c.galil.boards[1].port, 5024);
  EXPECT_EQ(c.galil.boards[2].reply_timeout.count(), 200);
  EXPECT_EQ(c.commands.max_bracket_iterations, 100);
  EXPECT_TRUE(c.systemd.watchdog);
}

// Each enum's names are the config file's, in the enum's order, and parse back.
TEST(DaemonConfigTest, EnumNamesAreTheFilesAndParseBack) {
  EXPECT_STREQ(BackendName(BackendKind::kGalil), "galil");
  EXPECT_STREQ(RunModeName(RunMode::kLockstep), "lockstep");
  EXPECT_STREQ(AcquireObjectName(AcquireObject::kCube), "cube");
  EXPECT_EQ(BackendFromName("fake"), BackendKind::kFake);
  EXPECT_EQ(RunModeFromName("realtime"), RunMode::kRealtime);
  EXPECT_EQ(AcquireObjectFromName("cube"), AcquireObject::kCube);
  EXPECT_FALSE(BackendFromName("robots").has_value());
  EXPECT_FALSE(AcquireObjectFromName("teapot").has_value());
}

TEST(DaemonConfigTest, ReconfigureNamesTheModes) {
  const DaemonConfig c = LoadDaemonConfig(Source("config/tactusd.yaml"));
  EXPECT_EQ(c.manipulate.reconfigure, control::ManipulateConfig::Reconfigure::kRegrasp);
  std::ifstream in(Source("config/tactusd.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find("reconfigure: regrasp");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, std::string("reconfigure: regrasp").size(), "reconfigure: rolling");
  const std::string path = Source("config/.test_tactusd_rolling.yaml");
  std::ofstream(path) << text;
  const DaemonConfig rolling = LoadDaemonConfig(path);
  std::filesystem::remove(path);
  EXPECT_EQ(rolling.manipulate.reconfigure,
            control::ManipulateConfig::Reconfigure::kRolling);
  EXPECT_EQ(c.manipulate.roll_group, control::ManipulateConfig::RollGroup::kOne);
}

// The slip controller and gain go by grasp, then object, then the default:
// the cube's edges get the depth-input controller (seed 6.4.2) and a lower
// gain, its faces and the ball the seed's station-x controllers.
TEST(DaemonConfigTest, ControllerAndGainGoByGraspThenObject) {
  const DaemonConfig c = LoadDaemonConfig(Source("config/tactusd.yaml"));
  const auto ends_with = [](const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  const AcquireSettings& a = c.acquire;
  EXPECT_TRUE(ends_with(a.ControllerFileFor("cube_edge", "cube"), "fuzzy/slip_cube_depth.yaml"));
  EXPECT_TRUE(ends_with(a.ControllerFileFor("cube", "cube"), "fuzzy/slip_cube.yaml"));
  EXPECT_TRUE(ends_with(a.ControllerFileFor("ball", "ball"), "fuzzy/slip_ball_object.yaml"));
  EXPECT_NEAR(a.object_compliance_m_per_v, 4e-3, 1e-15);
  EXPECT_TRUE(a.measure_compliance);
  EXPECT_EQ(a.GainFor("cube_edge", "cube"), 0.15);
  EXPECT_EQ(a.GainFor("cube", "cube"), 0.3);
  EXPECT_EQ(a.Grasp(), "ball");  // acquire_grasp "": the object's own
}

// A grasp must be an acquisition of the bench and grasp the acquired object.
TEST(DaemonConfigTest, AGraspOfAnotherObjectOrNoneIsRefused) {
  DaemonConfig c = LoadDaemonConfig(Source("config/tactusd.yaml"));
  c.acquire.object = AcquireObject::kBall;
  c.acquire.grasp = "cube_edge";
  try {
    Daemon d(c, std::make_shared<comms::LcmNode>("memq://"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("supervisor.acquire_grasp: 'cube_edge' grasps the cube, "
                                         "not the ball"),
              std::string::npos)
        << e.what();
  }
  c.acquire.grasp = "cube_corner";
  EXPECT_THROW(Daemon(c, std::make_shared<comms::LcmNode>("memq://")), ConfigError);
  c.acquire.object = AcquireObject::kCube;
  c.acquire.grasp = "cube_edge";
  EXPECT_NO_THROW(Daemon(c, std::make_shared<comms::LcmNode>("memq://")));
}

struct Bad {
  const char* name;
  const char* from;
  const char* to;
  const char* expected;
};
void PrintTo(const Bad& b, std::ostream* os) { *os << b.name; }

const Bad kBad[] = {
    {"unknown_backend", "backend: sim ", "backend: robots ",
     "tactusd_unknown_backend.yaml:4: backend: value 'robots' is not one of: sim, fake, galil"},
    {"unknown_mode", "mode: realtime ", "mode: fast ",
     "mode: value 'fast' is not one of: lockstep, realtime"},
    {"unknown_object", "acquire_object: ball ", "acquire_object: teapot ",
     "supervisor.acquire_object: value 'teapot' is not one of: ball, cube"},
    {"missing_tolerance", "  tolerance_in: 0.05 ", "  tolerance: 0.05 ",
     "acquire: missing 'tolerance_m' or 'tolerance_in'"},
    {"rate_zero", "rate_hz: 1000", "rate_hz: 0", "control.rate_hz: value 0 is outside"},
    {"dt_nine", "dt: 3 ", "dt: 9 ", "streamer.dt: value 9 is outside"},
    {"approach_retries", "edge_approach_retries: 1", "edge_approach_retries: 9",
     "manipulate.edge_approach_retries: must be an integer in 0..5"},
    {"watermarks", "buffer_target_segments: 6", "buffer_target_segments: 2",
     "must exceed buffer_low_segments"},
    {"negative_speed", "[10000, 17000,", "[-10000, 17000,",
     "max_velocity_counts_s[0]: must be positive"},
    {"missing_bench", "bench: testbed.yaml", "bench: nowhere.yaml", "does not exist"},
    {"controller_for_a_teapot", "    cube: fuzzy/slip_cube.yaml", "    teapot: fuzzy/slip_cube.yaml",
     "unknown object or grasp 'teapot'"},
    {"unknown_reconfigure", "reconfigure: regrasp", "reconfigure: slide",
     "manipulate.reconfigure: value 'slide' is not one of"},
    {"unknown_roll_group", "roll_together: one ", "roll_together: two ",
     "manipulate.roll_together: value 'two' is not one of"},
    {"calibration_transit_inside_standoff", "transit_in: 1.0 ", "transit_in: 0.25 ",
     "transit must exceed standoff"},
    {"calibration_fine_over_coarse", "fine_step_in: 0.008", "fine_step_in: 0.1",
     "fine_step must be positive and at most coarse_step"},
    {"calibration_touch_out_of_range", "- [0, 30, 0]", "- [0, 95, 0]",
     "must be within +-90 degrees"},
    {"calibration_residual_zero", "max_rms_residual_in: 0.02", "max_rms_residual_in: 0",
     "max_rms_residual must be positive"},
    {"calibration_missing_load_file", "  load: \"\"", "  load: nowhere.yaml", "does not exist"},
    {"missing_cube_controller", "cube: fuzzy/slip_cube.yaml", "cube: fuzzy/none.yaml",
     "does not exist"},
    {"gain_for_a_teapot", "    cube_edge: 0.15 ", "    teapot: 0.15 ",
     "acquire.object_gains.teapot: unknown object or grasp 'teapot'"},
    {"edge_gain_zero", "    cube_edge: 0.15 ", "    cube_edge: 0 ",
     "acquire.object_gains.cube_edge: value 0 is outside"},
    // LCM matches channel names as regular expressions: with '+' in the prefix the
    // daemon heard nothing, e-stop included, after --check-config had passed.
    {"channel_prefix_regex", "channel_prefix: \"\"", "channel_prefix: \"HAND+1_\"",
     "lcm.channel_prefix: 'HAND+1_': only letters, digits and '_'"},
    {"lcm_url_bogus", "url: \"udpm://239.255.76.67:7667?ttl=0\"", "url: \"bogus\"",
     "lcm.url: 'bogus': expected PROVIDER://"},
    {"lcm_url_not_multicast", "url: \"udpm://239.255.76.67:7667?ttl=0\"",
     "url: \"udpm://10.1.2.3:7667\"", "udpm needs a multicast group and a port"},
    {"lcm_url_no_port", "url: \"udpm://239.255.76.67:7667?ttl=0\"",
     "url: \"udpm://239.255.76.67?ttl=0\"", "udpm needs a multicast group and a port"},
    // A misspelt key used to leave its default silently in force, with exit 0.
    {"misspelt_key", "  status_rate_hz: 100", "  status_rate_hz: 100\n  staus_rate_hz: 5",
     "lcm.staus_rate_hz: unknown field of 'lcm' (not read by this program: misspelt?)"},
    {"unknown_top_level_key", "seed: 1 ", "seed: 1\nbakend: galil ",
     "bakend: unknown field (not read by this program: misspelt?)"},
    {"duplicate_key", "  status_rate_hz: 100", "  status_rate_hz: 100\n  status_rate_hz: 5",
     "lcm.status_rate_hz: given twice"},
};

class BadDaemonConfigTest : public ::testing::TestWithParam<Bad> {};

TEST_P(BadDaemonConfigTest, NamesTheFieldAndValue) {
  const Bad& b = GetParam();
  std::ifstream in(Source("config/tactusd.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(b.from);
  ASSERT_NE(pos, std::string::npos) << b.from;
  text.replace(pos, std::string(b.from).size(), b.to);
  const std::string path = Source("config/.test_tactusd_") + b.name + ".yaml";
  std::ofstream(path) << text;
  try {
    LoadDaemonConfig(path);
    std::filesystem::remove(path);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    std::filesystem::remove(path);
    EXPECT_NE(std::string(e.what()).find(b.expected), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(DaemonConfigTest, BadDaemonConfigTest, ::testing::ValuesIn(kBad),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace tactus::app
