# How tres links its libraries, for a fast start (issue 18 item 1; docs/performance.md, "Whole
# commands"). Each shared library a process links costs it time before main: mapping, symbol
# lookups and relocations, and the first call of each of its functions through the PLT. Linked
# against libyaml-cpp, libfmt, libpng, libz, libxxhash, libstdc++ and libgcc_s, `tres --version`
# spent about 2.5 ms of its 6.5 ms there, and `tres run` 3 ms.
#
# Always: fmt's compiled part is built from its headers (tres::fmt, common/src/fmt_compiled.cpp;
# Debian has no libfmt.a), so nothing links libfmt.so.
#
# With TRES_STATIC_DEPS (the default) the build also takes the static archives Debian's -dev
# packages ship (libyaml-cpp.a, libpng16.a, libz.a, libxxhash.a), and the tres executable links
# libstdc++ and libgcc statically, so that it needs only libc and libm at start. The libraries it
# opens on demand (OSMesa and LLVM, assimp, FreeType) bring their own shared libstdc++; the
# executables export no symbol of the archives (--exclude-libs), so none of those binds to ours.
# What crosses between the two C++ runtimes: assimp is called with C strings and returns C
# structs; an exception thrown inside assimp (std::bad_alloc) would unwind through tres's frames
# with the other runtime's unwinder, which works because both are this system's GCC 12 runtime.
# The installed package (cmake/TresInstall.cmake) still names the dependencies, not this
# machine's archives: a program built on it finds them as usual.
#
# Off, the four libraries and libstdc++ are linked shared, as before. The sanitizer builds leave
# libstdc++ shared and export symbols as usual whatever the option (AddressSanitizer's runtime is
# an archive whose interceptors must be exported, and it intercepts libstdc++'s calls).
#
# The archives are found into variables of their own (TRES_ARCHIVE_*), and FindPNG and FindZLIB
# are handed them as plain variables, so switching the option in an existing build folder links
# what it says: nothing cached by one setting decides for the other.
option(TRES_STATIC_DEPS "Link yaml-cpp, libpng, zlib and xxHash statically, and libstdc++ into the tres executable" ON)

# tres_find_archive(VAR FILE_NAME): VAR is the static archive's path when TRES_STATIC_DEPS is on
# and the archive is there, else empty.
function(tres_find_archive var file_name)
  set(${var} "" PARENT_SCOPE)
  if(NOT TRES_STATIC_DEPS)
    return()
  endif()
  string(MAKE_C_IDENTIFIER "${file_name}" id)
  string(TOUPPER "TRES_ARCHIVE_${id}" cache_var)
  find_library(${cache_var} NAMES ${file_name})
  if(${cache_var})
    set(${var} "${${cache_var}}" PARENT_SCOPE)
  else()
    message(STATUS "tres: no ${file_name}; its library is linked shared")
  endif()
endfunction()

# yaml-cpp: a CMake package whose target is the shared library. TRES_LINK_YAML_CPP is what to
# link: in this build the archive (an imported static library with the package's include
# directories), in the installed package yaml-cpp itself.
tres_find_archive(tres_yaml_cpp_archive libyaml-cpp.a)
set(TRES_LINK_YAML_CPP yaml-cpp)
if(tres_yaml_cpp_archive)
  add_library(tres_yaml_cpp_archive STATIC IMPORTED GLOBAL)
  set_target_properties(tres_yaml_cpp_archive PROPERTIES
    IMPORTED_LOCATION "${tres_yaml_cpp_archive}"
    INTERFACE_INCLUDE_DIRECTORIES "$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>")
  set(TRES_LINK_YAML_CPP "$<BUILD_INTERFACE:tres_yaml_cpp_archive>;$<INSTALL_INTERFACE:yaml-cpp>")
endif()

# libpng and zlib: FindPNG and FindZLIB (image/CMakeLists.txt) take a library named before them
# and search for none; a per-configuration path an earlier configure cached would take
# precedence, so those go (a shared configure finds them again).
tres_find_archive(tres_png_archive libpng16.a)
tres_find_archive(tres_zlib_archive libz.a)
if(tres_png_archive AND tres_zlib_archive)
  foreach(cached IN ITEMS PNG_LIBRARY PNG_LIBRARY_RELEASE PNG_LIBRARY_DEBUG ZLIB_LIBRARY ZLIB_LIBRARY_RELEASE
                          ZLIB_LIBRARY_DEBUG)
    unset(${cached} CACHE)
  endforeach()
  set(PNG_LIBRARY "${tres_png_archive}")  # FindPNG then adds libm itself
  set(ZLIB_LIBRARY "${tres_zlib_archive}")
endif()

# xxHash (common/CMakeLists.txt): the archive, else the shared library.
tres_find_archive(tres_xxhash_archive libxxhash.a)

# The static runtime and the archives' symbols kept inside (see above).
function(tres_link_static_runtime target)
  if(TRES_STATIC_DEPS AND NOT TRES_SANITIZE)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()
if(TRES_STATIC_DEPS AND NOT TRES_SANITIZE AND NOT TRES_FUZZ)
  add_link_options(-Wl,--exclude-libs,ALL)
endif()
