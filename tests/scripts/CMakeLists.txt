# The repository's scripts, run as a user runs them.
add_test(NAME Scripts.CompareVersions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_versions.sh ${TRES_SOURCE_DIR}/scripts/compare-versions.sh
                 $<TARGET_FILE:tres>)
set_tests_properties(Scripts.CompareVersions PROPERTIES LABELS scripts TIMEOUT 300)
