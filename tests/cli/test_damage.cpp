// The command line's side of issue 19: summary.json's `files` and `self_hash` as
// docs/file-format.md defines them, exit code 4 in every --help footer, and a write that the
// environment fails. The damage itself is tests/faults/.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"
#include "tres/common/verify.hpp"

namespace tres::test {
namespace {

namespace fs = std::filesystem;

TEST(CliDamage, SummaryListsTheOtherFilesAndHashesItself) {
  TempDir tmp("damage_files");
  const auto r =
      run_tres("run " + source_path("report/conditions/condition-01.yaml") + " -q -o " + (tmp / "out").string(), tmp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(tmp / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(text);
  ASSERT_EQ(summary["files"].size(), 3U);
  for (const char* name : {"history.csv", "history.units.json", "scenario.resolved.yaml"}) {
    SCOPED_TRACE(name);
    const std::string content = slurp(tmp / "out" / name);
    const auto& rec = summary["files"][name];
    EXPECT_EQ(rec["bytes"].get<std::size_t>(), content.size());
    EXPECT_EQ(rec["hash"], xxh3_hex(content));
    if (std::string(name).ends_with(".csv")) {
      EXPECT_EQ(rec["rows"].get<std::size_t>(),
                static_cast<std::size_t>(std::count(content.begin(), content.end(), '\n')) - 1);
    } else {
      EXPECT_FALSE(rec.contains("rows"));
    }
  }
  // self_hash: the text with its 16 digits put back to '0', hashed.
  const std::string key = "\"self_hash\": \"";
  const auto at = text.find(key) + key.size();
  std::string zeroed = text;
  zeroed.replace(at, 16, "0000000000000000");
  EXPECT_EQ(summary["self_hash"], xxh3_hex(zeroed));
  EXPECT_EQ(text.find(key, at), std::string::npos) << "the key occurs once";
}

TEST(CliDamage, EveryHelpFooterListsTheExitCodes) {
  TempDir tmp("damage_help");
  const std::string footer =
      "Exit codes: 0 success, 1 differences (compare), 2 bad input or damaged input, 3 internal error, 4 the "
      "environment "
      "failed (disk full, file-size limit, unwritable path).";
  for (const char* cmd : {"", "run", "validate", "params", "plot sheet", "plot conditions", "animate", "report",
                          "compare", "sweep", "sweep merge"}) {
    SCOPED_TRACE(cmd);
    const auto r = run_tres(std::string(cmd) + " --help", tmp);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(footer), std::string::npos) << r.out;
  }
}

TEST(CliDamage, APathThatIsNoRunDirectoryIsNamedAsSuchNotAsDamage) {
  // A mistyped run directory is bad input said plainly: not "DIR/not found" with the advice to
  // run it again, which is for a run whose files were damaged.
  TempDir tmp("damage_no_run");
  const std::string missing = (tmp / "no-such-run").string();
  const std::string file = tmp.write("a-file.txt", "x").string();
  for (const std::string cmd : {"plot sheet", "plot conditions", "plot sequence", "animate"}) {
    SCOPED_TRACE(cmd);
    const auto r = run_tres(cmd + " " + missing + " -o " + (tmp / "out.png").string(), tmp);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(missing + ": no such run directory"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("damaged"), std::string::npos) << r.err;
  }
  const auto r = run_tres("plot sheet " + file + " -o " + (tmp / "out.png").string(), tmp);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file + ": not a folder; expected a run directory"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out.png"));
}

TEST(CliDamage, AFailedWriteIsExitFourNamingTheFile) {
  TempDir tmp("damage_write");
  const auto blocker = tmp.write("blocker", "a file\n");
  const auto r = run_tres(
      "run " + source_path("report/conditions/condition-01.yaml") + " -q -o " + (blocker / "out").string(), tmp);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_EQ(r.err, blocker.string() + ": cannot create the output folder: Not a directory\n");
}

}  // namespace
}  // namespace tres::test
