// Bounded work (README "Limits", docs/reliability.md). Each absurd request is either refused
// with a tres::InputError naming the field, or done within bounds checked here. The heavy cases
// run in a forked child so that its peak RSS (wait4's ru_maxrss) and wall time are its own.
// Bounds are generous (a loaded 2-core CI machine, and ASan in scripts/sanitize.sh roughly
// doubles memory and triples time): 60 s and 1 GiB per case, 3 GiB under ASan.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "tres/common/error.hpp"
#include "tres/sim/scenario.hpp"
#include "tres/sim/simulation.hpp"

namespace fs = std::filesystem;
using tres::InputError;
using tres::sim::parse_scenario;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr long kMaxRssMiB = 3072;
#else
constexpr long kMaxRssMiB = 1024;
#endif
constexpr double kMaxSeconds = 60.0;
const std::string kNotRegular = "is not a regular file (a device, a pipe or a socket)";

const std::string kHead =
    "title: limits\n"
    "aircraft:\n"
    "  PA2: 10000 ft\n"
    "  airspeed: 110 kt\n";
const std::string kTable =
    "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n"
    "  table:\n"
    "    - [0, 0, 0, 0, 0, 0, 0]\n";

/// What happened to one parse: "ok", or the InputError's field and text.
struct Outcome {
  bool refused = false;
  std::string field, text;
};

Outcome parse(const std::string& text, const fs::path& dir = ".") {
  try {
    (void)parse_scenario(text, "limits.yaml", dir);
    return {};
  } catch (const InputError& e) {
    return {true, e.field(), e.what()};
  }
}

/// Runs `work` in a child; the child exits 0 if `work` returns true. Returns peak RSS (MiB) and seconds.
struct Cost {
  bool ok = false;
  long rss_mib = 0;
  double seconds = 0.0;
};
template <class F>
Cost in_child(F&& work) {
  std::fflush(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    bool good = false;
    try {
      good = work();
    } catch (...) {
      good = false;
    }
    std::fflush(nullptr);
    _exit(good ? 0 : 1);
  }
  int status = 0;
  rusage use{};
  EXPECT_EQ(wait4(pid, &status, 0, &use), pid);
  Cost c;
  c.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  c.rss_mib = use.ru_maxrss / 1024;
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("    child: %s, peak RSS %ld MiB, %.2f s\n", c.ok ? "as expected" : "NOT as expected", c.rss_mib,
              c.seconds);
  return c;
}

void expect_bounded(const Cost& c) {
  EXPECT_TRUE(c.ok);
  EXPECT_LE(c.rss_mib, kMaxRssMiB);
  EXPECT_LE(c.seconds, kMaxSeconds);
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tres-limits-" + std::to_string(getpid())) / name;
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Limits, OutputIntervalOfANanosecondIsRefused) {
  const Outcome o = parse(kHead + kTable + "output:\n  dt: 1e-9 s\n");
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.field, "output.dt");
  EXPECT_NE(o.text.find("out of range"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("at least 0.0001 s"), std::string::npos) << o.text;
  // The same through --set (and so through sweep set: and variables).
  tres::sim::Scenario s = parse_scenario(kHead + kTable, "limits.yaml", ".");
  try {
    tres::sim::apply_set_option(s, "dt=1 ns", "--set");
    FAIL() << "dt=1 ns accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "dt");
  }
}

TEST(Limits, OutputIntervalSetInCodeMustBePositive) {
  // simulate() called from code, past the scenario reader's range check: an interval that is
  // not a positive number is refused by name (it would never reach the next row).
  const tres::sim::Scenario s = parse_scenario(kHead + kTable, "limits.yaml", ".");
  for (const double dt : {0.0, -0.005, std::nan(""), HUGE_VAL}) {
    tres::sim::RunOptions options;
    options.output_dt_s = dt;
    try {
      (void)tres::sim::simulate(s.params, s.motion(), options);
      FAIL() << "output_dt_s " << dt << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "output_dt_s") << dt;
    }
  }
  tres::sim::RunOptions none;
  none.output_dt_s = 0.0;
  none.recording = tres::sim::Recording::none;  // no rows, so no interval needed
  EXPECT_GT(tres::sim::simulate(s.params, s.motion(), none).events.end_s, 0.0);
}

TEST(Limits, TmaxOfADayIsRefused) {
  for (const char* tmax : {"86400 s", "24 h", "1440 min"}) {
    const Outcome o = parse(kHead + kTable + "parameters:\n  TMAX: " + tmax + "\n");
    ASSERT_TRUE(o.refused) << tmax;
    EXPECT_EQ(o.field, "parameters.TMAX");
    EXPECT_NE(o.text.find("at most 600 s"), std::string::npos) << o.text;
  }
  tres::sim::Scenario s = parse_scenario(kHead + kTable, "limits.yaml", ".");
  EXPECT_THROW(tres::sim::apply_set_option(s, "TMAX=86400", "--set"), InputError);
}

TEST(Limits, TmaxOverDtIsBoundedAsHistoryRows) {
  // 600 s at 1e-4 s would be 6,000,001 rows of 59 doubles (2.8 GB, several GB of CSV).
  const Outcome o = parse(kHead + kTable + "parameters:\n  TMAX: 600 s\noutput:\n  dt: 1e-4 s\n");
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.field, "output.dt");
  EXPECT_NE(o.text.find("limits.yaml:11: output.dt: TMAX / dt = 600 s / 0.0001 s asks for 6000001 history rows; "
                        "expected at most 1000000"),
            std::string::npos)
      << o.text;
  // At the limit: 600 s at 0.6 ms is exactly 1,000,000 intervals; 100 s at the finest dt is 1,000,000.
  EXPECT_FALSE(parse(kHead + kTable + "parameters:\n  TMAX: 600 s\noutput:\n  dt: 0.6 ms\n").refused);
  EXPECT_FALSE(parse(kHead + kTable + "parameters:\n  TMAX: 100 s\noutput:\n  dt: 1e-4 s\n").refused);
  EXPECT_TRUE(parse(kHead + kTable + "parameters:\n  TMAX: 100.1 s\noutput:\n  dt: 1e-4 s\n").refused);
  // Through --set (and so sweep set: and variables), blaming the setting that crosses the limit.
  tres::sim::Scenario fine = parse_scenario(kHead + kTable + "output:\n  dt: 1e-4 s\n", "limits.yaml", ".");
  try {
    tres::sim::apply_set_option(fine, "TMAX=600", "--set");
    FAIL() << "TMAX=600 with dt = 1e-4 s accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "TMAX");
    EXPECT_NE(std::string(e.what()).find("history rows"), std::string::npos) << e.what();
  }
  tres::sim::Scenario longer = parse_scenario(kHead + kTable + "parameters:\n  TMAX: 600 s\n", "limits.yaml", ".");
  EXPECT_EQ(longer.output_dt_s, 0.005);  // 120,000 rows: fine
  try {
    tres::sim::apply_set_option(longer, "dt=1e-4", "--set");
    FAIL() << "dt=1e-4 with TMAX = 600 s accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "dt");
  }
}

TEST(Limits, ConstantTableColumnsKeepTheTableLimits) {
  // --set WA1=... (and sweep variables WA1..DVA3) replace a table column by a constant; the
  // limits of a table cell (10,000 deg/s, 100 g) apply, with the same text.
  const tres::sim::Scenario base = parse_scenario(kHead + kTable, "limits.yaml", ".");
  const auto refusal = [&](const std::string& set) -> std::string {
    tres::sim::Scenario s = base;
    try {
      tres::sim::apply_set_option(s, set, "--set");
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(refusal("WA1=1e6deg/s"),
            "--set: WA1: 1000000 deg/s is out of range; expected at most 10000 deg/s in magnitude");
  EXPECT_EQ(refusal("WA3=-20000"),
            "--set: WA3: -20000 deg/s is out of range; expected at most 10000 deg/s in magnitude");
  EXPECT_EQ(refusal("DVA2=1e6g"),
            "--set: DVA2: 32174000 ft/s^2 is out of range; expected at most 3217.4 ft/s^2 (100 g) in magnitude");
  EXPECT_EQ(refusal("WA1=10000deg/s"), "accepted");
  EXPECT_EQ(refusal("DVA1=-100 g"), "accepted");
  // The text a table cell gets for the same value.
  const Outcome cell = parse(kHead + "  columns: [T, WA1]\n  table:\n    - [0, 1e6]\n");
  ASSERT_TRUE(cell.refused);
  EXPECT_NE(cell.text.find("table row 1 WA1: 1000000 deg/s is out of range; expected at most 10000 deg/s in magnitude"),
            std::string::npos)
      << cell.text;
  // The function itself, for any other caller (internal units: rad/s).
  tres::sim::Scenario s = base;
  EXPECT_THROW(tres::sim::set_table_column(s, "WA2", 1e3), InputError);
  EXPECT_THROW(tres::sim::set_table_column(s, "DVA1", std::nan("")), InputError);
  EXPECT_THROW(tres::sim::set_table_column(s, "", 0.0), InputError);
  EXPECT_NO_THROW(tres::sim::set_table_column(s, "WA2", 1.0));
}

TEST(Limits, CsvTableOverTheRowLimitIsRefusedWhileReading) {
  const fs::path dir = temp_dir("csv");
  {
    std::ofstream out(dir / "long.csv");
    out << "T,WA1\n";
    for (long i = 0; i < 300'000; ++i) out << i << "e-3,1\n";  // about 3 MB
  }
  const std::string text = kHead + "  table_csv: long.csv\n";
  expect_bounded(in_child([&] {
    const Outcome o = parse(text, dir);
    return o.refused && o.field == "table" && o.text.find("limit of 100000 rows") != std::string::npos;
  }));
  fs::remove_all(dir.parent_path());  // tres-limits-<pid>, this process's own
}

TEST(Limits, CsvTableOverTheSizeLimitIsRefusedWhileReading) {
  // 3,000,000 rows (about 30 MB): reading stops one byte past 16 MiB.
  const fs::path dir = temp_dir("csv-big");
  {
    std::ofstream out(dir / "big.csv");
    out << "T,WA1\n";
    for (long i = 0; i < 3'000'000; ++i) out << i << "e-3,1\n";
  }
  const std::string text = kHead + "  table_csv: big.csv\n";
  expect_bounded(in_child([&] {
    const Outcome o = parse(text, dir);
    std::printf("    %s\n", o.text.c_str());
    return o.refused && o.field == "table_csv" && o.text.find("more than 16 MiB") != std::string::npos;
  }));
  fs::remove_all(dir.parent_path());  // tres-limits-<pid>, this process's own
}

TEST(Limits, CsvTableThatIsNotARegularFileIsRefused) {
  // /dev/zero has no newline, ever: it used to be read until memory ran out. A FIFO nobody
  // writes would block at open. Both are refused before they are opened, as are a folder and
  // a name the system refuses to look up.
  const fs::path dir = temp_dir("csv-fifo");
  ASSERT_EQ(mkfifo((dir / "pipe.csv").c_str(), 0600), 0);
  fs::create_directory(dir / "folder.csv");
  const std::pair<std::string, std::string> cases[] = {
      {"/dev/zero", kNotRegular},
      {"pipe.csv", kNotRegular},
      {"folder.csv", "is a folder"},
      {std::string(5000, 'x') + ".csv", "cannot be read: File name too long"}};
  for (const auto& kase : cases) {
    const std::string& name = kase.first;
    const std::string& why = kase.second;
    expect_bounded(in_child([&] {
      const Outcome o = parse(kHead + "  table_csv: " + name + "\n", dir);
      std::printf("    %s\n", o.text.substr(0, 160).c_str());
      return o.refused && o.field == "aircraft.table_csv" && o.text.find("limits.yaml:5: ") == 0 &&
             o.text.find(why + "; expected a CSV file") != std::string::npos;
    }));
  }
  fs::remove_all(dir.parent_path());  // tres-limits-<pid>, this process's own
}

TEST(Limits, ScenarioFileReadingIsBounded) {
  // The scenario named on the command line may be a pipe (tres run <(...)), so it is not
  // refused for its kind, but reading stops one byte past 16 MiB: /dev/zero ends.
  expect_bounded(in_child([&] {
    try {
      (void)tres::sim::load_scenario("/dev/zero");
    } catch (const InputError& e) {
      std::printf("    %s\n", e.what());
      return std::string(e.what()) ==
             "/dev/zero: the file is more than 16 MiB; expected at most 16 MiB (README \"Limits\")";
    }
    return false;
  }));
  try {
    (void)tres::sim::load_scenario(fs::temp_directory_path());
    FAIL() << "a folder accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

TEST(Limits, CsvTableAtTheLimitRunsBounded) {
  const fs::path dir = temp_dir("csv100k");
  {
    std::ofstream out(dir / "t.csv");
    out << "T,DVA1,DVA2,DVA3,WA1,WA2,WA3\n";
    for (long i = 0; i < 100'000; ++i) out << i << "e-3,0,0,0,100,-50,10\n";
  }
  const std::string text = kHead + "  table_csv: t.csv\n";
  expect_bounded(in_child([&] {
    const tres::sim::Scenario s = parse_scenario(text, "limits.yaml", dir);
    return s.aircraft.table.size() == 100'000 && !tres::sim::scenario_hash(s).empty();
  }));
  fs::remove_all(dir.parent_path());  // tres-limits-<pid>, this process's own
}

TEST(Limits, InlineTableOverTheRowLimitIsRefused) {
  std::string text = kHead + "  columns: [T, WA1]\n  table:\n";
  for (long i = 0; i < 100'001; ++i) text += "    - []\n";
  expect_bounded(in_child([&] {
    const Outcome o = parse(text);
    return o.refused && o.field == "aircraft.table" && o.text.find("limit of 100000 rows") != std::string::npos;
  }));
}

TEST(Limits, InlineTableOfMillionsOfRowsIsRefusedBeforeParsing) {
  // 2,000,000 rows is about 50 MB of text: refused by the 16 MiB size limit before the YAML
  // parser would build a tree of 16 million nodes (several GB).
  std::string text = kHead + "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n  table:\n";
  text.reserve(52'000'000);
  for (long i = 0; i < 2'000'000; ++i) text += "    - [" + std::to_string(i) + ", 0, 0, 0, 0, 0, 0]\n";
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome o = parse(text);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  ASSERT_TRUE(o.refused);
  EXPECT_NE(o.text.find("at most 16 MiB"), std::string::npos) << o.text;
}

TEST(Limits, RowAliasedManyTimesIsRefusedAtTheFirstRow) {
  // A 15 KB file whose rows are all one alias of a 3000-value row used to build 9 million cells
  // (a minute and 0.5 GB); now the first row's length is checked before its cells are read.
  std::string text = kHead + "  columns: [T, DVA1, DVA2, DVA3, WA1, WA2, WA3]\n  table: [&r [0";
  for (int i = 0; i < 3000; ++i) text += ",0";
  text += "]";
  for (int i = 0; i < 3000; ++i) text += ",*r";
  text += "]\n";
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome o = parse(text);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.field, "table row 1");
  EXPECT_NE(o.text.find("has 3001 values; expected 7"), std::string::npos) << o.text;
}

TEST(Limits, HugeStringValueIsBounded) {
  // An 8 MB title is accepted and kept; an 8 MB unknown parameter name is refused at once
  // (the "did you mean" search skips names whose length alone rules them out).
  const std::string big(8'000'000, 'x');
  expect_bounded(in_child([&] {
    const tres::sim::Scenario s =
        parse_scenario("title: " + big + "\n" + kHead.substr(kHead.find('\n') + 1) + kTable, "limits.yaml", ".");
    return s.title.size() == big.size();
  }));
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome o = parse(kHead + kTable + "parameters:\n  ? " + big + "\n  : 1\n");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  ASSERT_TRUE(o.refused);
  EXPECT_EQ(o.field, "parameters." + big);
  EXPECT_NE(o.text.find("unknown parameter"), std::string::npos);
  // A number of a million digits is not a number (out of double's range), not a crash.
  const Outcome n = parse("aircraft:\n  PA2: 1" + std::string(1'000'000, '0') + "\n  airspeed: 110 kt\n" + kTable);
  ASSERT_TRUE(n.refused);
  EXPECT_EQ(n.field, "aircraft.PA2");
}

TEST(Limits, FileOfSeveralMegabytesIsBounded) {
  // 6 MB of comments and a scenario: read and parsed within the bounds.
  std::string text;
  for (int i = 0; i < 100'000; ++i) text += "# a comment line of about sixty characters, repeated.........\n";
  text += kHead + kTable;
  expect_bounded(in_child([&] { return !parse(text).refused; }));
}

TEST(Limits, DeeplyNestedYamlIsRefused) {
  // 100,000 nested lists in meta: yaml-cpp stops at its depth limit (between 200 and 500
  // levels), reported as a YAML syntax error.
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  const Outcome o = parse(kHead + kTable + "meta:\n  x: " + deep + "\n");
  ASSERT_TRUE(o.refused);
  EXPECT_NE(o.text.find("YAML syntax error"), std::string::npos) << o.text;
  // Within yaml-cpp's limit, meta is refused past its own depth limit (64 levels) ...
  const std::string nested = std::string(200, '[') + std::string(200, ']');
  const Outcome n = parse(kHead + kTable + "meta:\n  x: " + nested + "\n");
  ASSERT_TRUE(n.refused);
  EXPECT_EQ(n.field, "meta");
  // ... and kept as given below it.
  const std::string ok = std::string(50, '[') + std::string(50, ']');
  EXPECT_FALSE(parse(kHead + kTable + "meta:\n  x: " + ok + "\n").refused);
}

TEST(Limits, BillionLaughsAliasesAreBounded) {
  // Nine levels of ten aliases each would be 10^9 values once meta is turned into JSON.
  std::string text = kHead + kTable + "meta:\n  a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  char prev = 'a';
  for (char c = 'b'; c <= 'i'; ++c) {
    text += std::string("  ") + c + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) text += std::string(i ? ", " : "") + "*" + prev;
    text += "]\n";
    prev = c;
  }
  expect_bounded(in_child([&] { return parse(text).refused; }));
  expect_bounded(in_child([&] { return parse(kHead + kTable + "meta: &m {a: *m}\n").refused; }));
}

TEST(Limits, LongStringAliasedManyTimesIsBounded) {
  // 2 KB of text aliased 1,000 times is 2 MB of meta (6 KB more of file); 1 MB aliased
  // 100,000 times would be 100 GB. meta's text is bounded at 1 MiB, with its aliases.
  std::string text = kHead + kTable + "meta:\n  a: &a " + std::string(2'000, 'x') + "\n  b: [";
  for (int i = 0; i < 1000; ++i) text += i ? ", *a" : "*a";
  text += "]\n";
  expect_bounded(in_child([&] {
    const Outcome o = parse(text);
    std::printf("    %s\n", o.text.substr(0, 200).c_str());
    return o.refused && o.field == "meta" && o.text.find("more than 1 MiB of text") != std::string::npos;
  }));
  // A long note without aliases, below the bound, is kept.
  const tres::sim::Scenario s =
      parse_scenario(kHead + kTable + "meta:\n  notes: " + std::string(1'000'000, 'n') + "\n", "limits.yaml", ".");
  EXPECT_EQ(s.meta["notes"].get<std::string>().size(), 1'000'000u);
}
