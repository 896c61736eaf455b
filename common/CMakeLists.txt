# tres::common: what every module shares and nothing physical: input errors with file and line,
# bounded reading of input files and their UTF-8 check, atomic file writing, content hashing,
# self-checking run directories (XXH3-64, libxxhash-dev), heap memory on huge pages, shortest round-trip number formatting, a sweep folder's results
# and a one_at_a_time sweep's sensitivity, the version, and where the data is at run time (data_dir.cpp).
# tres::fmt: fmt's compiled part, from its headers (cmake/TresStaticDeps.cmake says why). fmt's
# own code: no tres warning flags.
add_library(tres_fmt STATIC src/fmt_compiled.cpp)
add_library(tres::fmt ALIAS tres_fmt)
target_include_directories(tres_fmt SYSTEM PUBLIC $<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>)

configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(tres_common
  src/data_dir.cpp
  src/error.cpp
  src/atomic_file.cpp
  src/hash.cpp
  src/html.cpp
  src/huge_page_heap.cpp
  src/input_file.cpp
  src/names.cpp
  src/numfmt.cpp
  src/sensitivity.cpp
  src/shared_library.cpp
  src/sweep_results.cpp
  src/verify.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_library(tres::common ALIAS tres_common)
target_include_directories(tres_common PUBLIC include)
target_link_libraries(tres_common PRIVATE tres_warnings nlohmann_json::nlohmann_json PUBLIC tres::fmt)
# XXH3-64 from the system's xxHash (Debian: libxxhash-dev, scripts/setup.sh).
find_path(TRES_XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
if(tres_xxhash_archive)  # cmake/TresStaticDeps.cmake
  set(TRES_XXHASH_LIBRARY "${tres_xxhash_archive}")
else()
  find_library(TRES_XXHASH_SHARED_LIBRARY NAMES xxhash REQUIRED)
  set(TRES_XXHASH_LIBRARY "${TRES_XXHASH_SHARED_LIBRARY}")
endif()
target_include_directories(tres_common PRIVATE ${TRES_XXHASH_INCLUDE_DIR})
# The installed package names the library, not this machine's file of it (cmake/TresInstall.cmake).
target_link_libraries(tres_common PRIVATE $<BUILD_INTERFACE:${TRES_XXHASH_LIBRARY}> $<INSTALL_INTERFACE:xxhash>)
# The data beside the executable, relative (cmake/TresData.cmake): no absolute path compiled in.
set_source_files_properties(src/data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "TRES_DATA_FROM_BIN=\"${TRES_DATA_FROM_BIN}\"")

# tres::yaml: the one YAML reading toolkit (yaml_reader.hpp) of the scenario and sweep readers,
# a library of its own so that tres::common, which image and compare link, stays free of yaml-cpp.
add_library(tres_yaml src/yaml_reader.cpp)
add_library(tres::yaml ALIAS tres_yaml)
target_link_libraries(tres_yaml PUBLIC tres::common ${TRES_LINK_YAML_CPP} nlohmann_json::nlohmann_json PRIVATE tres_warnings tres::fmt)
# parallel_for.hpp, the one worker pool, starts std::threads.
find_package(Threads REQUIRED)
target_link_libraries(tres_common PUBLIC Threads::Threads)
# shared_library.cpp opens OSMesa, assimp and FreeType on first use.
target_link_libraries(tres_common PRIVATE ${CMAKE_DL_LIBS})
