// The one YAML toolkit (tres/common/yaml_reader.hpp) that the scenario and sweep readers share:
// messages with file, line and field, the key check, the UTF-8 check and the bounded walker
// with its two scalar policies. The readers' own messages are checked in tests/sim, tests/sweep
// and tests/limits; these pin the toolkit itself.
#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "tres/common/error.hpp"
#include "tres/common/input_file.hpp"
#include "tres/common/names.hpp"
#include "tres/common/yaml_reader.hpp"

namespace tres {
namespace {

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(YamlReader, SyntaxErrorNamesTheLine) {
  EXPECT_EQ(message_of([] { (void)load_yaml("a: 1\nb: [1, 2\n", "f.yaml"); }).substr(0, 27),
            "f.yaml:3: YAML syntax error");
}

TEST(YamlReader, UnknownKeyNamesItAndTheAllowedOnes) {
  const YamlContext c{"f.yaml"};
  constexpr std::string_view allowed[] = {"title", "output"};
  const YAML::Node root = load_yaml("title: x\noutptu: 1\n", c.file);
  EXPECT_EQ(message_of([&] { check_keys(c, root, allowed, "top."); }),
            "f.yaml:2: top.outptu: unknown key; did you mean 'output'?");
  const YAML::Node far = load_yaml("zzzzzzzz: 1\n", c.file);
  EXPECT_EQ(message_of([&] { check_keys(c, far, allowed, ""); }),
            "f.yaml:1: zzzzzzzz: unknown key; expected one of: title, output");
}

TEST(YamlReader, NearestName) {
  constexpr std::string_view names[] = {"THARV", "TMAX"};
  EXPECT_EQ(nearest_name("tharw", names), "THARV");
  EXPECT_EQ(nearest_name("zzzzzzzz", names), "");
}

TEST(YamlReader, TypedScalarsFollowYamlPlainTypes) {
  const YamlContext c{"f.yaml"};
  const YAML::Node n = load_yaml("{a: 1, b: 2.5, c: true, d: ~, e: '7', f: text, g: [1, x], h: 1e400}", c.file);
  const auto j = yaml_to_json<nlohmann::json>(c, n, "meta", YamlScalars::typed);
  EXPECT_EQ(j.dump(), R"({"a":1,"b":2.5,"c":true,"d":null,"e":"7","f":"text","g":[1,"x"],"h":"1e400"})");
  const auto s = yaml_to_json<nlohmann::ordered_json>(c, n, "plot", YamlScalars::strings);
  EXPECT_EQ(s.dump(), R"({"a":"1","b":"2.5","c":"true","d":null,"e":"7","f":"text","g":["1","x"],"h":"1e400"})");
}

TEST(YamlReader, AliasesAreBounded) {
  const YamlContext c{"f.yaml"};
  // Each level doubles: 2^30 values from a few lines.
  std::string text = "a0: &a0 [x, x]\n";
  for (int i = 1; i <= 30; ++i) text += fmt::format("a{0}: &a{0} [*a{1}, *a{1}]\n", i, i - 1);
  const YAML::Node n = load_yaml(text, c.file);
  EXPECT_NE(message_of([&] {
              (void)yaml_to_json<nlohmann::json>(c, n, "meta", YamlScalars::typed);
            }).find(": meta: more than 100000 values (YAML aliases expanding?); expected a small mapping"),
            std::string::npos);
  const YAML::Node self = load_yaml("p: &p {x: *p}\n", c.file);
  EXPECT_NE(message_of([&] {
              (void)yaml_to_json<nlohmann::ordered_json>(c, self, "plot", YamlScalars::strings);
            }).find("plot: nested more than 64 levels deep"),
            std::string::npos);
  const std::string long_text = fmt::format("a: &s {}\nb: [*s, *s]\n", std::string(600000, 'x'));
  EXPECT_EQ(message_of([&] {
              (void)yaml_to_json<nlohmann::json>(c, load_yaml(long_text, c.file), "meta", YamlScalars::typed);
            }),
            "f.yaml:1: meta: more than 1 MiB of text (YAML aliases expanding?); expected a small mapping");
}

// A scalar that is both not UTF-8 once read and over the text bound is refused for its UTF-8:
// the check comes first under both policies. (A deliberate change for plot:, whose walker
// counted the bytes first; the scenario's meta: always checked the UTF-8 first.)
TEST(YamlReader, Utf8IsCheckedBeforeTheTextBound) {
  const YamlContext c{"f.yaml"};
  const YAML::Node n = load_yaml(fmt::format("a: \"\\_{}\"\n", std::string(1100000, 'x')), c.file);
  const std::string expected = fmt::format("f.yaml:1: plot: {}", kNotUtf8AfterYaml);
  EXPECT_EQ(message_of([&] { (void)yaml_to_json<nlohmann::ordered_json>(c, n, "plot", YamlScalars::strings); }),
            expected);
  EXPECT_EQ(message_of([&] { (void)utf8_scalar(c, n["a"], "plot"); }), expected);
}

}  // namespace
}  // namespace tres
