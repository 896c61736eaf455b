// What a tres process loads before it does anything: commands that read no 3-D model and draw
// nothing open neither assimp, FreeType nor any GL library (cli/assimp_on_demand.cpp,
// cli/freetype_on_demand.cpp, and render/src/gl_context_osmesa.cpp for GL). glibc's LD_DEBUG=libs lists every library the
// loader opens, before main and by dlopen. The timings are bench/commands.sh's, not a test's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.hpp"

using namespace tres::test;

TEST(CliStartup, VersionAndValidateOpenNoModelOrGlLibrary) {
  TempDir tmp("startup_light");
  for (const std::string& args :
       {std::string("--version"), "validate '" + source_path("examples/condition-01.yaml") + "'",
        std::string("params")}) {
    const auto r = run_tres_with("LD_DEBUG=libs", args, tmp);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    ASSERT_TRUE(opens(r.err, "libc.so")) << "LD_DEBUG=libs printed nothing: the checks below would be vacuous";
    for (const char* heavy : {"libassimp", "libdraco", "libOSMesa", "libLLVM", "libGL", "libfreetype"}) {
      EXPECT_FALSE(opens(r.err, heavy)) << args << " opens " << heavy;
    }
  }
}

// The libraries linked in (cmake/TresStaticDeps.cmake; the list comes from the build's choice:
// fmt always, libstdc++ and libgcc, yaml-cpp, libpng, zlib and xxHash where their archives
// were taken): a process maps and relocates none of them.
TEST(CliStartup, VersionOpensNoLibraryThatIsLinkedIn) {
  TempDir tmp("startup_static");
  const auto r = run_tres_with("LD_DEBUG=libs", "--version", tmp);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(opens(r.err, "libc.so")) << "LD_DEBUG=libs printed nothing: the checks below would be vacuous";
  std::stringstream names(TRES_TEST_LINKED_IN);
  int checked = 0;
  for (std::string name; std::getline(names, name, ',');) {
    EXPECT_FALSE(opens(r.err, name)) << "--version opens " << name;
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

TEST(CliStartup, RunOpensAssimpForTheJudgedModelButNoGl) {
  TempDir tmp("startup_run");
  const auto r = run_tres_with(  // the model's copy (below) would spare assimp
      "TRES_CACHE_DIR=none LD_DEBUG=libs",
      "run '" + source_path("examples/condition-01.yaml") + "' -o '" + (tmp / "run").string() + "' -q", tmp);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(opens(r.err, "libassimp")) << "the aircraft was judged without assimp?";
  EXPECT_FALSE(opens(r.err, "libOSMesa"));
  EXPECT_FALSE(opens(r.err, "libLLVM"));
  EXPECT_FALSE(opens(r.err, "libfreetype")) << "a run lays out no text";
}

namespace {

/// Every file of a run directory, by name.
std::map<std::string, std::string> run_files(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename().string()] = slurp(e.path());
  return files;
}

}  // namespace

TEST(CliStartup, TheJudgedModelsCopyGivesByteIdenticalRunsWithoutAssimp) {
  TempDir tmp("startup_model_copy");
  std::string scenario = source_path("examples/condition-01.yaml");
  scenario.insert(scenario.begin(), '\'');
  scenario.push_back('\'');
  const auto cache = tmp / "cache";
  const auto run = [&](const std::string& cache_dir, const std::string& out) {
    std::string args = "run " + scenario;
    args.append(" -o '").append((tmp / out).string()).append("' -q");
    std::string env = "TRES_CACHE_DIR='";
    env.append(cache_dir).append("'");
    const auto r = run_tres_with(env + " LD_DEBUG=libs", args, tmp);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return opens(r.err, "libassimp");
  };
  EXPECT_TRUE(run("none", "plain")) << "TRES_CACHE_DIR=none loads the glTF";
  EXPECT_FALSE(std::filesystem::exists(cache));
  EXPECT_TRUE(run(cache.string(), "cold")) << "the first run loads the glTF and writes the copy";
  ASSERT_TRUE(std::filesystem::exists(cache));
  std::vector<std::filesystem::path> copies;
  for (const auto& e : std::filesystem::directory_iterator(cache)) copies.push_back(e.path());
  ASSERT_EQ(copies.size(), 1U);
  EXPECT_FALSE(run(cache.string(), "warm")) << "the second run reads the copy, without assimp";

  // A damaged copy is not used: the run loads the glTF, gives the same bytes, renews the copy.
  const std::string good = slurp(copies[0]);
  std::string damaged = good;
  damaged[damaged.size() / 2] = static_cast<char>(damaged[damaged.size() / 2] ^ 0x01);
  std::ofstream(copies[0], std::ios::binary) << damaged;
  EXPECT_TRUE(run(cache.string(), "damaged"));
  EXPECT_EQ(slurp(copies[0]), good);
  std::ofstream(copies[0], std::ios::binary) << good.substr(0, good.size() / 3);  // truncated
  EXPECT_TRUE(run(cache.string(), "truncated"));

  const auto plain = run_files(tmp / "plain");
  ASSERT_FALSE(plain.empty());
  for (const char* other : {"cold", "warm", "damaged", "truncated"}) {
    EXPECT_TRUE(run_files(tmp / other) == plain) << other << " differs from the run without the copy";
  }
}
