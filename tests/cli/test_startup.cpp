// What a tres process loads before it does anything: commands that read no 3-D model and draw
// nothing open neither assimp nor any GL library (cli/assimp_on_demand.cpp, and
// render/src/gl_context_osmesa.cpp for GL). glibc's LD_DEBUG=libs lists every library the
// loader opens, before main and by dlopen. The timings are bench/commands.sh's, not a test's.
#include <gtest/gtest.h>

#include <string>

#include "cli_harness.hpp"

using namespace tres::test;

namespace {

/// `LD_DEBUG=libs tres ARGS`; the loader's log is on stderr.
Invocation run_tres_logging_libraries(const std::string& args, const TempDir& tmp) {
  const auto out = tmp / ".stdout", err = tmp / ".stderr";
  const std::string cmd = "LD_DEBUG=libs '" + std::string(TRES_EXE) + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Invocation r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// "find library=libX.so.N [0]; searching" / "trying file=/lib/.../libX.so.N".
bool opens(const std::string& loader_log, const std::string& library) {
  return loader_log.find("library=" + library) != std::string::npos ||
         loader_log.find("/" + library) != std::string::npos;
}

}  // namespace

TEST(CliStartup, VersionAndValidateOpenNoModelOrGlLibrary) {
  TempDir tmp("startup_light");
  for (const std::string& args : {std::string("--version"), "validate '" + source_path("examples/condition-01.yaml") + "'",
                                  std::string("params")}) {
    const auto r = run_tres_logging_libraries(args, tmp);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    ASSERT_TRUE(opens(r.err, "libc.so")) << "LD_DEBUG=libs printed nothing: the checks below would be vacuous";
    for (const char* heavy : {"libassimp", "libdraco", "libOSMesa", "libLLVM", "libGL"}) {
      EXPECT_FALSE(opens(r.err, heavy)) << args << " opens " << heavy;
    }
  }
}

TEST(CliStartup, RunOpensAssimpForTheJudgedModelButNoGl) {
  TempDir tmp("startup_run");
  const auto r = run_tres_logging_libraries(
      "run '" + source_path("examples/condition-01.yaml") + "' -o '" + (tmp / "run").string() + "' -q", tmp);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(opens(r.err, "libassimp")) << "the aircraft was judged without assimp?";
  EXPECT_FALSE(opens(r.err, "libOSMesa"));
  EXPECT_FALSE(opens(r.err, "libLLVM"));
}
