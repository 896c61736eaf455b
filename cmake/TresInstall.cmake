# cmake --install: what a packager expects (docs/installing.md).
#
#   bin/tres                                   the program (component Runtime)
#   share/tres/{models,conditions,sweeps,examples}/   its data, found from bin/ at run time
#                                              (tres_data_folder(), cmake/TresData.cmake)
#   lib/libtres_*.a, include/tres/<module>/    the static libraries and their public headers
#   lib/cmake/tres/tresConfig.cmake & co.      find_package(tres): tres::common, tres::sim,
#                                              tres::judge, tres::pipeline, ... (Development)
#
# The rules live here, in one place, rather than in each module's CMakeLists.txt: the modules
# only say what they build, and the list below is the package's contents.

include(CMakePackageConfigHelpers)

# The exported libraries, in dependency order. tres_warnings is among them only because the
# static libraries link it (privately); its flags are BUILD_INTERFACE only (top CMakeLists.txt).
# tres_fmt is fmt's compiled part (common/src/fmt_compiled.cpp), which Debian ships only shared.
set(tres_exported tres_warnings tres_fmt tres_common tres_yaml tres_model tres_image tres_sim tres_assets tres_judge)
if(TARGET tres_render)
  list(APPEND tres_exported tres_render)
endif()
list(APPEND tres_exported tres_pipeline tres_sweep tres_report tres_compare)

foreach(target IN LISTS tres_exported)
  # tres_sim is tres::sim to a user, as the alias is inside this build.
  string(REGEX REPLACE "^tres_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  # Each module names its headers as `PUBLIC include` (a source-tree path). The installed
  # package finds them under include/ instead (INCLUDES DESTINATION below); the source path is
  # for this build only, and would otherwise be written into tresTargets.cmake.
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set(build_only)
    foreach(dir IN LISTS dirs)
      if(dir MATCHES "^\\$<")
        list(APPEND build_only "${dir}")  # already a generator expression
      else()
        list(APPEND build_only "$<BUILD_INTERFACE:${dir}>")
      endif()
      if(dir MATCHES "^${PROJECT_SOURCE_DIR}/.*/include$" AND IS_DIRECTORY "${dir}/tres")
        install(DIRECTORY "${dir}/tres" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
                FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
      endif()
    endforeach()
    set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${build_only}")
  endif()
endforeach()

install(TARGETS tres RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
install(TARGETS ${tres_exported} EXPORT tresTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(TRES_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/tres)
install(EXPORT tresTargets NAMESPACE tres:: DESTINATION ${TRES_INSTALL_CMAKEDIR} COMPONENT Development)

# What tresConfig.cmake must find again for the exported link lines: assimp the way this build
# found it (its CMake package, or pkg-config; assets/CMakeLists.txt, whose imported target is not
# visible here, hence the look at the link line), the renderer's dependencies only when it is built.
get_target_property(tres_assets_links tres_assets LINK_LIBRARIES)
if("assimp::assimp" IN_LIST tres_assets_links)
  set(TRES_ASSIMP_FROM_CONFIG ON)
else()
  set(TRES_ASSIMP_FROM_CONFIG OFF)
endif()
if(TARGET tres_render)
  set(TRES_WITH_RENDER ON)
else()
  set(TRES_WITH_RENDER OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tresConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tresConfig.cmake
  INSTALL_DESTINATION ${TRES_INSTALL_CMAKEDIR}
  PATH_VARS TRES_INSTALL_DATADIR)
# 0.x: a minor release may change the libraries' interfaces.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tresConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tresConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tresConfigVersion.cmake
        DESTINATION ${TRES_INSTALL_CMAKEDIR} COMPONENT Development)
