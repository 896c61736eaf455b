# libFuzzer targets (TRES_FUZZ=ON, clang only): the scenario parser, the sweep parser and the
# run-directory reader (history.csv & co.). The entry points are in targets.hpp, shared with
# tests/fuzz_regressions/, which replays every committed crash input in the ordinary build.
# scripts/check-build.sh configures this build with TRES_SANITIZE=ON, beside the sanitizer
# test programs (one clang folder for the `sanitize` and `fuzz` stages of ./test.sh).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRES_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT TARGET tres::render)
  message(FATAL_ERROR "TRES_FUZZ needs TRES_BUILD_RENDER=ON (the history target reads through tres::render)")
endif()

# The libraries the targets reach are instrumented for coverage, which libFuzzer steers by. In
# the test programs of the same build the hooks are the sanitizer runtime's empty defaults.
foreach(lib tres_common tres_yaml tres_sim tres_sweep tres_render)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

foreach(target scenario sweep history)
  add_executable(tres_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(tres_fuzz_${target} PRIVATE tres::sim tres::sweep tres::render tres::common tres_warnings)
  target_compile_options(tres_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(tres_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(tres_fuzz DEPENDS tres_fuzz_scenario tres_fuzz_sweep tres_fuzz_history)
