# tres_test_support: code only the tests and benchmarks use, kept out of the product's libraries
# and the tres binary: the synthetic run writer (made-up run directories for the renderer's tests
# and benchmarks) and the brute-force twins of the judge's geometry queries (the reference the
# tree queries are tested against). Added by the top level when tests or benchmarks are built.
add_library(tres_test_support STATIC src/synthetic_run.cpp src/brute_force.cpp)
target_include_directories(tres_test_support PUBLIC include)
# The brute-force twins stand on the judge's internal geometry header (judge/src/geometry_bvh.hpp).
target_include_directories(tres_test_support PUBLIC ${PROJECT_SOURCE_DIR}/judge/src)
target_link_libraries(tres_test_support PUBLIC tres::common tres::judge Eigen3::Eigen PRIVATE tres::model tres::fmt tres_warnings)
