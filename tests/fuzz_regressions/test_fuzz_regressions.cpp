// Every file under tests/fuzz_regressions/<target>/ is fed to that target's entry point
// (fuzz/targets.hpp). A crash or a sanitizer report fails the program; an exception other
// than tres::InputError fails the test. README.md says how a file gets here.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "targets.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(TRES_SOURCE_DIR) / "tests" / "fuzz_regressions" / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class F>
void replay(const std::string& target, F&& entry) {
  int fed = 0;
  for (const auto& file : inputs(target)) {
    const std::string data = read(file);
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(entry(data));
    ++fed;
  }
  EXPECT_GT(fed, 0) << "no inputs under tests/fuzz_regressions/" << target;
  std::printf("    %s: %d inputs fed\n", target.c_str(), fed);
}

}  // namespace

TEST(FuzzRegressions, Scenario) {
  replay("scenario", [](const std::string& d) { tres::fuzz::scenario(d); });
}
TEST(FuzzRegressions, Sweep) {
  replay("sweep", [](const std::string& d) { tres::fuzz::sweep(d); });
}
TEST(FuzzRegressions, History) {
  replay("history", [](const std::string& d) { tres::fuzz::history(d); });
}
