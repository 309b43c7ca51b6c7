# Precompiled headers for the third-party headers that most translation units include and that
# cost seconds each to parse (nlohmann/json, GoogleTest, Eigen, CLI11): each target parses them
# once instead of once per file or unity batch. REPOSE_PCH=OFF with CMAKE_UNITY_BUILD=OFF builds
# every file on its own, which checks that each file includes what it uses.
# Off by default under clang (the asan and tsan presets): there they save nothing (the ASan
# unit_tests target took 106 s with them and 108 s without, cold at -j2), and they cost the
# compiler cache its hits: clang's precompile and its users carry the header's absolute path
# behind -Xclang, which ccache does not rewrite relative to CCACHE_BASEDIR, and each .pch holds a
# timestamp, so even a rebuild in the same folder missed 17 of 22 compiles (docs/build.md).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(repose_pch_default OFF)
else()
  set(repose_pch_default ON)
endif()
option(REPOSE_PCH "Precompile the heavy third-party headers of each target" ${repose_pch_default})

# repose_precompile(TARGET HEADER...): precompile these <headers> for TARGET's own files.
function(repose_precompile target)
  if(REPOSE_PCH)
    list(TRANSFORM ARGN PREPEND "<")
    list(TRANSFORM ARGN APPEND ">")
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# repose_precompile_reuse(TARGET FROM): TARGET's files use FROM's precompiled header instead of
# compiling their own: for targets with the same headers and the same flags (optimisation level,
# -fopenmp, defines), where GCC accepts the other target's .gch (-Winvalid-pch says when it does
# not). TARGET then builds after FROM, which it depends on anyway.
function(repose_precompile_reuse target from)
  if(REPOSE_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
