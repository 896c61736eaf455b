# Google Benchmark programs; figures are recorded in docs/performance.md.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  # The frame and sheet benchmarks draw: not in a build without the renderer.
  if(NOT TARGET tres::render AND name MATCHES "^bench_(animation_frame|render_sheet|report_sheet)$")
    continue()
  endif()
  add_executable(${name} ${src})
  set(libs tres::sim tres::judge tres::pipeline tres::report)
  if(TARGET tres::render)
    list(APPEND libs tres::render)
  endif()
  if(TARGET tres::compare)
    list(APPEND libs tres::compare)
  endif()
  target_link_libraries(${name} PRIVATE ${libs} tres_test_support tres_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TRES_SOURCE_DIR="${TRES_SOURCE_DIR}")
endforeach()

# Not a benchmark: makes the one-pixel-different page pair that bench/commands.sh compares.
add_executable(bench_change_one_pixel change_one_pixel.cpp)
target_link_libraries(bench_change_one_pixel PRIVATE tres::image tres_warnings)

# Not a Google Benchmark either: the work-precision study of docs/integrator.md (DOPRI5, BS23, DOP853
# at rtol 1e-5 to 1e-10 against a tight solution); bench/work_precision_svg.py draws its CSV.
add_executable(work_precision work_precision.cpp)
target_link_libraries(work_precision PRIVATE tres::sim tres_warnings tres::fmt)
target_compile_definitions(work_precision PRIVATE TRES_SOURCE_DIR="${TRES_SOURCE_DIR}")
