# The tres executable: one file per command group (run/validate/params, plot, animate, report,
# compare, sweep), registered in main.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(cli_libs tres::common tres::sim tres::judge tres::report tres::sweep tres::compare CLI11::CLI11 nlohmann_json::nlohmann_json tres::fmt)
if(TARGET tres::render)
  list(APPEND cli_libs tres::render)
else()
  # Commands that draw (and the text library's loader) are left out of a build without the renderer.
  list(FILTER cli_sources EXCLUDE REGEX "/(plot_command|animate_command|freetype_on_demand)\\.cpp$")
endif()
add_executable(tres ${cli_sources})
target_link_libraries(tres PRIVATE ${cli_libs} tres_warnings)
if(TARGET tres::render)
  target_compile_definitions(tres PRIVATE TRES_HAVE_RENDER=1)
endif()

# assimp is opened on first use (assimp_on_demand.cpp defines the entry points tres::assets
# calls), so a command that loads no model does not pay for loading it: link with
# --as-needed so that libassimp, still on the link line through tres::assets, is dropped
# from the executable's DT_NEEDED when nothing resolves to it.
find_library(TRES_ASSIMP_LIBRARY_FILE NAMES assimp)
tres_soname_of(tres_assimp_soname "${TRES_ASSIMP_LIBRARY_FILE}" "libassimp.so.5")
set_source_files_properties(assimp_on_demand.cpp PROPERTIES
  COMPILE_DEFINITIONS "TRES_ASSIMP_SONAME=\"${tres_assimp_soname}\"")
# FreeType the same way (freetype_on_demand.cpp): only the commands that draw lay out text.
if(TARGET tres::render)
  find_package(Freetype REQUIRED)
  find_library(TRES_FREETYPE_LIBRARY_FILE NAMES freetype)
  tres_soname_of(tres_freetype_soname "${TRES_FREETYPE_LIBRARY_FILE}" "libfreetype.so.6")
  set_source_files_properties(freetype_on_demand.cpp PROPERTIES
    COMPILE_DEFINITIONS "TRES_FREETYPE_SONAME=\"${tres_freetype_soname}\"")
  target_include_directories(tres SYSTEM PRIVATE ${FREETYPE_INCLUDE_DIRS})
endif()
target_link_options(tres PRIVATE -Wl,--as-needed)
# libstdc++ and libgcc linked in (cmake/TresStaticDeps.cmake): the executable needs only libc
# and libm at start. tests/cli/test_startup.cpp checks.
tres_link_static_runtime(tres)
