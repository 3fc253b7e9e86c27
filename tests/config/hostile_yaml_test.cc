// Hostile YAML is refused quickly and by name, before yaml-cpp can fall over on it
// (config::Field::LoadString's guard; docs/reliability.md, "Hostile input").
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tactus/config/yaml.h"
#include "tactus/core/error.h"

namespace tactus::config {
namespace {

// The message of the ConfigError `load` throws, and how long it took to throw it.
template <typename Load>
std::pair<std::string, double> Refusal(Load load) {
  const auto start = std::chrono::steady_clock::now();
  std::string what;
  try {
    load();
  } catch (const ConfigError& e) {
    what = e.what();
  }
  return {what, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

TEST(HostileYamlTest, DeeplyNestedFlowCollectionsAreRefusedBeforeParsing) {
  // 50,000 deep took yaml-cpp 0.7 2.4 GB and 3 s; 200,000 deep ended in std::bad_alloc.
  const std::string deep = "a: " + std::string(200'000, '[') + std::string(200'000, ']') + "\n";
  const auto [what, seconds] = Refusal([&] { Field::LoadString(deep, "deep.yaml"); });
  EXPECT_NE(what.find("deep.yaml:1: lists or maps nested more than 64 deep"), std::string::npos)
      << what;
  EXPECT_LT(seconds, 0.5);
  const std::string maps = "a: " + std::string(100, '{') + "\n";
  EXPECT_NE(Refusal([&] { Field::LoadString(maps, "m.yaml"); }).first.find("nested more than 64"),
            std::string::npos);
}

TEST(HostileYamlTest, AFileOverOneMebibyteIsRefusedBeforeParsing) {
  const std::string big = "a: \"" + std::string(std::size_t{1} << 20, 'x') + "\"\n";
  const auto [what, seconds] = Refusal([&] { Field::LoadString(big, "big.yaml"); });
  EXPECT_NE(what.find("big.yaml: 1048582 bytes: a config file may be at most 1 MiB"),
            std::string::npos)
      << what;
}

TEST(HostileYamlTest, BracketsInQuotesAndCommentsDoNotCountAsNesting) {
  const std::string text = "a: \"" + std::string(100, '[') + "\"\nb: '" + std::string(100, '{') +
                           "'\n# " + std::string(100, '[') + "\nc: [[1, 2], [3]]  # " +
                           std::string(100, '{') + "\nd: it's [fine]\n";
  const Field root = Field::LoadString(text, "ok.yaml");
  EXPECT_EQ(root["a"].String(), std::string(100, '['));
  EXPECT_EQ(root["c"].Size(), 2u);
}

TEST(HostileYamlTest, AliasesNestedIntoAHugeTreeCostLittleToCheckOrToQuote) {
  // 2^40 leaves described in 41 lines: checking the keys, or quoting the value in an error,
  // must not walk them all (yaml-cpp's Dump, used for quoting before, did).
  std::string text = "l0: &l0 {x: 1}\n";
  for (int i = 1; i <= 40; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " {a: " + prev + ", b: " + prev +
            "}\n";
  }
  const Field root = Field::LoadString(text, "laughs.yaml");
  const auto [checked, check_s] = Refusal([&] {
    for (int i = 0; i <= 40; ++i) root.Find("l" + std::to_string(i));
    root.RejectUnknownKeys();
  });
  EXPECT_NE(checked.find("unknown field of 'l0'"), std::string::npos) << checked;
  EXPECT_LT(check_s, 0.5);
  const auto [quoted, quote_s] = Refusal([&] { root["l40"].Number(); });
  EXPECT_NE(quoted.find("l40: expected a number, got {a: {a: {a: {a:"), std::string::npos)
      << quoted;
  EXPECT_NE(quoted.find("..."), std::string::npos) << quoted;
  EXPECT_LT(quote_s, 0.5);
}

TEST(HostileYamlTest, AComplexKeyIsAConfigErrorNotYamlCppsException) {
  // The scenario fuzzer's first finding: "? [a]" as a key threw YAML::TypedBadConversion out of
  // Keys(), past every `catch (const tactus::Error&)`, and killed the program.
  const Field root = Field::LoadString("report:\n  ? [a, b]\n  : 1\n", "complex.yaml");
  const auto [what, seconds] = Refusal([&] { root["report"].Keys(); });
  EXPECT_NE(what.find("complex.yaml:2: report: a key must be a plain name, got [a, b]"),
            std::string::npos)
      << what;
}

}  // namespace
}  // namespace tactus::config
