# tres::report: the flight conditions and the pipeline that runs them and writes the report.
# The figure-drawing part (report_figures.cpp) needs the renderer; without it (TRES_BUILD_RENDER
# OFF) report_figures_none.cpp stands in and the report has runs, report.json and index.html only.
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(TARGET tres::render)
  list(FILTER report_sources EXCLUDE REGEX "/report_figures_none\\.cpp$")
else()
  list(FILTER report_sources EXCLUDE REGEX "/report_figures\\.cpp$")
endif()
add_library(tres_report ${report_sources})
add_library(tres::report ALIAS tres_report)
target_include_directories(tres_report PUBLIC include)
target_link_libraries(tres_report PUBLIC tres::common tres::sim tres::judge tres::pipeline PRIVATE tres_warnings tres::fmt)
target_link_libraries(tres_report PRIVATE tres::assets tres::sweep)
# Found at run time in share/tres/conditions and share/tres/sweeps (cmake/TresData.cmake); the
# sweeps name their base scenario as ../conditions/..., which the layout keeps.
tres_data_folder(conditions ${CMAKE_CURRENT_SOURCE_DIR}/conditions PATTERNS *.yaml *.json *.csv README.md)
tres_data_folder(sweeps ${CMAKE_CURRENT_SOURCE_DIR}/sweeps PATTERNS *.yaml appendix.txt README.md)
if(TARGET tres::render)
  target_link_libraries(tres_report PRIVATE tres::render tres::image)
endif()
