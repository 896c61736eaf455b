# Bounded work (README "Limits"): absurd scenarios are refused with a message naming the field,
# or run within stated bounds of time and peak memory (measured in a child process); the same
# for sweep files and a run directory's scenario.resolved.yaml (test_inputs.cpp).
set(limits_libs tres::sim tres::sweep tres::common nlohmann_json::nlohmann_json)
if(TARGET tres::render)
  list(APPEND limits_libs tres::render)
endif()
tres_test_dir(limits LIBS ${limits_libs})
if(TARGET tres_test_limits AND TARGET tres::render)
  target_compile_definitions(tres_test_limits PRIVATE TRES_LIMITS_HAVE_RENDER=1)
endif()
