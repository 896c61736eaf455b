// The command line: exit codes 0 (no change), 1 (changes), 2 (bad input) from the tres binary.
#include <gtest/gtest.h>

#include <fstream>

#include "../cli/cli_harness.hpp"
#include "synthetic.hpp"

namespace tres::test {
namespace {

namespace fs = std::filesystem;

class CompareCli : public ::testing::Test {
 protected:
  TempDir tmp{"compare_cli"};
  void SetUp() override {
    for (const char* d : {"a", "b"}) {
      fs::create_directories(tmp / d);
      image::write_png(tmp / d / "sheet.png", make_figure(), {{"stack_fingerprint", "stack-1"}});
      std::ofstream(tmp / d / "history.csv") << "T,PM1\n0,1\n0.005,1.1\n";
    }
  }
  std::string dirs() const {
    return (tmp / "a").string() + " " + (tmp / "b").string() + " -o " + (tmp / "diff").string();
  }
};

TEST_F(CompareCli, IdenticalTreesExitZero) {
  const auto r = run_tres("compare " + dirs(), tmp);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("no change beyond limits"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(tmp / "diff/index.html"));
  EXPECT_TRUE(fs::exists(tmp / "diff/report.json"));
}

TEST_F(CompareCli, ChangesExitOneAndToleranceOverrides) {
  std::ofstream(tmp / "b/history.csv") << "T,PM1\n0,1\n0.005,1.1001\n";
  auto r = run_tres("compare " + dirs(), tmp);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("CHANGED  history.csv"), std::string::npos) << r.out;
  r = run_tres("compare " + dirs() + " --tolerance PM1=1e-3", tmp);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  image::write_png(tmp / "b/sheet.png", make_figure({.curve_shift_px = 2.0}), {{"stack_fingerprint", "stack-2"}});
  r = run_tres("compare " + dirs() + " --tolerance PM1=1e-3,1e-6", tmp);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("perceptual"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stack fingerprints differ"), std::string::npos) << r.out;
}

TEST_F(CompareCli, BadInputExitsTwo) {
  auto r = run_tres(
      "compare " + (tmp / "a").string() + " " + (tmp / "nope").string() + " -o " + (tmp / "diff").string(), tmp);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "diff"));
  std::ofstream(tmp / "b/sheet.png") << "garbage";
  r = run_tres("compare " + dirs(), tmp);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("sheet.png"), std::string::npos) << r.err;
  r = run_tres("compare " + dirs() + " --tolerance PM1", tmp);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_tres("compare " + dirs() + " --threshold 2", tmp);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(CompareCli, FingerprintOf) {
  const auto r = run_tres("compare --fingerprint-of " + (tmp / "a/sheet.png").string(), tmp);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(13), "stack-1\n");
}

}  // namespace
}  // namespace tres::test
