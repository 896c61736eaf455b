# Needs the renderer; a build without it (TRES_BUILD_RENDER=OFF) has no render tests.
if(TARGET tres::render)
  tres_test_dir(render LIBS tres::render tres::image tres_test_support)
  # A tiny program that draws the fixture sheet into a PNG: the determinism test runs it as a
  # child process with different LP_NUM_THREADS (llvmpipe reads it once, when its screen starts).
  add_executable(tres_render_probe render_probe.cpp)
  target_link_libraries(tres_render_probe PRIVATE tres::render tres::image tres_test_support tres_warnings)
  target_include_directories(tres_render_probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(tres_test_render tres_render_probe)
  target_compile_definitions(tres_test_render PRIVATE TRES_RENDER_PROBE="$<TARGET_FILE:tres_render_probe>")
endif()
