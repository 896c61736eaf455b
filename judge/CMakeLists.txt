# tres::judge: docs/model.md §10, the judgement of a run (extracted, clear of the aircraft, forces).
# Sources are globbed so that the clearance geometry and the force figures can grow side by side.
# The envelope's convex hull comes from Qhull's reentrant library (Debian's libqhull-dev), linked
# statically so that no further shared library is loaded at start-up.
find_package(Qhull CONFIG REQUIRED)
file(GLOB judge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tres_judge ${judge_sources})
add_library(tres::judge ALIAS tres_judge)
target_include_directories(tres_judge PUBLIC include)
target_link_libraries(tres_judge PUBLIC tres::common tres::model tres::assets Eigen3::Eigen PRIVATE Qhull::qhullstatic_r tres_warnings)
