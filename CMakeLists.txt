cmake_minimum_required(VERSION 3.25)
project(repose VERSION 0.1.0 DESCRIPTION "Rotating-drum DEM, AoR model and service" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Target instruction set. x86-64-v3 (AVX2, FMA, BMI2: every Intel server since Haswell 2013
# and every AMD EPYC) lets the compiler vectorise the DEM loops; set REPOSE_ARCH=x86-64-v2 for
# older hosts or "native" for a build that only runs where it was built.
set(REPOSE_ARCH "x86-64-v3" CACHE STRING "Value passed to -march")
option(REPOSE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REPOSE_TSAN "Build with ThreadSanitizer (the tsan preset; not with REPOSE_SANITIZE)" OFF)
option(REPOSE_BUILD_BENCH "Build the Google Benchmark targets in bench/" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# __FILE__ relative to the source tree (GoogleTest's failure lines name tests/...): no object then
# depends on the folder the tree was cloned into, so ccache shares its entries between clones.
add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
if(REPOSE_ARCH)
  add_compile_options(-march=${REPOSE_ARCH} -mtune=generic)
endif()
# -O3 for the DEM loops; no -ffast-math: NaN detection and IEEE infinity ("no-slip" walls) matter.
# -fno-math-errno only drops the errno write of sqrt, so sqrt compiles to one instruction.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -fno-math-errno -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -fno-math-errno -g -DNDEBUG")
# An AVX-512 build of the contact batches and of the pair walk, chosen at run time where the CPU
# has it (engine/contact/batch.cpp, engine/pair_walk.cpp). Only in optimised builds, where the
# contact laws are inlined into it; a test checks that its objects export nothing else.
set(REPOSE_AVX512_KERNEL OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT REPOSE_SANITIZE AND NOT REPOSE_TSAN
   AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  set(REPOSE_AVX512_KERNEL ON)
endif()
# The sanitizer builds compile at -O1: -O0 builds a third faster, but Eigen unoptimised makes the
# diagnosis tests minutes each under ASan, and the DEM loops crawl. The targets that hold neither
# (the store, the use cases, the HTTP mapping, the server and their tests) opt down to -O0 with
# repose_sanitized_at_O0(), where a third of the sanitizer builds' compile time was.
if(REPOSE_SANITIZE)
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  # -no-pie: a position-independent test program spent half of its 0.21 s start-up applying
  # relocations to its 44 MB of instrumented data, and CTest starts one per test (0.13 s without).
  add_link_options(-fsanitize=address,undefined -no-pie)
endif()
if(REPOSE_TSAN)
  if(REPOSE_SANITIZE)
    message(FATAL_ERROR "REPOSE_TSAN and REPOSE_SANITIZE cannot be combined")
  endif()
  # -Wno-tsan (GCC's warning): Boost.Asio's std::atomic_thread_fence is not modelled by TSan;
  # that can only add false reports, and the tests run clean without them.
  add_compile_options(-O1 -fsanitize=thread -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-tsan>)
  add_link_options(-fsanitize=thread)
endif()

# repose_sanitized_at_O0(TARGET): in the sanitizer builds, compile TARGET at -O0 (see above).
function(repose_sanitized_at_O0 target)
  if(REPOSE_SANITIZE OR REPOSE_TSAN)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/precompiled_headers.cmake)
include(cmake/compiler_cache.cmake)

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/repose/version.hpp @ONLY)
add_library(repose_version INTERFACE)
target_include_directories(repose_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

add_subdirectory(names)
add_subdirectory(quantities)
add_subdirectory(text)
add_subdirectory(engine)
add_subdirectory(model)
add_subdirectory(storage)
add_subdirectory(spec)
add_subdirectory(service)
add_subdirectory(api)
add_subdirectory(server)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(REPOSE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
option(REPOSE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(REPOSE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
