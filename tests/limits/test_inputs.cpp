// The other readers' bounds (docs/reliability.md): sweep files (sweep::parse_sweep), a run
// directory's scenario.resolved.yaml (render::read_run), and the UTF-8 check every text input
// shares (tres::common). Each case was a crash, an unbounded loop or an uncaught exception.
#include <sys/stat.h>
#include <unistd.h>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tres/common/error.hpp"
#include "tres/common/input_file.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sweep/sweep.hpp"
#if TRES_LIMITS_HAVE_RENDER
#include "tres/render/run_data.hpp"
#endif

namespace fs = std::filesystem;
using tres::InputError;
using namespace std::string_literals;

namespace {

const std::string kNotRegular = "is not a regular file (a device, a pipe or a socket)";

const std::string kBase =
    "title: base\n"
    "aircraft:\n"
    "  PA2: 10000 ft\n"
    "  airspeed: 110 kt\n"
    "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n"
    "  table:\n"
    "    - [0, 0, 0, 0, 0, 0, 0]\n";

/// A folder of this test's own holding base.yaml, removed at the end.
struct Folder {
  fs::path dir = fs::temp_directory_path() / ("tres-limits-inputs-" + std::to_string(getpid()));
  Folder() {
    fs::create_directories(dir);
    write("base.yaml", kBase);
  }
  ~Folder() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
};

/// The InputError of parsing a sweep beside base.yaml, or "accepted".
std::string sweep_refusal(const Folder& f, const std::string& text, std::string* field = nullptr) {
  try {
    const tres::sweep::Sweep sw = tres::sweep::parse_sweep(text, f.dir / "sweep.yaml");
    (void)tres::sweep::sweep_json(sw, tres::sweep::Shard{}).dump();  // as tres sweep writes sweep.json
    return "accepted";
  } catch (const InputError& e) {
    if (field) *field = e.field();
    return e.what();
  }
}

std::string hex(const std::string& s) {
  std::string out;
  for (const unsigned char ch : s) out += fmt::format("{:02X} ", ch);
  return out;
}

bool nlohmann_dumps(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace

TEST(Inputs, Utf8CheckAgreesWithJsonDump) {
  // The check stands in for nlohmann::json's dump() (which throws type_error 316), so the two
  // must agree: named cases at each boundary of RFC 3629, then random strings of high bytes.
  const std::pair<std::string, bool> cases[] = {
      {"plain ASCII", true},
      {"\xC3\xA9", true},
      {"\xC5", false},
      {"\xC0\x80", false},
      {"\xC1\xBF", false},
      {"\xC2\x80", true},
      {"\xE0\x9F\xBF", false},
      {"\xE0\xA0\x80", true},
      {"\xED\x9F\xBF", true},
      {"\xED\xA0\x80", false},
      {"\xEF\xBF\xBF", true},
      {"\xF0\x8F\xBF\xBF", false},
      {"\xF0\x90\x80\x80", true},
      {"\xF4\x8F\xBF\xBF", true},
      {"\xF4\x90\x80\x80", false},
      {"\xF5\x80\x80\x80", false},
      {"\xE2\x82", false},
      {"\x80", false},
      {"\xFF", false},
      {std::string("a\0b", 3), true},
  };
  for (const auto& [text, valid] : cases) {
    EXPECT_EQ(tres::is_utf8(text), valid) << hex(text);
    EXPECT_EQ(nlohmann_dumps(text), valid) << hex(text);
  }
  std::mt19937 rng(9);
  int disagreements = 0, valid = 0;
  for (int i = 0; i < 200'000; ++i) {
    std::string s(1 + rng() % 6, '\0');
    for (auto& ch : s) ch = static_cast<char>(rng() % 3 == 0 ? rng() % 0x80 : 0x80 + rng() % 0x80);
    const bool mine = tres::is_utf8(s);
    valid += mine;
    disagreements += mine != nlohmann_dumps(s);
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(valid, 1000);  // the random strings do reach the valid side
}

TEST(Inputs, SweepTitleThatIsNotUtf8IsRefusedWhenRead) {
  // Found by review of the scenario's fuzz finding: accepted, then sweep.json's dump threw
  // nlohmann type_error 316 ("internal error", exit 3).
  const Folder f;
  std::string field = "?";
  const std::string text = "title: \"Env\xC5lope\"\nbase: base.yaml\ngrid:\n  airspeed: [100 kt]\n";
  EXPECT_EQ(sweep_refusal(f, text, &field),
            (f.dir / "sweep.yaml").string() + ":1: the file is not valid UTF-8 text; expected a YAML file in UTF-8");
  EXPECT_EQ(sweep_refusal(f, "title: \"Env\xC3\xA9lope\"\nbase: base.yaml\ngrid:\n  airspeed: [100 kt]\n"), "accepted");
}

TEST(Inputs, YamlEscapesThatAreNotUtf8AreRefused) {
  // Found by fuzzing: yaml-cpp 0.7 writes the escapes \_ and \N as the single bytes A0 and 85,
  // and reads a NUL byte in a plain scalar as the start of an escape. The file is UTF-8, the
  // string is not, and JSON's dump threw (tres run: "internal error", exit 3).
  const std::string scenario_tail =
      "aircraft:\n  PA2: 10000 ft\n  airspeed: 110 kt\n  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n  table: [[0, "
      "0, 0, 0, 0, 0, 0]]\n";
  const auto scenario_refusal = [&](const std::string& text, std::string& field) -> std::string {
    try {
      const tres::sim::Scenario s = tres::sim::parse_scenario(text, "s.yaml", ".");
      (void)nlohmann::json{{"title", s.title}, {"meta", s.meta}}.dump();
      return "accepted";
    } catch (const InputError& e) {
      field = e.field();
      return e.what();
    }
  };
  std::string field;
  EXPECT_EQ(
      scenario_refusal("title: \"Env\\_lope\"\n" + scenario_tail, field),
      "s.yaml:1: title: not valid UTF-8 once read (the YAML escapes \\_ and \\N, or a NUL byte); expected UTF-8 text");
  EXPECT_EQ(scenario_refusal("meta:\n  note: \"next\\N line\"\n" + scenario_tail, field).substr(0, 14),
            "s.yaml:2: meta");
  EXPECT_EQ(scenario_refusal("meta:\n  a: x\0_y\n"s + scenario_tail, field).substr(0, 14), "s.yaml:2: meta");
  EXPECT_EQ(scenario_refusal("title: \"Env\xC2\xA0lope\"\n" + scenario_tail, field),
            "accepted");  // the character itself
  const Folder f;
  EXPECT_NE(sweep_refusal(f, "title: \"Env\\_lope\"\nbase: base.yaml\ngrid:\n  airspeed: [100 kt]\n", &field)
                .find(":1: title: not valid UTF-8"),
            std::string::npos);
  (void)sweep_refusal(f, "base: base.yaml\ngrid:\n  airspeed: [100 kt]\nplot:\n  a: x\0_y\n"s, &field);
  EXPECT_EQ(field, "plot");
}

TEST(Inputs, SweepPlotAliasesAreBounded) {
  const Folder f;
  std::string field;
  // Referring to itself: recursed until the stack overflowed (30 bytes).
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cycle =
      sweep_refusal(f, "base: base.yaml\nplot: &p {x: *p}\ngrid:\n  airspeed: [100 kt]\n", &field);
  EXPECT_EQ(field, "plot");
  EXPECT_NE(cycle.find("nested more than 64 levels"), std::string::npos) << cycle;
  // Nine levels of ten aliases: 10^9 values.
  std::string laughs = "base: base.yaml\ngrid:\n  airspeed: [100 kt]\nplot:\n  a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  char prev = 'a';
  for (char c = 'b'; c <= 'i'; ++c) {
    laughs += std::string("  ") + c + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) laughs += std::string(i ? ", " : "") + "*" + prev;
    laughs += "]\n";
    prev = c;
  }
  const std::string many = sweep_refusal(f, laughs, &field);
  EXPECT_EQ(field, "plot");
  EXPECT_NE(many.find("more than 100000 values"), std::string::npos) << many;
  // One 2 KB string aliased 1,000 times: 2 MB.
  std::string text =
      "base: base.yaml\ngrid:\n  airspeed: [100 kt]\nplot:\n  a: &a " + std::string(2'000, 'x') + "\n  b: [";
  for (int i = 0; i < 1000; ++i) text += i ? ", *a" : "*a";
  const std::string big = sweep_refusal(f, text + "]\n", &field);
  EXPECT_EQ(field, "plot");
  EXPECT_NE(big.find("more than 1 MiB of text"), std::string::npos) << big;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  // An alias within the bounds is fine.
  EXPECT_EQ(sweep_refusal(f, "base: base.yaml\ngrid:\n  airspeed: [100 kt]\nplot:\n  x: &x airspeed\n  y: [*x, *x]\n"),
            "accepted");
}

TEST(Inputs, SweepFilesAreReadWithinBounds) {
  const Folder f;
  // base: a device or a pipe never ended (base: /dev/stdin waits for a terminal, a FIFO for a
  // writer, /dev/zero fills memory); a sweep names a scenario file.
  ASSERT_EQ(mkfifo((f.dir / "pipe.yaml").c_str(), 0600), 0);
  // Found by fuzzing: a base name too long for the system made std::filesystem::exists throw
  // filesystem_error (uncaught: "internal error").
  const std::pair<std::string, std::string> cases[] = {
      {"/dev/null", kNotRegular},
      {"/dev/zero", kNotRegular},
      {"pipe.yaml", kNotRegular},
      {".", "is a folder"},
      {std::string(5000, 'b') + ".yaml", "cannot be read: File name too long"}};
  for (const auto& [base, why] : cases) {
    std::string field;
    const std::string r = sweep_refusal(f, "base: " + base + "\ngrid:\n  airspeed: [100 kt]\n", &field);
    EXPECT_EQ(field, "base") << r.substr(0, 200);
    EXPECT_NE(r.find("sweep.yaml:1: base: "), std::string::npos) << r.substr(0, 200);
    EXPECT_NE(r.find(why + "; expected a scenario file"), std::string::npos) << r.substr(0, 200);
  }
  // The sweep file itself may be a pipe, but reading stops one byte past 16 MiB.
  try {
    (void)tres::sweep::load_sweep("/dev/zero");
    FAIL() << "/dev/zero accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: the file is more than 16 MiB; expected at most 16 MiB (README \"Limits\")");
  }
  // So is a sweep whose grid sets a table column beyond a table's limit.
  std::string field;
  const std::string r = sweep_refusal(f, "base: base.yaml\ngrid:\n  WA1: [10 deg/s, 1e6 deg/s]\n", &field);
  EXPECT_EQ(field, "grid.WA1") << r;
  EXPECT_NE(r.find("1000000 deg/s is out of range; expected at most 10000 deg/s in magnitude"), std::string::npos) << r;
}

#if TRES_LIMITS_HAVE_RENDER
TEST(Inputs, RunDirectoryScenarioAliasesAreBounded) {
  // render::read_run turns scenario.resolved.yaml's meta into text; 'a: &a [*a]' in a
  // hand-edited file recursed until the stack overflowed.
  const Folder f;
  fs::create_directories(f.dir / "run");
  f.write("run/history.csv", "T,PA1\n0,1\n");
  const auto refusal = [&](const std::string& resolved, std::string* field) -> std::string {
    f.write("run/scenario.resolved.yaml", resolved);
    try {
      (void)tres::render::read_run(f.dir / "run");
      return "accepted";
    } catch (const InputError& e) {
      *field = e.field();
      return e.what();
    }
  };
  std::string field;
  const std::string cycle = refusal("meta:\n  a: &a [*a]\n", &field);
  EXPECT_EQ(field, "meta.a");
  EXPECT_NE(cycle.find("nested more than 64 levels"), std::string::npos) << cycle;
  std::string laughs = "meta:\n  a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  char prev = 'a';
  for (char c = 'b'; c <= 'i'; ++c) {
    laughs += std::string("  ") + c + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) laughs += std::string(i ? ", " : "") + "*" + prev;
    laughs += "]\n";
    prev = c;
  }
  const std::string many = refusal(laughs, &field);
  EXPECT_NE(many.find("more than 100000 values"), std::string::npos) << many;
  std::string text = "meta:\n  a: &a " + std::string(2'000, 'x') + "\n  b: [";
  for (int i = 0; i < 1000; ++i) text += i ? ", *a" : "*a";
  const std::string big = refusal(text + "]\n", &field);
  EXPECT_EQ(field, "meta.b");
  EXPECT_NE(big.find("more than 1 MiB of text"), std::string::npos) << big;
  EXPECT_EQ(refusal("meta:\n  a: &a [1, 2]\n  b: *a\n", &field), "accepted");
}
#endif
