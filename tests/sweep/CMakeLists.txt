# Sweeps: sampling, sweep-file errors, running, sharding, merge, resume, the Slurm path.
set(sweep_test_libs tres::sweep tres::report tres::sim tres::common nlohmann_json::nlohmann_json tres::fmt)
tres_test_dir(sweep LIBS ${sweep_test_libs})
if(TARGET tres_test_sweep)
  target_compile_definitions(tres_test_sweep PRIVATE TRES_SLURM_SCRIPTS="${TRES_SOURCE_DIR}/scripts/slurm")
endif()
