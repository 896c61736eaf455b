// The Slurm path of docs/sweeps.md: the generated job array (one shard per task, then a merge
// job with an afterok dependency) must give results byte-identical to one unsharded run.
//  - Always: with scripts/slurm/fake-sbatch, a stand-in that runs the array tasks here.
//  - Where Slurm is installed and can start (a single-machine cluster with its own munge and
//    configuration in a temp dir): with the real sbatch. Skips, saying why, otherwise.
#include <cstdlib>

#include <gtest/gtest.h>

#include "sweep_test_util.hpp"

using tres::test::slurp;
using tres::test::TempDir;

namespace {
int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(SweepSlurm, JobArrayWithAStandInSbatch) {
  TempDir tmp("fake_slurm");
  const auto file = tmp.write("b.yaml", tres::test::boundary_sweep(10));
  ASSERT_EQ(tres::test::run_tres("sweep " + file.string() + " --out " + (tmp / "whole").string(), tmp).exit_code, 0);
  const std::string scripts = TRES_SLURM_SCRIPTS;
  const std::string cmd = "TRES=" + std::string(TRES_EXE) + " SBATCH=" + scripts +
                          "/fake-sbatch FAKE_SBATCH_STATE=" + tmp.path.string() + " " + scripts +
                          "/tres-sweep-array.sh " + file.string() + " " + (tmp / "cluster").string() + " 4 1 > " +
                          (tmp / "submit.log").string() + " 2>&1";
  ASSERT_EQ(shell(cmd), 0) << slurp(tmp / "submit.log") << slurp(tmp / "cluster" / "fake-sbatch.log");
  EXPECT_NE(slurp(tmp / "submit.log").find("array job 1001 (4 tasks), merge job 1002"), std::string::npos)
      << slurp(tmp / "submit.log");
  for (int i = 1; i <= 4; ++i)
    EXPECT_TRUE(std::filesystem::exists(tmp / "cluster" / ("shard-" + std::to_string(i)) / "results.csv"));
  EXPECT_EQ(slurp(tmp / "cluster" / "merged" / "results.csv"), slurp(tmp / "whole" / "results.csv"));
  EXPECT_EQ(slurp(tmp / "cluster" / "merged" / "sweep.json"), slurp(tmp / "whole" / "sweep.json"));
  const std::string array = slurp(tmp / "cluster" / "array.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=1-4"), std::string::npos);
  EXPECT_NE(array.find("--shard \"$SLURM_ARRAY_TASK_ID/4\""), std::string::npos);
}

TEST(SweepSlurm, RealSingleMachineSlurm) {
  if (shell("command -v slurmctld >/dev/null 2>&1 && command -v slurmd >/dev/null 2>&1 && command -v munged >/dev/null "
            "2>&1 "
            "&& command -v sbatch >/dev/null 2>&1") != 0)
    GTEST_SKIP()
        << "Slurm is not installed (Debian: slurmctld slurmd slurm-client munge); the stand-in test covers the scripts";
  TempDir tmp("real_slurm");
  const auto file = tmp.write("b.yaml", tres::test::boundary_sweep(6));
  ASSERT_EQ(tres::test::run_tres("sweep " + file.string() + " --out " + (tmp / "whole").string(), tmp).exit_code, 0);
  const int rc = shell(std::string(TRES_SLURM_SCRIPTS) + "/local-slurm-run.sh " + TRES_EXE + " " + file.string() + " " +
                       (tmp / "slurm").string() + " 3 > " + (tmp / "slurm.log").string() + " 2>&1");
  if (rc == 77) GTEST_SKIP() << slurp(tmp / "slurm.log");
  ASSERT_EQ(rc, 0) << slurp(tmp / "slurm.log");
  EXPECT_EQ(slurp(tmp / "slurm" / "out" / "merged" / "results.csv"), slurp(tmp / "whole" / "results.csv"));
  EXPECT_EQ(slurp(tmp / "slurm" / "out" / "merged" / "sweep.json"), slurp(tmp / "whole" / "sweep.json"));
}
