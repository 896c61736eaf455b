# tres::common: what every module shares and nothing physical: input errors with file and line,
# bounded reading of input files and their UTF-8 check, atomic file writing, content hashing,
# shortest round-trip number formatting, a sweep folder's results, the version.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(tres_common
  src/error.cpp
  src/atomic_file.cpp
  src/hash.cpp
  src/html.cpp
  src/input_file.cpp
  src/numfmt.cpp
  src/sweep_results.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_library(tres::common ALIAS tres_common)
target_include_directories(tres_common PUBLIC include)
target_link_libraries(tres_common PRIVATE tres_warnings nlohmann_json::nlohmann_json PUBLIC fmt::fmt)
