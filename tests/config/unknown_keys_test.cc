// A misspelt or unknown config key, or one given twice, is refused by name
// (config::Field::RejectUnknownKeys); they used to be accepted with exit 0.
#include <gtest/gtest.h>

#include <string>

#include "tactus/config/yaml.h"
#include "tactus/core/error.h"

namespace tactus::config {
namespace {

std::string Refusal(const Field& f) {
  try {
    f.RejectUnknownKeys();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(UnknownKeysTest, EveryKeyReadPasses) {
  const Field root = Field::LoadString(
      "a: 1\nsection:\n  speed_m_s: 2\n  list: [1, 2]\nitems:\n  - {x: 1}\n  - {x: 2}\n", "t.yaml");
  root["a"].Number();
  const Field s = root["section"];
  s.Find("speed_m_s");
  s["list"].Numbers<2>();
  root["items"].At(0)["x"];
  root["items"].At(1)["x"];
  EXPECT_EQ(Refusal(root), "");
}

TEST(UnknownKeysTest, AnUnreadKeyIsNamedWithItsLine) {
  const Field root = Field::LoadString("a: 1\nsection:\n  speed: 2\n  sped: 3\n", "t.yaml");
  root["a"].Number();
  root["section"]["speed"].Number();
  const std::string why = Refusal(root);
  EXPECT_NE(why.find("t.yaml:4: section.sped: unknown field of 'section'"), std::string::npos) << why;
}

TEST(UnknownKeysTest, AnUnreadTopLevelSectionIsNamed) {
  const Field root = Field::LoadString("a: 1\nextra:\n  b: 2\n", "t.yaml");
  root["a"].Number();
  const std::string why = Refusal(root);
  EXPECT_NE(why.find("t.yaml:2: extra: unknown field"), std::string::npos) << why;
}

TEST(UnknownKeysTest, AKeyGivenTwiceIsRefused) {
  const Field root = Field::LoadString("a: 1\nb: 2\na: 3\n", "t.yaml");
  root["a"].Number();
  root["b"].Number();
  const std::string why = Refusal(root);
  EXPECT_NE(why.find("t.yaml:3: a: given twice"), std::string::npos) << why;
}

TEST(UnknownKeysTest, KeysAskedForAsAMapCountAsRead) {
  const Field root = Field::LoadString("per:\n  cube: 1\n  ball: 2\n", "t.yaml");
  const Field per = root["per"];
  for (const std::string& k : per.Keys()) per[k].Number();
  EXPECT_EQ(Refusal(root), "");
}

TEST(UnknownKeysTest, AMapInsideAListIsChecked) {
  const Field root = Field::LoadString("items:\n  - {x: 1, y: 2}\n", "t.yaml");
  root["items"].At(0)["x"].Number();
  const std::string why = Refusal(root);
  EXPECT_NE(why.find("items[0].y: unknown field"), std::string::npos) << why;
}

}  // namespace
}  // namespace tactus::config
