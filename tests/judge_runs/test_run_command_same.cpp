// `tres run` judges against the surfaces kept in the model's copy (cli/model_cache.cpp), read
// back from bytes rather than built. Its run directory must be the library's, built from the
// glTF, byte for byte: here for a success, a failure and a --set variant, without the copy,
// writing it, and reading it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "tres/pipeline/run_and_judge.hpp"
#include "tres/sim/run_directory.hpp"
#include "tres/sim/scenario.hpp"

using namespace tres;
namespace fs = std::filesystem;

namespace {

const pipeline::Judge& shared_judge() {
  static const pipeline::Judge j;  // the committed aircraft model, from the glTF
  return j;
}

std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    files[e.path().filename().string()] = s.str();
  }
  return files;
}

struct Case {
  std::string scenario;  // under the source tree
  std::vector<std::string> sets;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scenario;
  for (const auto& set : c.sets) *os << " --set " << set;
}

class RunCommandSame : public ::testing::TestWithParam<Case> {};

/// A fresh folder, removed however the test ends.
struct TempFolder {
  fs::path path = fs::temp_directory_path() / ("tres_run_same_" + std::to_string(::getpid()));
  TempFolder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
};

TEST_P(RunCommandSame, AsTheLibraryWritesItOneStepAfterTheOther) {
  const Case& c = GetParam();
  const TempFolder folder;
  const fs::path& tmp = folder.path;
  const std::string scenario = std::string(TRES_SOURCE_DIR) + "/" + c.scenario;

  const sim::Scenario s = sim::load_scenario(scenario, c.sets);
  const pipeline::JudgedRun jr = pipeline::run_and_judge(shared_judge(), s, sim::RunOptions{});
  sim::write_run_directory(tmp / "library", s, jr.result, jr.outcome.json);
  const auto expected = files_of(tmp / "library");
  ASSERT_EQ(expected.size(), 4U);

  std::string sets;
  for (const auto& set : c.sets) sets += " --set '" + set + "'";
  // No copy (the glTF through assimp), a copy written, a copy read.
  const fs::path cache = tmp / "cache";
  int k = 0;
  const std::string with_copy = "TRES_CACHE_DIR='" + cache.string() + "'";
  for (const std::string& env : std::vector<std::string>{"TRES_CACHE_DIR=none", with_copy, with_copy}) {
    const fs::path out = tmp / ("command-" + std::to_string(k++));
    const std::string cmd =
        env + " '" + std::string(TRES_EXE) + "' run '" + scenario + "'" + sets + " -o '" + out.string() + "' -q";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto got = files_of(out);
    ASSERT_EQ(got.size(), expected.size()) << env;
    for (const auto& [name, text] : expected) {
      ASSERT_TRUE(got.count(name)) << env << ": no " << name;
      EXPECT_TRUE(got.at(name) == text) << env << ": " << name << " differs from the library's";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Runs, RunCommandSame,
    ::testing::Values(Case{"examples/condition-01.yaml", {}}, Case{"report/conditions/condition-01.yaml", {}},
                      Case{"report/conditions/condition-12.yaml", {}},
                      Case{"report/conditions/condition-01.yaml", {"THARV=63deg", "CREW_AERO=distributed"}}),
    [](const ::testing::TestParamInfo<Case>& p) { return "case_" + std::to_string(p.index); });

}  // namespace
