# Test tiers (docs/style.md): unit tests mirror the source tree (tests/<module>/), verification
# against closed forms and NASA check cases (tests/verification/), regression of full runs
# (tests/regression/), and the command line (tests/cli/). Each folder is one GoogleTest
# program built from its test_*.cpp files; a folder adds itself with tres_test_dir().

# tres_test_dir(NAME LIBS lib... [LABELS label...]): one gtest executable from this folder.
function(tres_test_dir name)
  cmake_parse_arguments(T "" "" "LIBS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  if(NOT sources)
    message(STATUS "tests/${name}: no test_*.cpp yet")
    return()
  endif()
  add_executable(tres_test_${name} ${sources})
  target_link_libraries(tres_test_${name} PRIVATE ${T_LIBS} tres_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(tres_test_${name} PRIVATE
    TRES_SOURCE_DIR="${TRES_SOURCE_DIR}"
    TRES_BINARY_DIR="${CMAKE_BINARY_DIR}"
    TRES_EXE="$<TARGET_FILE:tres>")
  gtest_discover_tests(tres_test_${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${name};${T_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child IN LISTS children)
  # support/ is the test-only library, added by the top level (the benchmarks link it too).
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt AND NOT child MATCHES "/support$")
    add_subdirectory(${child})
  endif()
endforeach()
