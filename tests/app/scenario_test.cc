// Headless scenarios: loading (and its errors), running through the LCM
// command path in lockstep, the summary's numbers, reproducibility, the CSV.
#include "tactus/app/scenario.h"
#include "tactus/app/daemon.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gmock/gmock.h>
#include <algorithm>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "scenario_files.h"
#include "tactus/core/units.h"

#include "tactus/app/daemon_config.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

using namespace testing_files;  // Source, WriteScenario, ExpectRefused
using json = nlohmann::json;
using ::testing::HasSubstr;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The summary without the fields that measure this machine.
json Reproducible(const std::string& summary) {
  json j = json::parse(summary);
  j.erase("wall_time_s");
  j.erase("loop");
  j.erase("csv");
  return j;
}

// Short: enable, a small move of joint 1 on every finger, home.
const char* kShortSteps = R"(seed: 3
steps:
  - enable
  - move: {joints_deg: [4, 0, 0, 0, 0, 0], timeout_s: 5}
  - home: {timeout_s: 5}
limits: {settle_s: 0.1}
)";

// A rolling run that completed with the object held, every reconfiguration
// a roll: `rolled` of them and none regrasped; its rotation about the report
// axis in `*degrees`. Call under ASSERT_NO_FATAL_FAILURE.
void ExpectRolledAndHeld(const ScenarioResult& r, int rolled, double* degrees) {
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  EXPECT_EQ(r.faults, 0u);
  EXPECT_EQ(r.reconfigurations.rolled, rolled);
  EXPECT_EQ(r.reconfigurations.regrasped, 0);
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  *degrees = *r.rotation_about_axis_rad / units::kRadiansPerDegree;
}

ScenarioOptions CsvOnly(const std::string& csv) {
  ScenarioOptions o;
  o.csv_path = csv;
  return o;
}

TEST(ScenarioTest, DefaultScenarioAcquiresAndLiftsTheBall) {
  const Scenario sc = LoadScenario(Source("config/scenarios/acquire_ball.yaml"));
  const ScenarioResult r = RunScenario(sc, {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.failed_step, -1);
  EXPECT_EQ(r.final_state, control::SupervisorState::kIdle);
  EXPECT_EQ(r.faults, 0u);
  ASSERT_EQ(r.steps.size(), 6u);
  EXPECT_EQ(r.steps[1].name, "acquire");
  EXPECT_EQ(r.steps[1].result, "interrupted");  // by the hold at 1 s
  for (std::size_t i : {0u, 2u, 3u, 4u, 5u})
    EXPECT_EQ(r.steps[i].result, "completed") << r.steps[i].name;
  for (const auto& s : r.steps) {
    if (s.seq != 0) {
      EXPECT_TRUE(s.accepted) << s.name << ": " << s.reason;
    }
  }
  EXPECT_GT(r.heartbeats, 10);
  // Acquire closed on the ball and lifted it 5 in (seed C.8); it is held, not dropped.
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  EXPECT_NEAR(r.translation_m.z(), 0.127, 0.005);
  EXPECT_LT(r.translation_m.head<2>().norm(), 2e-3);
  EXPECT_GT(r.max_pad_force_n, 0.5);
  EXPECT_LT(r.rotation_angle_rad, 0.01);
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  EXPECT_LT(std::abs(*r.rotation_about_axis_rad), 0.01);
  EXPECT_EQ(r.ode_messages, 0);
  EXPECT_GT(r.sim_time_s, 2.0);
  EXPECT_EQ(r.ticks, static_cast<std::int64_t>(std::lround(r.sim_time_s * 1000.0)));
  EXPECT_EQ(r.loop.ticks, static_cast<std::uint64_t>(r.ticks));
  EXPECT_GT(r.loop.compute_max_ns, 0);

  const json j = json::parse(r.json);
  EXPECT_EQ(j["outcome"], "completed");
  EXPECT_EQ(j["final_state"], "idle");
  // No arm link touched anything (docs/sim.md "Link collisions").
  EXPECT_EQ(j["link_contacts"]["ticks"], 0);
  EXPECT_TRUE(j["link_contacts"]["pairs"].empty());
  EXPECT_EQ(j["provenance"]["seed"], 1);
  EXPECT_EQ(j["provenance"]["files"].size(), 4u);
  EXPECT_EQ(j["provenance"]["files"][0]["sha256"],
            Sha256File(Source("config/scenarios/acquire_ball.yaml")));
  EXPECT_FALSE(j["provenance"]["git_revision"].get<std::string>().empty());
}

// The fingertip columns of the default scenario's CSV (ground truth): the
// object-frame tip is the palm-frame tip moved rigidly, and once the ball is
// held every finger touches it at a point on its surface, the tip ball's
// centre about r_o + r_f from the ball's.
// What CsvContactsSitOnTheBall saw: rows, rows with all four touching, the (skill, phase) pairs.
struct CsvContacts {
  int rows = 0;
  int held_rows = 0;
  std::set<std::pair<std::string, std::string>> phases;
};

// Every row of a ball run's trajectory CSV: the object-frame tip is the palm-frame tip moved
// rigidly; a touching finger's contact point lies on the ball's surface, between its centre
// and the tip ball's (never at the palm origin, as a separating contact once put it); a finger
// not touching has no contact point.
CsvContacts CsvContactsSitOnTheBall(const std::string& csv) {
  CsvContacts out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> col;
  {
    std::stringstream h(line);
    std::size_t k = 0;
    for (std::string name; std::getline(h, name, ',');) col[name] = k++;
  }
  const double r_o = 4.25 * 0.0254, r_f = 1.375 * 0.0254;  // testbed.yaml: ball, tip balls
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    const int row = ++out.rows;
    cells.clear();
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // an empty phase
    auto at = [&](const std::string& name) {
      return std::strtod(cells.at(col.at(name)).c_str(), nullptr);
    };
    out.phases.insert({cells.at(col.at("skill")), cells.at(col.at("phase"))});
    const Vector3 p_PoOo(at("obj_x_m"), at("obj_y_m"), at("obj_z_m"));
    int touching = 0;
    for (int f = 1; f <= 4; ++f) {
      const std::string t = "tip" + std::to_string(f), c = "contact" + std::to_string(f);
      const Vector3 p_P(at(t + "_x_m"), at(t + "_y_m"), at(t + "_z_m"));
      const Vector3 p_O(at(t + "_ox_m"), at(t + "_oy_m"), at(t + "_oz_m"));
      EXPECT_NEAR(p_O.norm(), (p_P - p_PoOo).norm(), 1e-6) << "row " << row << " finger " << f;
      if (at(c) == 1.0) {
        ++touching;
        const Vector3 c_O(at(c + "_ox_m"), at(c + "_oy_m"), at(c + "_oz_m"));
        EXPECT_NEAR(c_O.norm(), r_o, 0.005) << "row " << row << " finger " << f;
        EXPECT_NEAR(p_O.norm(), r_o + r_f, 0.01) << "row " << row << " finger " << f;
        EXPECT_GT(c_O.normalized().dot(p_O.normalized()), 0.99) << "row " << row;
      } else {
        EXPECT_TRUE(std::isnan(at(c + "_ox_m"))) << "row " << row << " finger " << f;
      }
    }
    if (touching == 4) ++out.held_rows;
  }
  return out;
}

TEST(ScenarioTest, CsvFingertipsSitOnTheBallOnceItIsHeld) {
  const std::string csv = ::testing::TempDir() + "/fingertips.csv";
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/acquire_ball.yaml")), CsvOnly(csv));
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  const CsvContacts seen = CsvContactsSitOnTheBall(csv);
  EXPECT_GT(seen.rows, 100);
  EXPECT_GT(seen.held_rows, 50);  // the lift and the hold in the air: ≥ 0.5 s with all four on
  // The phase column follows the acquire through its phases.
  for (const char* phase : {"approach", "close", "lift"})
    EXPECT_EQ(seen.phases.count({"acquire", phase}), 1u) << phase;
  EXPECT_EQ(seen.phases.count({"", ""}), 1u);  // before the acquire and after
}

TEST(ScenarioTest, KeyFramesComeAtTheStartAfterEachStepAndAtTheEnd) {
  const Scenario sc = LoadScenario(Source("config/scenarios/acquire_ball.yaml"));
  ScenarioOptions opt;
  std::vector<std::string> labels;
  double last_z = 0.0;
  opt.key_frame = [&](const std::string& label, const Daemon& d) {
    labels.push_back(label);
    ASSERT_NE(d.sim(), nullptr);
    last_z = d.sim()->bench().truth().X_PO.translation().z();
  };
  opt.frame_period_s = 1.0;
  const ScenarioResult r = RunScenario(sc, opt);
  ASSERT_EQ(r.outcome, "completed");
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels.front(), "start");
  EXPECT_EQ(labels.back(), "end");
  EXPECT_NE(std::find(labels.begin(), labels.end(), "step01_enable"), labels.end());
  EXPECT_NE(std::find(labels.begin(), labels.end(), "frame0000"), labels.end());  // t = 1 s
  EXPECT_NEAR(last_z, r.final_object_position_m.z(), 1e-9);  // the end frame sees the final pose
}

// The first step of the seed's Table 6.1 experiment: a fixed-point rotation of
// the held ball by 30 degrees about palm z (CF), measured from ground truth.
TEST(ScenarioTest, RotateScenarioTurnsTheBall30DegreesAboutZ) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/rotate_ball_z.yaml")), {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  EXPECT_NEAR(*r.rotation_about_axis_rad * 180.0 / 3.141592653589793, 30.0, 2.0);
  EXPECT_NEAR(r.rotation_angle_rad * 180.0 / 3.141592653589793, 30.0,
              2.0);  // and not about another axis
  EXPECT_EQ(r.steps[2].name, "rotate");
  EXPECT_EQ(r.steps[2].result, "completed");
  // The summary says what was commanded, for the report's rotation plot, and
  // carries the loop's compute histogram: one count per tick.
  const json j = json::parse(r.json);
  const json& cmd = j["steps"][2]["command"];
  EXPECT_NEAR(cmd["angle_rad"].get<double>(), 30.0 * 3.141592653589793 / 180.0, 1e-12);
  EXPECT_EQ(cmd["axis"], json::array({0.0, 0.0, 1.0}));
  EXPECT_FALSE(j["steps"][1].contains("command"));  // acquire commands no motion of the object
  const json& hist = j["loop"]["compute_histogram"];
  ASSERT_EQ(hist["edges_us"].size(), hist["counts"].size() + 1);
  std::uint64_t total = hist["overflow"].get<std::uint64_t>();
  for (const auto& c : hist["counts"]) total += c.get<std::uint64_t>();
  EXPECT_EQ(total, static_cast<std::uint64_t>(r.ticks));
  for (std::size_t k = 1; k < hist["edges_us"].size(); ++k)
    EXPECT_GT(hist["edges_us"][k].get<double>(), hist["edges_us"][k - 1].get<double>());
  EXPECT_LE(hist["edges_us"].back().get<double>(),
            1.07 * j["loop"]["compute_max_us"].get<double>() + 0.07);
  EXPECT_LE(hist["edges_us"].front().get<double>(), j["loop"]["compute_p50_us"].get<double>());
}

// Short versions of the headline manipulation scenarios (docs/results.md): rotations
// beyond one fixed-point step, with the fingers regrasped between steps,
// closed and open loop, measured from ground truth.
struct ShortManipulation {
  const char* name;
  const char* file;
  double command_deg;
  double tolerance_deg;
  bool released;
};

class ShortManipulationTest : public ::testing::TestWithParam<ShortManipulation> {};

TEST_P(ShortManipulationTest, ReachesTheCommandWithoutDroppingTheBall) {
  const ShortManipulation& p = GetParam();
  const std::string csv = ::testing::TempDir() + "/short_" + p.name + ".csv";
  const ScenarioResult r = RunScenario(LoadScenario(Source(p.file)), CsvOnly(csv));
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  const double got = *r.rotation_about_axis_rad * 180.0 / 3.141592653589793;
  std::printf("%s: commanded %.1f deg, measured %.2f deg\n", p.file, p.command_deg, got);
  EXPECT_NEAR(got, p.command_deg, p.tolerance_deg);
  EXPECT_NEAR(r.rotation_angle_rad * 180.0 / 3.141592653589793, std::abs(p.command_deg),
              p.tolerance_deg);  // and about no other axis
  if (p.released) {
    EXPECT_EQ(r.steps.back().name, "release");
    EXPECT_EQ(r.steps.back().result, "completed");
  }
  // Through the steps and regrasps, every contact point on the ball (no spike to the palm
  // origin at a back-off), and the phases in the CSV.
  const CsvContacts seen = CsvContactsSitOnTheBall(csv);
  EXPECT_EQ(seen.phases.count({"rotate", "step"}), 1u);
  if (r.reconfigurations.regrasped > 0) {
    EXPECT_EQ(seen.phases.count({"rotate", "regrasp back-off"}), 1u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Issue7, ShortManipulationTest,
    ::testing::Values(
        ShortManipulation{"Axis60ClosedLoopThenRelease",
                          "config/scenarios/ci/rotate_ball_axis_60.yaml", 60.0, 3.0, true},
        // open loop under-rotates (docs/results.md): a wider band
        ShortManipulation{"ThreeFingersZ30ThenRelease",
                          "config/scenarios/ci/rotate_ball_z_30_three_fingers.yaml", 30.0, 2.0,
                          true},
        ShortManipulation{"Z60WithCalibrationErrorSetsTheHoldersFirst",
                          "config/scenarios/ci/rotate_ball_z_60_calibration_error.yaml", 60.0, 3.0,
                          false},
        ShortManipulation{"Z30OpenLoop", "config/scenarios/ci/rotate_ball_z_30_open_loop.yaml",
                          30.0, 4.0, false}),
    [](const ::testing::TestParamInfo<ShortManipulation>& p) { return p.param.name; });

// `sim.object_mass_kg` reaches the simulated ball: a ten times heavier ball
// sags further in the same grasp (the slip controller's grip does not
// depend on the weight; docs/results.md "How heavy an object").
TEST(ScenarioTest, ThePadProfileAndLinkCollisionsOverridesReachTheBench) {
  const std::string file = testing_files::WriteScenario(
      "bench_overrides", "sim: {pad_profile: realistic, link_collisions: false}\n"
                         "steps: [enable]\n");
  const Scenario sc = LoadScenario(file);
  ASSERT_EQ(sc.pad_profile.value_or(""), "realistic");
  ASSERT_EQ(sc.link_collisions, std::optional<bool>(false));
  const json config = json::parse(RunScenario(sc, {}).json)["provenance"]["config"];
  EXPECT_EQ(config["pad_profile"], "realistic");
  EXPECT_EQ(config["link_collisions"], false);
  const json defaults =
      json::parse(RunScenario(LoadScenario(testing_files::WriteScenario(
                                  "bench_defaults", "steps: [enable]\n")),
                              {})
                      .json)["provenance"]["config"];
  EXPECT_EQ(defaults["pad_profile"], "nominal");
  EXPECT_EQ(defaults["link_collisions"], true);
  // A profile the bench does not have: the scenario, the field and the names it has.
  Scenario bad = sc;
  bad.pad_profile = "perfect";
  try {
    (void)RunScenario(bad, {});
    ADD_FAILURE() << "an unknown pad profile ran";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sim.pad_profile"), std::string::npos) << what;
    EXPECT_NE(what.find("perfect"), std::string::npos) << what;
    EXPECT_NE(what.find("realistic"), std::string::npos) << what;
    EXPECT_NE(what.find("bench_overrides"), std::string::npos) << what;
  }
}

TEST(ScenarioTest, AnObjectOfAnotherSizeAndFrictionIsTheSimulatorsAlone) {
  const Scenario sc = LoadScenario(testing_files::WriteScenario(
      "bigger_ball", "sim: {object_radius_in: 5.0, object_friction: 0.8}\nsteps: [enable]\n"));
  ASSERT_NEAR(sc.object_radius_m.value_or(0.0), 5.0 * 0.0254, 1e-12);
  const json object = json::parse(RunScenario(sc, {}).json)["object"];
  EXPECT_NEAR(object["radius_m"].get<double>(), 0.127, 1e-12);
  EXPECT_DOUBLE_EQ(object["mu"].get<double>(), 0.8);
  // Re-seated on the same stand: higher than the 4.25 in ball's 8.5 in, and at rest there.
  const double z = object["final_position_m"][2].get<double>();
  EXPECT_GT(z, 8.5 * 0.0254 + 0.01);
  EXPECT_LT(z, 8.5 * 0.0254 + 0.04);
  // Sizes are checked at load, and against the shape when the bench is made.
  testing_files::ExpectRefused(
      {{"tiny_ball", "sim: {object_radius_m: 0.001}\nsteps: [enable]\n", "object_radius"},
       {"slippery", "sim: {object_friction: 0}\nsteps: [enable]\n", "object_friction"}});
  Scenario boxed = sc;
  boxed.object_radius_m.reset();
  boxed.object_half_extents_m = Vector3(0.05, 0.05, 0.05);
  EXPECT_THROW((void)RunScenario(boxed, {}), ConfigError);
}

TEST(ScenarioTest, TheObjectMassOverrideReachesThePhysics) {
  const auto lifted = [](double mass_kg) {
    Scenario sc = LoadScenario(Source("config/scenarios/acquire_ball.yaml"));
    sc.object_mass_kg = mass_kg;
    const ScenarioResult r = RunScenario(sc, {});
    EXPECT_EQ(r.outcome, "completed") << r.reason;
    EXPECT_FALSE(r.dropped) << r.drop_reason;
    EXPECT_NEAR(json::parse(r.json)["object"]["mass_kg"].get<double>(), mass_kg, 1e-12);
    return r.lifted_height_m.value_or(0.0);
  };
  const double light = lifted(0.3), heavy = lifted(3.0);
  std::printf("lifted centre: 0.3 kg at %.2f mm, 3 kg at %.2f mm\n", light * 1e3, heavy * 1e3);
  EXPECT_GT(light - heavy, 0.2e-3);
  EXPECT_LT(light - heavy, 5e-3);
}

// The object's weight as a slip-controller input (seed 6.4.2;
// config/scenarios/ci/rotate_heavy_ball_weight.yaml): a 3 kg ball goes
// round 90° when the controller is told its mass, and drops when it is
// told the bench's 0.3 kg (the seed's controller then).
TEST(ScenarioTest, AHeavyBallIsHeldWhenTheSlipControllerKnowsItsWeight) {
  const Scenario told = LoadScenario(Source("config/scenarios/ci/rotate_heavy_ball_weight.yaml"));
  const ScenarioResult r = RunScenario(told, {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  const double got = *r.rotation_about_axis_rad / units::kRadiansPerDegree;
  Scenario blind = told;
  bool changed = false;
  for (ScenarioStep& step : blind.steps)
    if (step.command.kind == control::CommandKind::kSetParameter) {
      step.command.value = 0.3;
      changed = true;
    }
  ASSERT_TRUE(changed);
  const ScenarioResult b = RunScenario(blind, {});
  std::printf("3 kg ball: %.2f deg of 90 told its weight; told 0.3 kg: %s, dropped %d\n", got,
              b.outcome.c_str(), b.dropped ? 1 : 0);
  EXPECT_NEAR(got, 90.0, 1.0);
  EXPECT_TRUE(b.dropped);
}

// The object's compliance as a slip-controller input (decision 58;
// config/scenarios/ci/rotate_soft_ball_compliance.yaml): the acquire measures
// a 2000 N/m ball as soft and the controller closes on a shallower grip, so
// it goes round 90°; not measuring (told the bench ball's 4 mm/V, the
// seed's controller then) it is squeezed so deep that the planner refuses.
TEST(ScenarioTest, ASoftBallIsHeldWhenTheAcquireMeasuresItsCompliance) {
  const Scenario measured =
      LoadScenario(Source("config/scenarios/ci/rotate_soft_ball_compliance.yaml"));
  ASSERT_TRUE(measured.object_stiffness_n_m.has_value());
  const ScenarioResult r = RunScenario(measured, {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  const double got = *r.rotation_about_axis_rad / units::kRadiansPerDegree;
  ASSERT_TRUE(r.compliance_measured);
  const json summary = json::parse(r.json);
  EXPECT_NEAR(summary["object"]["stiffness_n_m"].get<double>(), 2000.0, 1e-9);
  EXPECT_NEAR(summary["compliance"]["measured_m_per_v"].get<double>(),
              r.compliance_measured_m_per_v, 1e-15);
  Scenario told = measured;
  bool changed = false;
  for (ScenarioStep& step : told.steps)
    if (step.command.kind == control::CommandKind::kSetParameter) {
      step.command.value = 0.0;  // measure_compliance off
      changed = true;
    }
  ASSERT_TRUE(changed);
  const ScenarioResult b = RunScenario(told, {});
  std::printf(
      "2000 N/m ball: measured %.2f mm/V (seed index %.3f /V), %.2f deg of 90; told 4 mm/V: "
      "%s (%s)\n",
      r.compliance_measured_m_per_v * 1e3, r.compliance_seed_index_per_v, got, b.outcome.c_str(),
      b.reason.c_str());
  EXPECT_NEAR(got, 90.0, 1.0);
  // Soft: well past the stiff end of the input (8 mm/V), where the bench's ball is.
  EXPECT_GT(r.compliance_measured_m_per_v, 12e-3);
  EXPECT_NEAR(r.compliance_used_m_per_v, r.compliance_measured_m_per_v, 1e-15);
  EXPECT_NEAR(b.compliance_used_m_per_v, 4e-3, 1e-15);
  EXPECT_EQ(b.outcome, "failed");
  EXPECT_NE(b.reason.find("planning refused"), std::string::npos) << b.reason;
}

// Lie brackets on the cube's faces (config/scenarios/ci/cube_rolling_faces.yaml):
// between two 5° steps each finger rolls home on the face under it, a sphere
// on that face's plane, while the other three hold. Every roll is planned
// and none refused, the cube is held. The rolls turn it back (1-3.5° each,
// docs/results.md); the pads see that (decision 63: the cube's orientation by
// touch before every plan), and the last step makes it up: the command is
// met, where dead reckoning reached 5.8°.
TEST(ScenarioTest, CubeFingersRollHomeOnTheirFaces) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/cube_rolling_faces.yaml")), {});
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 4, &got));
  EXPECT_EQ(r.reconfigurations.rolls_refused, 0);
  std::printf("cube rolled home on its faces: %.2f deg of 10 deg about z\n", got);
  EXPECT_GT(got, 9.0);
  EXPECT_LT(got, 11.0);
  // The orientation came from the pads for every plan, and is right.
  ASSERT_TRUE(r.cube_orientation.has_value());
  const auto& o = *r.cube_orientation;
  EXPECT_TRUE(o.by_touch);
  EXPECT_GE(o.measured, 5);  // two steps and four rolls
  EXPECT_EQ(o.unmeasured, 0);
  EXPECT_GE(o.corrected, 2);  // the rolls turned it back by more than 1.5° twice
  EXPECT_GT(o.last_step_change_rad, units::kRadiansPerDegree * 1.0);  // it made the rolls up
  EXPECT_LT(o.belief_error_rad, units::kRadiansPerDegree * 1.0);
  ASSERT_TRUE(o.touch_now_error_rad.has_value()) << o.touch_now_why;
  EXPECT_LT(*o.touch_now_error_rad, units::kRadiansPerDegree * 0.5);
  std::printf(
      "  by touch: %d plans (%d corrected), last step %+.2f deg, belief %.2f deg off, "
      "touch now %.2f\n",
      o.measured, o.corrected, o.last_step_change_rad / units::kRadiansPerDegree,
      o.belief_error_rad / units::kRadiansPerDegree,
      *o.touch_now_error_rad / units::kRadiansPerDegree);
  // Still held at the lift: it did not slide out of the grasp.
  EXPECT_NEAR(r.translation_m.z(), units::InchesToMetres(5.0), units::InchesToMetres(0.3));
}

// The same with a three-finger hand
// (config/scenarios/ci/cube_rolling_faces_three_fingers.yaml): the cube's
// centre is where the fingertips point (planning::HandCentre). With the mean
// of the three finger centres the first roll was refused (finger 1 37 mm
// deep in its face); now every roll runs (9.1° of 10° measured).
TEST(ScenarioTest, CubeFingersRollHomeOnTheirFacesWithThreeFingers) {
  const ScenarioResult r = RunScenario(
      LoadScenario(Source("config/scenarios/ci/cube_rolling_faces_three_fingers.yaml")), {});
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 3, &got));
  EXPECT_EQ(r.reconfigurations.rolls_refused, 0);
  std::printf("three fingers rolled home on the cube's faces: %.2f deg of 10 deg about z\n", got);
  EXPECT_GT(got, 6.0);
  EXPECT_LT(got, 11.0);
  EXPECT_NEAR(r.translation_m.z(), units::InchesToMetres(5.0), units::InchesToMetres(0.3));
}

// Rolling on the cube's edges (config/scenarios/ci/cube_edge_rolling.yaml,
// seed 6.3.1): between two 10° steps each finger hinges about its edge back
// to its home orientation while the other three hold. Every roll is planned
// and none refused, the cube is held and turns as commanded (20.1° on sim
// seed 1; regrasping instead drops it, docs/results.md).
TEST(ScenarioTest, CubeFingersRollOnTheirEdges) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/cube_edge_rolling.yaml")), {});
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 4, &got));
  EXPECT_EQ(r.reconfigurations.rolls_refused, 0);
  std::printf("cube rolled on its edges: %.2f deg of 20 deg about z\n", got);
  EXPECT_NEAR(got, 20.0, 1.0);
  EXPECT_NEAR(r.translation_m.z(), units::InchesToMetres(5.0), units::InchesToMetres(0.3));
  const json j = json::parse(r.json);
  EXPECT_EQ(j["object"]["grasp"], "cube_edge");
}

// Two rounds of hinges (config/scenarios/ci/cube_edge_rolling_30.yaml, sim
// seed 5): hinged by ~20° the fingers' centres are ~1.5 mm nearer the cube's
// centre at the same squeeze, and unless the depth input counts that back
// the closing after each roll backs them off; this seed then lost the cube
// at 22°.
TEST(ScenarioTest, CubeFingersRollOnTheirEdgesTwice) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/cube_edge_rolling_30.yaml")), {});
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 8, &got));
  std::printf("cube rolled on its edges twice: %.2f deg of 30 deg about z\n", got);
  EXPECT_NEAR(got, 30.0, 2.5);
  EXPECT_NEAR(r.translation_m.z(), units::InchesToMetres(5.0), units::InchesToMetres(0.3));
}

// The seed's three fingers rolling (config/scenarios/ci/rotate_ball_three_fingers_rolling.yaml):
// finger 4's roll after the first 15° step about (−1, 1, 1) stalls at the
// wrist in the measured chart and at ±45° and 90°, and a three-finger hand
// cannot regrasp instead; with the chart turned −90° it rolls, and the
// rotation goes on (before that retry turn: stopped at 14°, "planning failed").
TEST(ScenarioTest, AThreeFingerHandRollsOnWhereTheWristStallsInTheFirstCharts) {
  const ScenarioResult r = RunScenario(
      LoadScenario(Source("config/scenarios/ci/rotate_ball_three_fingers_rolling.yaml")), {});
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 3, &got));
  std::printf("three fingers rolling: %.2f deg of 16 about (-1, 1, 1)\n", got);
  EXPECT_NEAR(got, 16.0, 2.0);  // each roll turns the ball back ~0.3° (docs/results.md)
}

// Past the edges' range (config/scenarios/ci/cube_edge_rolling_past_range.yaml):
// the second round of 15-degree hinges would take φ to 30°, past the 25°
// within which the hand keeps the cube; the roll is refused and, held on its
// edges, the rotation stops with the cube held at 30° instead of regrasping.
TEST(ScenarioTest, CubeRollingPastTheEdgesRangeStopsWithTheCubeHeld) {
  const ScenarioResult r = RunScenario(
      LoadScenario(Source("config/scenarios/ci/cube_edge_rolling_past_range.yaml")), {});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_THAT(r.reason, HasSubstr("the contact leaves the edge"));
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  EXPECT_EQ(r.faults, 0u);
  EXPECT_EQ(r.final_state, control::SupervisorState::kIdle);
  EXPECT_EQ(r.reconfigurations.rolled, 4);  // the first round only
  EXPECT_EQ(r.reconfigurations.regrasped, 0);
  EXPECT_EQ(r.reconfigurations.rolls_refused, 0);  // refused and not replaced
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  const double got = *r.rotation_about_axis_rad / units::kRadiansPerDegree;
  std::printf("cube on its edges, 45 deg commanded in 15: stopped at %.2f deg, held\n", got);
  EXPECT_NEAR(got, 30.0, 1.5);
}

// The cube on its faces past one step (decision 59,
// config/scenarios/ci/cube_faces_steps_without_regrasp.yaml): at 30° no
// regrasp restores the face grasp, so none runs and the two 30° steps follow
// each other. Before, the first regrasping finger's home pose met the turned
// face obliquely, the cube turned back under it and dropped at 21.6°.
TEST(ScenarioTest, CubeOnItsFacesTurnsPastOneStepWithoutRegrasps) {
  const ScenarioResult r = RunScenario(
      LoadScenario(Source("config/scenarios/ci/cube_faces_steps_without_regrasp.yaml")), {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  EXPECT_EQ(r.faults, 0u);
  EXPECT_EQ(r.reconfigurations.regrasped, 0);
  EXPECT_EQ(r.reconfigurations.regrasps_skipped, 4);  // all four fingers at 30°
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  const double got = *r.rotation_about_axis_rad / units::kRadiansPerDegree;
  std::printf("cube on its faces, 60 deg in 30-degree steps: %.2f deg\n", got);
  EXPECT_NEAR(got, 60.0, 1.0);
}

// About x on the faces (config/scenarios/ci/cube_faces_past_reach.yaml):
// after the first 30° step fingers 3 and 4, on the axis, meet their faces
// square at home and regrasp; 1 and 2 would meet theirs 30° obliquely and
// are carried on. The second step is refused by the planner (finger 1's
// elbow), and the rotation stops with the cube held where the first left it.
TEST(ScenarioTest, CubeOnItsFacesRegraspsOnlyTheSquareFingersAndStopsHeldAtTheArmsReach) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/cube_faces_past_reach.yaml")), {});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_THAT(r.reason, HasSubstr("planning refused"));
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  EXPECT_EQ(r.faults, 0u);
  EXPECT_EQ(r.final_state, control::SupervisorState::kIdle);
  EXPECT_EQ(r.reconfigurations.regrasped, 2);
  EXPECT_EQ(r.reconfigurations.regrasps_skipped, 2);
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  EXPECT_NEAR(*r.rotation_about_axis_rad / units::kRadiansPerDegree, 30.0, 1.0);
}

// A translation moves the home grasp with the object: the regrasps of a
// later rotation return the fingers to where the translation left them
// (config/scenarios/ci/translate_then_rotate_ball.yaml). Before, they went
// back to the acquire's joints, 1 in away, and the ball was dropped.
TEST(ScenarioTest, RotationAfterATranslationRegraspsWhereTheBallIs) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/translate_then_rotate_ball.yaml")), {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_FALSE(r.dropped) << r.drop_reason;
  EXPECT_EQ(r.faults, 0u);
  EXPECT_EQ(r.reconfigurations.regrasped, 4);  // one round between the two 15° steps
  ASSERT_TRUE(r.rotation_about_axis_rad.has_value());
  EXPECT_NEAR(*r.rotation_about_axis_rad, units::kRadiansPerDegree * 30.0,
              units::kRadiansPerDegree * 1.5);
  const double in = units::InchesToMetres(1.0);
  EXPECT_NEAR(r.translation_m.x(), 1.0 * in, 0.15 * in);
  EXPECT_NEAR(r.translation_m.z(), 5.0 * in, 0.15 * in);  // the lift
  // The supervisor's expected centre followed: nominal + lift + 1 in.
  EXPECT_LT((r.expected_object_centre_m - r.final_object_position_m).norm(), 0.005);
}

// Rolling reconfiguration in the sequence (manipulate.reconfigure: rolling):
// between two 5° steps every finger rolls back to its home contact by Lie
// brackets while the others hold, and the ball is neither dropped nor
// turned far from the command (9.3° measured: the rolls turn it back
// ~0.2° each, docs/results.md).
TEST(ScenarioTest, RollingReconfigurationBetweenStepsKeepsTheBall) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/rotate_ball_z_10_rolling.yaml")), {});
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 4, &got));  // every finger, once
  EXPECT_EQ(r.reconfigurations.rolls_refused, 0);
  std::printf("rolling: commanded 10 deg about z, measured %.2f deg in %.0f s simulated\n", got,
              r.sim_time_s);
  EXPECT_NEAR(got, 10.0, 1.5);
  EXPECT_GT(r.sim_time_s, 4 * 300.0);  // four rolls of ~350 s on the arm: they ran
  EXPECT_TRUE(r.success) << r.success_detail;
  const json j = json::parse(r.json);
  EXPECT_EQ(j["reconfigurations"]["rolled"], 4);
}

// Opposite fingers rolling together (seed 6.4.3's proposed speed-up): two
// rolls instead of four, the perpendicular pair holding meanwhile.
TEST(ScenarioTest, OppositeFingersRollHomeTogether) {
  const ScenarioResult r = RunScenario(
      LoadScenario(Source("config/scenarios/ci/rotate_ball_z_10_rolling_pairs.yaml")), {});
  // Fingers 1+2 roll together, then 3+4. Finger 4's roll in the measured
  // chart stalls at the joint-speed limit (SUPCI's path takes its wrist near
  // the singularity); re-planned in the chart turned about its contact
  // (manipulation.yaml retry_chart_turns_deg) it rolls, so nothing is
  // refused and nothing regrasped (docs/results.md).
  double got = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectRolledAndHeld(r, 4, &got));
  EXPECT_EQ(r.reconfigurations.rolls_refused, 0);
  std::printf("rolling in pairs: commanded 10 deg about z, measured %.2f deg in %.0f s simulated\n",
              got, r.sim_time_s);
  EXPECT_NEAR(got, 10.0, 2.0);         // 8.78°: two rolling at once turn the ball back more
  EXPECT_GT(r.sim_time_s, 2 * 300.0);  // two rolls' time of ~350 s ...
  EXPECT_LT(r.sim_time_s, 3 * 360.0);  // ... not four
  EXPECT_TRUE(r.success) << r.success_detail;
}

// Calibration by touch (docs/calibration.md): the estimate must be much
// nearer the simulator's true offsets than the uncalibrated model (zero), at
// the joints that move the fingertip and at the fingertips themselves, and the
// touches must leave the ball on its stand.
TEST(ScenarioTest, CalibrateByTouchEstimatesTheZeroOffsets) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/ci/calibrate_ball.yaml")), {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.calibrations, 1);
  const json c = json::parse(r.json)["calibration"];
  ASSERT_TRUE(c.is_object());
  EXPECT_EQ(c["source"], "calibrate");
  EXPECT_EQ(c["touches"].get<int>(), 36);  // 9 poses, 4 fingers, each felt
  const double rms = c["rms_error_j1_5_rad"].get<double>();
  const double before = c["rms_uncalibrated_j1_5_rad"].get<double>();
  std::printf(
      "calibrate: joints 1-5 rms error %.4f deg (uncalibrated %.4f deg), residual %.3f mm\n",
      rms * 180 / M_PI, before * 180 / M_PI, c["rms_residual_m"].get<double>() * 1e3);
  EXPECT_GT(before, 0.004);  // ±0.5° uniform: 0.29° rms
  // Joints 4 and 5 move the fingertip by the finger's short lever only and
  // are seen weakly, so over the joints the error only halves; at the
  // fingertips, which is what the plans use, it falls by much more.
  EXPECT_LT(rms, 0.65 * before);
  double after = 0.0, unc = 0.0;
  for (int a = 0; a < 4; ++a) {
    const double e = c["grasp_shape_error_m"][a].get<double>();
    const double u = c["grasp_shape_error_uncalibrated_m"][a].get<double>();
    std::printf(
        "  finger %d: fingertip error %.3f mm (uncalibrated %.3f mm), grasp shape %.3f mm "
        "(%.3f mm)\n",
        a + 1, c["fingertip_error_m"][a].get<double>() * 1e3,
        c["fingertip_error_uncalibrated_m"][a].get<double>() * 1e3, e * 1e3, u * 1e3);
    EXPECT_LT(c["fingertip_error_m"][a].get<double>(),
              0.5 * c["fingertip_error_uncalibrated_m"][a].get<double>())
        << "finger " << a + 1;
    after += e;
    unc += u;
  }
  EXPECT_LT(after, 0.3 * unc);  // the error that deforms the grasp, summed over the hand
  EXPECT_LT(c["max_object_displacement_m"].get<double>(), 0.001);  // the ball stays on its seat
  EXPECT_FALSE(r.dropped) << r.drop_reason;
}

// The calibration the daemon saves is the one it loads: the same offsets
// and, applied at start, the same joints for the same counts.
TEST(ScenarioTest, CalibrationFileRoundTripsAndIsValidated) {
  const std::string path = ::testing::TempDir() + "/zero_offsets.yaml";
  kinematics::BenchZeroOffsets offsets;
  for (std::size_t a = 0; a < 4; ++a)
    for (int j = 0; j < 6; ++j) offsets[a][j] = 1e-3 * (static_cast<double>(a) - j / 7.0);
  SaveZeroOffsetsFile(path, offsets, "test\ntwo lines");
  const kinematics::BenchZeroOffsets back = LoadZeroOffsetsFile(path);
  for (std::size_t a = 0; a < 4; ++a) EXPECT_EQ(back[a], offsets[a]);
  std::ofstream(path) << "zero_offsets_deg: [1, 2, 3]\n";
  try {
    LoadZeroOffsetsFile(path);
    ADD_FAILURE() << "a short list was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("zero_offsets_deg"));
    EXPECT_THAT(e.what(), HasSubstr("expected 24 angles"));
  }
  {
    std::ofstream out(path);
    out << "zero_offsets_deg: [";
    for (int i = 0; i < 24; ++i) out << (i == 7 ? "9" : "0") << (i < 23 ? ", " : "]\n");
  }
  try {
    LoadZeroOffsetsFile(path);
    ADD_FAILURE() << "a 9-degree offset was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("arm 2 joint 2"));
    EXPECT_THAT(e.what(), HasSubstr("got 9"));
  }
}

// Feasibility knob (test only): told the whole truth, the controller believes
// the true joints — the CSV's joints at rest equal the sim's within a count.
TEST(ScenarioTest, OracleFractionIsAppliedToTheControllersEncoders) {
  const ScenarioResult with = RunScenario(LoadScenario(WriteScenario("oracle", R"(seed: 5
sim: {oracle_zero_offset_fraction: 0.75}
perturb: {zero_offset_deg: 0.5}
steps:
  - wait: {duration_s: 0.01}
limits: {settle_s: 0}
)")),
                                          {});
  for (std::size_t a = 0; a < 4; ++a)
    EXPECT_LT((with.controller_zero_offsets_rad[a] - 0.75 * with.zero_offsets_rad[a])
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15);
  EXPECT_EQ(json::parse(with.json)["calibration"]["source"], "oracle (test only)");
}

TEST(ScenarioTest, IllegalCommandIsReportedAsTheFailedStep) {
  const ScenarioResult r =
      RunScenario(LoadScenario(Source("config/scenarios/illegal_acquire.yaml")), {});
  EXPECT_EQ(r.outcome, "failed");
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_THAT(r.reason, HasSubstr("acquire"));
  EXPECT_THAT(r.reason, HasSubstr("not allowed in the current state"));
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_TRUE(r.steps[0].acked);
  EXPECT_FALSE(r.steps[0].accepted);
  EXPECT_EQ(r.steps[0].code, static_cast<std::int16_t>(control::RejectCode::kIllegalInState));
  EXPECT_EQ(r.steps[1].result, "not-run");
  EXPECT_EQ(r.final_state, control::SupervisorState::kDisabled);
}

TEST(ScenarioTest, ExpectedRefusalCountsAsCompletedAndAnUnexpectedAcceptanceFails) {
  const ScenarioResult ok =
      RunScenario(LoadScenario(WriteScenario(
                      "expect_refusal", "steps:\n  - acquire: {expect: rejected}\n  - enable\n")),
                  {});
  EXPECT_EQ(ok.outcome, "completed") << ok.reason;
  EXPECT_EQ(ok.final_state, control::SupervisorState::kIdle);
  const ScenarioResult bad = RunScenario(
      LoadScenario(WriteScenario("expect_refusal_bad", "steps:\n  - enable: {expect: rejected}\n")),
      {});
  EXPECT_EQ(bad.outcome, "failed");
  EXPECT_THAT(bad.reason, HasSubstr("expects a refusal"));
}

TEST(ScenarioTest, StepThatNeverCompletesTimesOut) {
  const ScenarioResult r = RunScenario(
      LoadScenario(WriteScenario(
          "times_out", "steps:\n  - enable\n  - reset: {when_state: fault, timeout_s: 0.05}\n")),
      {});
  EXPECT_EQ(r.outcome, "timeout");
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_THAT(r.reason, HasSubstr("state fault not reached"));
  EXPECT_LT(r.sim_time_s, 1.0);
}

TEST(ScenarioTest, EStopDuringAMotionLatchesAFaultAndResetClearsIt) {
  const ScenarioResult r = RunScenario(LoadScenario(WriteScenario("estop", R"(steps:
  - enable
  - acquire
  - e-stop: {at_s: 0.3}
  - reset
limits: {settle_s: 0.05}
)")),
                                       {});
  ASSERT_EQ(r.outcome, "completed") << r.reason;
  EXPECT_EQ(r.steps[1].result, "interrupted");
  EXPECT_EQ(r.steps[2].result, "completed");
  EXPECT_EQ(r.final_state, control::SupervisorState::kIdle);
}

TEST(ScenarioTest, SameScenarioAndSeedGiveTheSameSummaryAndCsv) {
  const Scenario sc = LoadScenario(WriteScenario("repro", kShortSteps));
  const std::string dir = ::testing::TempDir();
  const ScenarioResult a = RunScenario(sc, CsvOnly(dir + "/repro_a.csv"));
  const ScenarioResult b = RunScenario(sc, CsvOnly(dir + "/repro_b.csv"));
  ASSERT_EQ(a.outcome, "completed") << a.reason;
  EXPECT_EQ(Reproducible(a.json), Reproducible(b.json));
  const std::string csv_a = ReadAll(dir + "/repro_a.csv");
  EXPECT_GT(csv_a.size(), 10000u);
  EXPECT_EQ(csv_a, ReadAll(dir + "/repro_b.csv"));
  // Another seed draws other pad noise: the comparison above can fail.
  Scenario other = sc;
  other.seed = 4;
  RunScenario(other, CsvOnly(dir + "/repro_c.csv"));
  EXPECT_NE(csv_a, ReadAll(dir + "/repro_c.csv"));
}

TEST(ScenarioTest, CsvHasTheDocumentedColumnsOnEveryRow) {
  const std::string header = TrajectoryCsvHeader();
  EXPECT_EQ(header.rfind("time_s,state,faults,q1_1_rad,q1_2_rad,", 0), 0u);
  EXPECT_THAT(header, HasSubstr(",q4_6_rad,counts1_1,"));
  EXPECT_THAT(header, HasSubstr(",counts4_6,pad1_1_v,"));
  EXPECT_THAT(header, HasSubstr(",pad4_6_v,obj_x_m,obj_y_m,obj_z_m,obj_qw,obj_qx,obj_qy,obj_qz,"
                                "tip1_x_m,tip1_y_m,tip1_z_m,tip2_x_m,"));
  EXPECT_THAT(header, HasSubstr(",tip4_z_m,tip1_ox_m,tip1_oy_m,tip1_oz_m,"));
  EXPECT_THAT(header, HasSubstr(",tip4_oz_m,contact1,contact1_ox_m,contact1_oy_m,contact1_oz_m,"
                                "contact2,"));
  EXPECT_EQ(header.substr(header.size() - 26), ",contact4_oz_m,skill,phase");
  const auto columns = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',') + 1;
  };
  EXPECT_EQ(columns(header), 3 + 24 + 24 + 24 + 7 + 4 * (3 + 3 + 1 + 3) + 2);

  const std::string csv = ::testing::TempDir() + "/columns.csv";
  const ScenarioResult r =
      RunScenario(LoadScenario(WriteScenario("columns", kShortSteps)), CsvOnly(csv));
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, header);
  int rows = 0;
  double last_t = -1.0;
  while (std::getline(in, line)) {
    ++rows;
    ASSERT_EQ(columns(line), columns(header)) << "row " << rows;
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(t - last_t, rows == 1 ? t + 1.0 : 0.01, 1e-9) << "row " << rows;
    last_t = t;
  }
  EXPECT_EQ(rows, static_cast<int>(r.ticks / 10));  // csv_period_s 0.01 at 1 kHz
}

// The encoders read as if every motor were δ further along: before anything
// moves, the controller already believes joint 1 is at δ while it is at 0.
TEST(ScenarioTest, ZeroOffsetErrorShiftsWhatTheControllerBelieves) {
  const std::string csv = ::testing::TempDir() + "/offset.csv";
  RunScenario(
      LoadScenario(WriteScenario("offset", R"(sim: {zero_offset_error_deg: [2, 0, -1, 0, 0, 0]}
steps:
  - wait: {duration_s: 0.02}
limits: {settle_s: 0}
)")),
      CsvOnly(csv));
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  std::vector<double> v;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::atof(cell.c_str()));
  const double deg = M_PI / 180.0;
  EXPECT_NEAR(v[3], 2 * deg, 2e-3);   // q1_1: 2° within an encoder count or so
  EXPECT_NEAR(v[5], -1 * deg, 2e-3);  // q1_3
  EXPECT_NEAR(v[4], 0.0, 2e-3);
  EXPECT_NEAR(v[3 + 18], 2 * deg, 2e-3);  // q4_1: every arm
}

// Every scenario shipped in config/scenarios loads (the long ones run outside
// CI, so a field renamed in the loader would otherwise go unnoticed there).
TEST(ScenarioTest, EveryShippedScenarioLoads) {
  int loaded = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(Source("config/scenarios"))) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW({
      const Scenario sc = LoadScenario(e.path().string());
      EXPECT_FALSE(sc.steps.empty()) << e.path();
    }) << e.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 40);
}

TEST(ScenarioTest, MalformedFilesAreRefusedWithLineAndField) {
  const std::vector<testing_files::BadScenario> cases = {
      {"unknown_key", "stepz: []\nsteps: [enable]\n", "unknown key 'stepz'"},
      {"unknown_command", "steps:\n  - enable\n  - jump\n", ":5: steps[1]: unknown command 'jump'"},
      {"bad_joints", "steps:\n  - move: {joints_deg: [1, 2, 3]}\n", "expected 6 angles"},
      {"move_without_joints", "steps:\n  - move\n", "move: needs"},
      {"wait_without_duration", "steps:\n  - wait\n", "wait: needs"},
      {"two_triggers", "steps:\n  - enable: {at_s: 1, when_state: idle}\n", "at most one of"},
      {"bad_state", "steps:\n  - enable: {when_state: flying}\n", "flying"},
      {"bad_option", "steps:\n  - enable: {timeout: 3}\n", "unknown key 'timeout'"},
      {"bad_reconfigure_mode", "steps:\n  - set-parameter: {name: reconfigure, value: slide}\n",
       "value 'slide' is not one of: none, regrasp, rolling"},
      {"empty_steps", "steps: []\n", "non-empty list"},
      {"no_steps", "seed: 1\n", "steps"},
      {"bad_object", "object: teapot\nsteps: [enable]\n", "teapot"},
      {"huge_offset", "sim: {zero_offset_error_deg: [40, 0, 0, 0, 0, 0]}\nsteps: [enable]\n",
       "0.5 rad"},
      {"negative_noise", "sim: {pad_noise_sigma_v: -1}\nsteps: [enable]\n", "pad_noise_sigma_v"},
      {"zero_axis", "report: {rotation_axis: [0, 0, 0]}\nsteps: [enable]\n", "nonzero length"},
      {"two_finger_hand", "steps:\n  - acquire: {fingers: [1, 3]}\n", "three different fingers"},
      {"acquire_mask", "steps:\n  - acquire: {fingers: 13}\n", "list of finger numbers"},
      {"move_finger_5", "steps:\n  - move: {joints_deg: [0, 0, 0, 0, 0, 0], fingers: [5]}\n",
       "[1, 4]"},
      {"move_fraction_mask", "steps:\n  - move: {joints_deg: [0, 0, 0, 0, 0, 0], fingers: 2.5}\n",
       "a mask 1..15"},
      {"switch_face_no_options", "steps:\n  - switch-face\n", "finger: 1..4"},
      {"switch_face_bad_face", "steps:\n  - switch-face: {finger: 3, to_face: 7}\n", "to_face"},
      {"switch_face_half_finger", "steps:\n  - switch-face: {finger: 2.5, to_face: 5}\n",
       "finger number"},
      {"bad_finger_type", "sim: {finger_type: wooden}\nsteps: [enable]\n", "wooden"},
      {"bad_ode_stepper", "sim: {ode_stepper: fast}\nsteps: [enable]\n", "fast"},
      {"bad_cube_orientation", "cube_orientation: vision\nsteps: [enable]\n", "vision"},
      {"bracket_too_long",
       "steps:\n  - switch-face: {finger: 3, to_face: 5, bracket_in: [0, 2, 0]}\n",
       "bracket_in: must be finite and at most 1.0"},
      {"empty_grasp", "grasp: ''\nsteps: [enable]\n", "must name an acquisition"},
      {"yaw_past_half_turn", "sim: {object_yaw_deg: 200}\nsteps: [enable]\n",
       "sim.object_yaw_deg: must be within"},
      {"massless_object", "sim: {object_mass_kg: 0}\nsteps: [enable]\n", "object_mass_kg"},
  };
  testing_files::ExpectRefused(cases);
  // `move` takes the finger list as `acquire` does, or the command's mask.
  const auto mask_of = [](const char* fingers) {
    const Scenario sc = LoadScenario(testing_files::WriteScenario(
        "move_fingers",
        std::string("steps:\n  - move: {joints_deg: [0, 0, 0, 0, 0, 0], fingers: ") + fingers +
            "}\n"));
    return sc.steps.at(0).command.finger_mask;
  };
  EXPECT_EQ(mask_of("[1, 3, 4]"), 0b1101);
  EXPECT_EQ(mask_of("13"), 0b1101);
  EXPECT_EQ(mask_of("[2]"), 0b0010);
  // A daemon config that does not exist, relative to the scenario.
  const std::string path = ::testing::TempDir() + "/missing_config.yaml";
  std::ofstream(path) << "name: x\ndaemon_config: nowhere.yaml\nsteps: [enable]\n";
  EXPECT_THROW(LoadScenario(path), ConfigError);
}

TEST(ScenarioTest, Sha256MatchesTheFipsVectors) {
  EXPECT_EQ(Sha256("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

}  // namespace
}  // namespace tactus::app
