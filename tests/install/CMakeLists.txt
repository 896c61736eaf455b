# The installed tree, moved (issue 17 item 1; docs/installing.md): tres run, plot sheet and
# report from it, no source or build path in the installed binary, and find_package(tres) from a
# program of one's own (consumer/). Label `install`; not among scripts/check-build.sh's
# check_labels, so the sanitizer tree, which builds only some targets, does not run it. It
# draws, so it needs the renderer.
if(NOT TARGET tres::render)
  return()
endif()
add_test(NAME Install.MovedTree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${TRES_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_GENERATOR})
set_tests_properties(Install.MovedTree PROPERTIES LABELS install TIMEOUT 600)
