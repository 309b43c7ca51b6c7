# Compiles through ccache when it is installed (deploy/setup.sh installs it), so that a rebuild, or
# a fresh clone built on a machine that built the same sources before, takes its objects from the
# cache. The cache lives where ccache keeps it by default (~/.cache/ccache), outside the work tree.
# Paths under the source tree are hashed relative to it (CCACHE_BASEDIR) and the build folder is
# not hashed (CCACHE_NOHASHDIR), so two clones in different folders share their entries; the
# sloppiness is what ccache needs to cache precompiled headers. Not depend mode (CCACHE_DEPEND): it
# spares a miss the second preprocessor run (a miss costs the bare compile + 3.5 % instead of
# + 8 %), but it hashes the precompiled header itself, whose bytes differ from clone to clone, so
# a second clone then missed 53 of 96 compilations (docs/build.md). REPOSE_CCACHE=OFF compiles
# without it (a cold build's per-file times, for instance).
option(REPOSE_CCACHE "Compile through ccache when it is installed" ON)
if(REPOSE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(REPOSE_CCACHE_PROGRAM ccache)
  if(REPOSE_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${REPOSE_CCACHE_PROGRAM})
    message(STATUS "Compiling through ccache: ${REPOSE_CCACHE_PROGRAM}")
  endif()
endif()
