# Every citation of a project document resolves (scripts/check-citations.cmake; issue 16):
# docs/<name>.md exists, docs/<name>.md §N has a heading §N, and nothing cites the
# specification's documents outside the repository. The fixture tree proves the check fails.
set(check ${TRES_SOURCE_DIR}/scripts/check-citations.cmake)
set(fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixture)

add_test(NAME Docs.Citations COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${TRES_SOURCE_DIR} -P ${check})
set_tests_properties(Docs.Citations PROPERTIES LABELS "docs")

# The fixture's bad citations make the check fail (non-zero exit)...
add_test(NAME Docs.Citations.FixtureFails COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${fixture} -P ${check})
set_tests_properties(Docs.Citations.FixtureFails PROPERTIES WILL_FAIL TRUE LABELS "docs")

# ... with one `file:line: what is wrong` per bad citation, in file order, and the count.
add_test(NAME Docs.Citations.FixtureMessages COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${fixture} -P ${check})
# The expected text is spelt with [.] and [M] so that neither the real scan nor
# scripts/retarget-citations.sh takes it for a citation.
set_tests_properties(Docs.Citations.FixtureMessages PROPERTIES LABELS "docs" PASS_REGULAR_EXPRESSION
  "README[.]md:6: cites docs/missing[.]md, which does not exist\nREADME[.]md:7: cites docs/present[.]md §2, which has no heading §2\nREADME[.]md:8: cites docs/present[.]md §1[.]3, which has no heading §1[.]3\nREADME[.]md:9: cites [M]ODEL[.]md, a document outside the repository[^\n]*\ncheck-citations: 7 citations checked in 2 of 2 files under [^\n]*; 4 failed")

# docs/conditions.md repeats the table of report/conditions/conditions.csv for readers: the two
# must agree (python3 is already a dependency of the generators).
find_program(TRES_PYTHON3 python3)
if(TRES_PYTHON3)
  add_test(NAME Docs.ConditionsTable
    COMMAND ${TRES_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_conditions_table.py ${TRES_SOURCE_DIR})
  set_tests_properties(Docs.ConditionsTable PROPERTIES LABELS "docs")
endif()
