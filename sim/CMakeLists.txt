# tres::sim: the coupled escape model of docs/model.md (aircraft, rocket, towline, crewman), its
# integrator and events, scenario files and the run-directory writer. No GL in here.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tres_sim ${sim_sources})
add_library(tres::sim ALIAS tres_sim)
target_include_directories(tres_sim PUBLIC include)
target_link_libraries(tres_sim
  PUBLIC tres::common tres::model Eigen3::Eigen
  PUBLIC nlohmann_json::nlohmann_json PRIVATE tres_warnings tres::yaml tres::fmt)
