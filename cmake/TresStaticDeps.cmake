# How tres links its libraries, for a fast start (issue 18 item 1; docs/performance.md, "Whole
# commands"). Each shared library a process links costs it time before main: mapping, symbol
# lookups and relocations, and the first call of each of its functions through the PLT. Linked
# against libyaml-cpp, libfmt, libpng, libz, libxxhash, libstdc++ and libgcc_s, `tres --version`
# spent about 2.5 ms of its 6.5 ms there, and `tres run` 3 ms.
#
# With TRES_STATIC_DEPS (the default) the build takes the static archives Debian's -dev packages
# ship (libyaml-cpp.a, libpng16.a, libz.a, libxxhash.a), fmt's compiled part from its headers
# (tres::fmt, common/src/fmt_compiled.cpp: Debian has no libfmt.a), and the tres executable
# links libstdc++ and libgcc statically, so that it needs only libc and libm at start. The
# libraries it opens on demand (OSMesa and LLVM, assimp, FreeType) bring their own shared
# libstdc++; the executable exports none of its C++ symbols to them (it links no shared C++
# library), and nothing of C++ crosses between them: assimp is called with C strings, the
# others are C libraries. The installed package (cmake/TresInstall.cmake) still names the
# dependencies, not this machine's archives: a program built on it finds them as usual.
#
# Off, everything is linked as shared libraries, as before. The sanitizer builds leave libstdc++
# shared whatever the option (AddressSanitizer intercepts its allocation and exception calls).
option(TRES_STATIC_DEPS "Link yaml-cpp, libpng, zlib and xxHash statically, and libstdc++ into the tres executable" ON)

# tres_link_static_archive(VAR TARGET ARCHIVE_NAME): VAR is what to link for TARGET: in this
# build the archive (an imported static library with TARGET's include directories), in the
# installed package TARGET itself. TARGET alone when the option is off or there is no archive.
function(tres_link_static_archive var target archive_name)
  set(${var} ${target} PARENT_SCOPE)
  if(NOT TRES_STATIC_DEPS)
    return()
  endif()
  string(MAKE_C_IDENTIFIER "tres_archive_${archive_name}" cache_var)
  find_library(${cache_var} NAMES ${archive_name})
  if(NOT ${cache_var})
    message(STATUS "tres: no ${archive_name}; ${target} is linked as a shared library")
    return()
  endif()
  set(imported "${cache_var}_imported")
  if(NOT TARGET ${imported})
    add_library(${imported} STATIC IMPORTED GLOBAL)
    set_target_properties(${imported} PROPERTIES
      IMPORTED_LOCATION "${${cache_var}}"
      INTERFACE_INCLUDE_DIRECTORIES "$<TARGET_PROPERTY:${target},INTERFACE_INCLUDE_DIRECTORIES>")
  endif()
  set(${var} "$<BUILD_INTERFACE:${imported}>;$<INSTALL_INTERFACE:${target}>" PARENT_SCOPE)
endfunction()

# yaml-cpp: a CMake package whose target is the shared library.
tres_link_static_archive(TRES_LINK_YAML_CPP yaml-cpp libyaml-cpp.a)
# libpng and zlib: CMake's FindPNG and FindZLIB (image/CMakeLists.txt) take a static archive
# when told to; FindPNG then adds libm itself.
if(TRES_STATIC_DEPS)
  set(ZLIB_USE_STATIC_LIBS ON)
  find_library(PNG_LIBRARY NAMES libpng16.a libpng.a)
endif()

# tres_link_static_runtime(TARGET): an executable with libstdc++ and libgcc linked in.
function(tres_link_static_runtime target)
  if(TRES_STATIC_DEPS AND NOT TRES_SANITIZE)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()
