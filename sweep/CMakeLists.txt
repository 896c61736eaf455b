# tres::sweep: envelope sweeps (full grid, Latin hypercube) and Monte Carlo over scenario
# parameters, sharding, resume and merge (docs/sweeps.md). Runs are judged in memory through
# tres::report's run_and_judge; only results.csv and sweep.json are written (and run
# directories with --histories).
file(GLOB sweep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tres_sweep ${sweep_sources})
add_library(tres::sweep ALIAS tres_sweep)
target_include_directories(tres_sweep PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(tres_sweep
  PUBLIC tres::pipeline tres::sim tres::common nlohmann_json::nlohmann_json
  PRIVATE tres::yaml tres::fmt Threads::Threads tres_warnings)
# The samples must be the same bytes everywhere: no fused multiply-add contraction.
target_compile_options(tres_sweep PRIVATE -ffp-contract=off)
