// The GL library is opened when the first context is made, not when tres starts: a command
// that draws nothing loads no libOSMesa/libLLVM (glibc's LD_DEBUG=libs lists every library the
// loader opens, before main and by dlopen), and a missing library is a clear error (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../cli/cli_harness.hpp"
#include "tres/test_support/synthetic_run.hpp"

using namespace tres::test;
namespace fs = std::filesystem;

TEST(GlLoading, CommandsThatDrawNothingOpenNoGlLibrary) {
  if (!fs::exists(TRES_EXE)) GTEST_SKIP() << "the tres executable is not built (" << TRES_EXE << ")";
  TempDir tmp("gl_loading_none");
  for (const std::string& args :
       {std::string("--version"), "validate '" + source_path("examples/condition-01.yaml") + "'"}) {
    const auto r = run_tres_with("LD_DEBUG=libs", args, tmp);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    EXPECT_TRUE(opens(r.err, "libc.so")) << "LD_DEBUG=libs printed nothing: the check below would be vacuous";
    EXPECT_FALSE(opens(r.err, "libOSMesa")) << args;
    EXPECT_FALSE(opens(r.err, "libLLVM")) << args;
    EXPECT_FALSE(opens(r.err, "libGL")) << args;
  }
}

TEST(GlLoading, DrawingOpensOsmesaOnDemand) {
  if (!fs::exists(TRES_EXE)) GTEST_SKIP() << "the tres executable is not built (" << TRES_EXE << ")";
  TempDir tmp("gl_loading_sheet");
  tres::render::write_synthetic_run(tmp / "run");
  const auto r = run_tres_with(
      "LD_DEBUG=libs", "plot sheet '" + (tmp / "run").string() + "' -o '" + (tmp / "sheet.png").string() + "'", tmp);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(opens(r.err, "libOSMesa")) << "the sheet was drawn without OSMesa?";
  EXPECT_TRUE(fs::exists(tmp / "sheet.png"));
}

TEST(GlLoading, MissingLibraryIsBadInputNamingIt) {
  if (!fs::exists(TRES_EXE)) GTEST_SKIP() << "the tres executable is not built (" << TRES_EXE << ")";
  TempDir tmp("gl_loading_missing");
  tres::render::write_synthetic_run(tmp / "run");
  const std::string missing = (tmp / "no-such-dir" / "libOSMesa.so.8").string();
  const auto r =
      run_tres_with("TRES_OSMESA_LIBRARY='" + missing + "'",
                    "plot sheet '" + (tmp / "run").string() + "' -o '" + (tmp / "sheet.png").string() + "'", tmp);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot open the OpenGL library"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("libosmesa6"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "sheet.png"));
}

TEST(GlLoading, ALibraryThatIsNotOsmesaIsBadInput) {
  if (!fs::exists(TRES_EXE)) GTEST_SKIP() << "the tres executable is not built (" << TRES_EXE << ")";
  TempDir tmp("gl_loading_wrong");
  tres::render::write_synthetic_run(tmp / "run");
  const auto r =
      run_tres_with("TRES_OSMESA_LIBRARY=libz.so.1",
                    "plot sheet '" + (tmp / "run").string() + "' -o '" + (tmp / "sheet.png").string() + "'", tmp);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("libz.so.1: OSMesaCreateContextAttribs: not found"), std::string::npos) << r.err;
}
