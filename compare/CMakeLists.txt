# tres::compare: what changed between two output trees (tres compare). Three levels: numbers
# (history CSVs on the base's time grid, JSON field by field), exact pixels (same stack
# fingerprint) and perceptual (YIQ distance, clusters, windowed SSIM); report.json and index.html.
add_library(tres_compare
  src/image_diff.cpp
  src/table_diff.cpp
  src/json_diff.cpp
  src/tree.cpp
  src/report.cpp)
add_library(tres::compare ALIAS tres_compare)
target_include_directories(tres_compare PUBLIC include)
target_link_libraries(tres_compare
  PUBLIC tres::image tres::common nlohmann_json::nlohmann_json
  PRIVATE tres::fmt tres_warnings)
