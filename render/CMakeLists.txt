# tres::render: headless OpenGL (OSMesa) renderer, text, plot engine, and the report's figures
# drawn from run directories (history.csv & co.; never the simulation's internals).
find_package(Freetype REQUIRED)
# OSMesa is not linked: src/gl_context_osmesa.cpp opens it with dlopen when the first GL context
# is made, so a command that draws nothing never loads it (nor LLVM behind it). Only its header
# and the library's SONAME are taken from here.
pkg_check_modules(OSMESA REQUIRED osmesa)
find_library(TRES_OSMESA_LIBRARY_FILE NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} ${OSMESA_LIBDIR})
tres_soname_of(tres_osmesa_soname "${TRES_OSMESA_LIBRARY_FILE}" "libOSMesa.so.8")
message(STATUS "OSMesa is opened at run time as ${tres_osmesa_soname}")
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tres_render ${render_sources})
add_library(tres::render ALIAS tres_render)
target_include_directories(tres_render PUBLIC include)
target_include_directories(tres_render PRIVATE ${OSMESA_INCLUDE_DIRS})
set_source_files_properties(src/gl_context_osmesa.cpp PROPERTIES
  COMPILE_DEFINITIONS "TRES_OSMESA_SONAME=\"${tres_osmesa_soname}\"")
target_link_libraries(tres_render
  PUBLIC tres::common tres::model tres::image tres::assets
  PRIVATE Freetype::Freetype nlohmann_json::nlohmann_json ${TRES_LINK_YAML_CPP} tres::fmt tres_warnings)
