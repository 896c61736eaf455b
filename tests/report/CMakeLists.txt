# The report pipeline: its plan against docs/conditions.md, and `tres report` end to end on three
# runs (--only 1,8,8b): report.json vs the run summaries, incremental reruns, --jobs
# independence, SIGKILL recovery, and index.html in headless Chromium.
set(report_test_libs tres::report tres::common tres::sim nlohmann_json::nlohmann_json)
if(TARGET tres::image)
  list(APPEND report_test_libs tres::image)
endif()
tres_test_dir(report LIBS ${report_test_libs})
if(TARGET tres_test_report AND TARGET tres::render)
  target_compile_definitions(tres_test_report PRIVATE TRES_TEST_HAVE_RENDER=1)
endif()
