# Where tres's data lives, installed and in the build tree (docs/installing.md). The libraries
# find it at run time (common/include/tres/common/data_dir.hpp); nothing absolute is compiled
# in, so the binary that `cmake --install` copies is the one the tests ran.
#
#  - installed: ${CMAKE_INSTALL_DATADIR}/tres (share/tres) beside ${CMAKE_INSTALL_BINDIR}
#    (bin), found from the executable through TRES_DATA_FROM_BIN, the one relative to the other;
#  - build tree: ${CMAKE_BINARY_DIR}/share/tres, the same layout made of symbolic links into the
#    source tree (edits to a condition file are seen without reconfiguring), marked with
#    tres-build-tree.txt so that the test programs in build/tests/*/ find it by walking up.
#
# A module declares its folder of data with tres_data_folder(); that makes the link and the
# install rule from one line, so the two layouts cannot drift apart.

set(TRES_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/tres)

# The data relative to the executable. Both install folders relative (the GNUInstallDirs
# defaults) keep the installed tree relocatable; an absolute one cannot be, and says so.
if(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
  message(WARNING "CMAKE_INSTALL_BINDIR or CMAKE_INSTALL_DATADIR is absolute: the installed tres "
                  "finds its data only where it was installed, not after a move")
  file(RELATIVE_PATH TRES_DATA_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/tres")
else()
  # Any prefix gives the same answer; /prefix only stands for it.
  file(RELATIVE_PATH TRES_DATA_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${TRES_INSTALL_DATADIR}")
endif()

set(TRES_BUILD_DATA_DIR ${CMAKE_BINARY_DIR}/share/tres)
file(MAKE_DIRECTORY ${TRES_BUILD_DATA_DIR})
file(CONFIGURE OUTPUT ${TRES_BUILD_DATA_DIR}/tres-build-tree.txt CONTENT
"This share/tres belongs to a build tree: its folders are symbolic links into the source tree,
${PROJECT_SOURCE_DIR}. The programs of the build tree find their data here (common/include/tres/common/data_dir.hpp);
an installed tree (cmake --install) holds copies of the files instead, and no such marker.
")

# tres_data_folder(NAME SOURCE_DIR PATTERNS glob...): share/tres/NAME is SOURCE_DIR, its files
# matching the globs installed (others, such as generator scripts, stay in the source tree).
function(tres_data_folder name source_dir)
  cmake_parse_arguments(D "" "" "PATTERNS" ${ARGN})
  if(NOT IS_DIRECTORY "${source_dir}")
    message(FATAL_ERROR "tres_data_folder(${name}): ${source_dir} is not a folder")
  endif()
  file(CREATE_LINK "${source_dir}" "${TRES_BUILD_DATA_DIR}/${name}" SYMBOLIC)
  set(patterns)
  foreach(p IN LISTS D_PATTERNS)
    list(APPEND patterns PATTERN "${p}")
  endforeach()
  install(DIRECTORY "${source_dir}/" DESTINATION "${TRES_INSTALL_DATADIR}/${name}" COMPONENT Runtime
          FILES_MATCHING ${patterns})
endfunction()
