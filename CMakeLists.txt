cmake_minimum_required(VERSION 3.25)
project(tres VERSION 0.1.0 DESCRIPTION "Tractor-rocket escape simulator" LANGUAGES CXX)

# Options are prefixed TRES_; tests and benchmarks only when tres is the top-level project.
# Off for users (a newer compiler may warn where ours does not); ./test.sh, CI and the check
# builds turn it on.
option(TRES_WERROR "Treat compiler warnings as errors" OFF)
option(TRES_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(TRES_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(TRES_BUILD_RENDER "Build the OSMesa renderer (render/, tres plot, tres animate)" ON)
option(TRES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRES_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# The install layout (bin/, lib/, include/, share/tres/) and how the data is found at run time,
# in the build tree as in an installed tree (cmake/TresData.cmake, docs/installing.md).
include(GNUInstallDirs)
include(TresData)

# One interface target carries the warning flags so every module gets the same ones. The static
# libraries link it privately, so it is in the exported set (cmake/TresInstall.cmake), but its
# flags are for this build only: a program that uses the installed libraries gets none of them.
add_library(tres_warnings INTERFACE)
set(tres_warning_flags -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                       -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(TRES_WERROR)
  list(APPEND tres_warning_flags -Werror)
endif()
target_compile_options(tres_warnings INTERFACE "$<BUILD_INTERFACE:${tres_warning_flags}>")
if(TRES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Static archives and libstdc++ linked in, for a fast start (TRES_STATIC_DEPS).
include(TresStaticDeps)

# tres_soname_of(VAR LIBRARY_FILE DEFAULT): the SONAME of a shared library file (objdump -p),
# for the libraries tres opens with dlopen instead of linking; DEFAULT when it cannot be read.
function(tres_soname_of var library_file default)
  set(soname "${default}")
  if(library_file AND CMAKE_OBJDUMP)
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${library_file} OUTPUT_VARIABLE dynamic ERROR_QUIET)
    if(dynamic MATCHES "SONAME +([^ \n]+)")
      set(soname "${CMAKE_MATCH_1}")
    endif()
  endif()
  set(${var} "${soname}" PARENT_SCOPE)
endfunction()

# The source tree, for the test programs and benchmarks only (they read goldens and fixtures
# from it); the libraries and tres find their data at run time (common/include/tres/common/data_dir.hpp).
set(TRES_SOURCE_DIR ${PROJECT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(image)
add_subdirectory(sim)
add_subdirectory(assets)
add_subdirectory(judge)
if(TRES_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(pipeline)
add_subdirectory(report)
add_subdirectory(compare)
add_subdirectory(sweep)
add_subdirectory(cli)
if(TRES_FUZZ)
  add_subdirectory(fuzz)
endif()
tres_data_folder(examples ${PROJECT_SOURCE_DIR}/examples PATTERNS *.yaml)

# cmake --install: bin/tres, share/tres/, the static libraries, their headers and the CMake
# package (find_package(tres)).
include(TresInstall)

# Test-only code (tests/support/CMakeLists.txt): not in the libraries nor in the tres binary.
if(TRES_BUILD_TESTS OR TRES_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()

if(TRES_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(TRES_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
