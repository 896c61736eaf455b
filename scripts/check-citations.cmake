# Every citation of a project document resolves (issue 16 item 2).
#
#   cmake -DSOURCE_DIR=<tree> -P scripts/check-citations.cmake
#
# Scans the tree's *.cpp, *.hpp, *.h, CMakeLists.txt, *.cmake, *.sh, *.py, *.yaml, docs/*.md
# and every README.md (skipping build*/, out/, .git/ and the failing fixture tests/docs/fixture/)
# for
#   - docs/<name>.md            the file must exist;
#   - docs/<name>.md §N[.M]     ... and have a heading (a line starting with #) holding §N[.M];
#                               a list or range right after it ("§4, §6", "§3-§7") is checked
#                               section by section;
#   - a bare name of the specification documents that are not in the repository (the upper-case
#     MODEL, AIRCRAFT, RENDERING, STYLE or CONDITIONS followed by .md, not written as docs/...):
#     always an error (scripts/retarget-citations.sh rewrites them to our documents).
# Prints `file:line: what is wrong` for each failure and the count of citations checked; exits
# non-zero when anything failed. Needs nothing but CMake.

if(NOT DEFINED SOURCE_DIR)
  get_filename_component(SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
if(NOT IS_DIRECTORY "${SOURCE_DIR}")
  message(FATAL_ERROR "check-citations: SOURCE_DIR '${SOURCE_DIR}' is not a directory")
endif()

# The specification's file names, spelt so that this file does not cite them itself.
set(spec_names "MODEL|AIRCRAFT|RENDERING|STYLE|CONDITIONS")
set(section_re "§[0-9]+(\\.[0-9]+)*")

# --- the files to scan --------------------------------------------------------------------
file(GLOB top RELATIVE "${SOURCE_DIR}" LIST_DIRECTORIES true "${SOURCE_DIR}/*")
set(files "")
foreach(entry IN LISTS top)
  if(entry MATCHES "^(build.*|out|\\.git)$")
    continue()
  endif()
  if(IS_DIRECTORY "${SOURCE_DIR}/${entry}")
    file(GLOB_RECURSE found RELATIVE "${SOURCE_DIR}" LIST_DIRECTORIES false
      "${SOURCE_DIR}/${entry}/*.cpp" "${SOURCE_DIR}/${entry}/*.hpp" "${SOURCE_DIR}/${entry}/*.h"
      "${SOURCE_DIR}/${entry}/CMakeLists.txt" "${SOURCE_DIR}/${entry}/*.cmake"
      "${SOURCE_DIR}/${entry}/*.sh" "${SOURCE_DIR}/${entry}/*.py" "${SOURCE_DIR}/${entry}/*.yaml"
      "${SOURCE_DIR}/${entry}/README.md")
    list(APPEND files ${found})
    if(entry STREQUAL "docs")
      file(GLOB found RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/docs/*.md")
      list(APPEND files ${found})
    endif()
  elseif(entry MATCHES "(\\.(cpp|hpp|h|cmake|sh|py|yaml)|^CMakeLists\\.txt|^README\\.md)$")
    list(APPEND files "${entry}")
  endif()
endforeach()
list(REMOVE_DUPLICATES files)
list(FILTER files EXCLUDE REGEX "(^|/)(build[^/]*|out|\\.git)/")
list(FILTER files EXCLUDE REGEX "^tests/docs/fixture/")
list(SORT files)

# split_lines(OUT VAR): the text in VAR as one list element per line, with the characters that
# CMake's lists treat specially (; [ ] \) replaced by placeholders so that line numbers stay right.
function(split_lines out var)
  string(REPLACE "\\" "<bs>" _c "${${var}}")
  string(REPLACE ";" "<sc>" _c "${_c}")
  string(REPLACE "[" "<lb>" _c "${_c}")
  string(REPLACE "]" "<rb>" _c "${_c}")
  string(REPLACE "\n" ";" _c "${_c}")
  set(${out} "${_c}" PARENT_SCOPE)
endfunction()

# headings_of(NAME): the sections of docs/<NAME>.md (each heading's first §N[.M]) into
# headings_NAME; "missing" when the file does not exist.
function(headings_of name)
  set(path "${SOURCE_DIR}/docs/${name}.md")
  if(NOT EXISTS "${path}")
    set(headings_${name} "missing" PARENT_SCOPE)
    return()
  endif()
  file(READ "${path}" text)
  split_lines(lines text)
  set(sections "present")
  foreach(line IN LISTS lines)
    if(line MATCHES "^#+ " AND line MATCHES "${section_re}")
      string(REGEX MATCH "${section_re}" s "${line}")
      string(REPLACE "§" "" s "${s}")
      list(APPEND sections "${s}")
    endif()
  endforeach()
  set(headings_${name} "${sections}" PARENT_SCOPE)
endfunction()

set(checked 0)
set(failures 0)
set(scanned 0)
foreach(rel IN LISTS files)
  file(READ "${SOURCE_DIR}/${rel}" content)
  if(NOT content MATCHES "\\.md")
    continue()
  endif()
  math(EXPR scanned "${scanned} + 1")
  split_lines(lines content)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(NOT line MATCHES "\\.md")
      continue()
    endif()
    # Citations of our documents, with an optional section and a list or range after it.
    string(REGEX MATCHALL "docs/[A-Za-z0-9_-]+\\.md( ${section_re}(( ?, ?| ?- ?| ?– ?| and )${section_re})*)?"
      cites "${line}")
    foreach(cite IN LISTS cites)
      string(REGEX MATCH "^docs/([A-Za-z0-9_-]+)\\.md" _ "${cite}")
      set(name "${CMAKE_MATCH_1}")
      if(NOT DEFINED headings_${name})
        headings_of("${name}")
      endif()
      math(EXPR checked "${checked} + 1")
      if(headings_${name} STREQUAL "missing")
        message("${rel}:${n}: cites docs/${name}.md, which does not exist")
        math(EXPR failures "${failures} + 1")
        continue()
      endif()
      string(REGEX MATCHALL "${section_re}" sections "${cite}")
      foreach(sec IN LISTS sections)
        string(REPLACE "§" "" num "${sec}")
        list(FIND headings_${name} "${num}" at)
        if(at LESS 1)
          message("${rel}:${n}: cites docs/${name}.md §${num}, which has no heading §${num}")
          math(EXPR failures "${failures} + 1")
        endif()
      endforeach()
    endforeach()
    # Bare names of the specification's documents: outside the repository.
    string(REGEX MATCHALL "[A-Za-z0-9_./-]*(${spec_names})\\.md" bare "${line}")
    foreach(b IN LISTS bare)
      if(b MATCHES "^docs/")
        continue()  # docs/<NAME>.md in upper case: checked above as a file of docs/
      endif()
      if(b MATCHES "^(.*/)?(${spec_names})\\.md$")
        math(EXPR checked "${checked} + 1")
        message("${rel}:${n}: cites ${b}, a document outside the repository; cite docs/ (scripts/retarget-citations.sh)")
        math(EXPR failures "${failures} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()

list(LENGTH files nfiles)
message("check-citations: ${checked} citations checked in ${scanned} of ${nfiles} files under ${SOURCE_DIR}; ${failures} failed")
if(failures GREATER 0)
  message(FATAL_ERROR "check-citations: ${failures} citation(s) do not resolve")
endif()
