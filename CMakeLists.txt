cmake_minimum_required(VERSION 3.20)
project(ribkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RIBKIT_WERROR "Treat warnings as errors (on in CI)" OFF)
option(RIBKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIBKIT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(RIBKIT_BENCH "Build the Google Benchmark programs in bench/" ON)
# render allocates and frees per-grid arrays ~1.6 million times on the big teapot benchmark;
# jemalloc does that with ~5 % less CPU than glibc's malloc (bench/RESULTS.md). Not with the
# sanitizers, whose own allocator must serve every call.
if(RIBKIT_SANITIZE OR RIBKIT_FUZZ)
  set(ribkit_jemalloc_default OFF)
else()
  set(ribkit_jemalloc_default ON)
endif()
option(RIBKIT_JEMALLOC "Link render with jemalloc (libjemalloc-dev)" ${ribkit_jemalloc_default})

set(RIBKIT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wimplicit-fallthrough)
if(RIBKIT_WERROR)
  list(APPEND RIBKIT_WARNINGS -Werror)
endif()
if(RIBKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Instruction set (README, "Build"): RIBKIT_ARCH is passed as -march=RIBKIT_ARCH; "" is the
# portable baseline (SSE2 on x86-64). The default is x86-64-v3 (AVX2, FMA, BMI2) when the
# compiler takes it and the building machine runs it. -ffp-contract=off forbids fusing a·b + c
# into one FMA, so every choice gives bit-identical images.
include(CheckCXXCompilerFlag)
if(NOT DEFINED RIBKIT_ARCH)
  set(ribkit_arch_default "")
  check_cxx_compiler_flag(-march=x86-64-v3 RIBKIT_COMPILER_HAS_X86_64_V3)
  if(RIBKIT_COMPILER_HAS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
    include(CheckCXXSourceRuns)
    check_cxx_source_runs([[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                       __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt")
                   ? 0
                   : 1;
      }]] RIBKIT_CPU_RUNS_X86_64_V3)
    if(RIBKIT_CPU_RUNS_X86_64_V3)
      set(ribkit_arch_default x86-64-v3)
    endif()
  endif()
  set(RIBKIT_ARCH "${ribkit_arch_default}" CACHE STRING
      "-march value (x86-64-v3, native, ...); empty for the portable baseline")
endif()
if(NOT RIBKIT_ARCH STREQUAL "")
  string(APPEND CMAKE_CXX_FLAGS " -march=${RIBKIT_ARCH}")
endif()
check_cxx_compiler_flag(-ffp-contract=off RIBKIT_COMPILER_HAS_FP_CONTRACT)
if(RIBKIT_COMPILER_HAS_FP_CONTRACT)
  string(APPEND CMAKE_CXX_FLAGS " -ffp-contract=off")
endif()
message(STATUS "ribkit: RIBKIT_ARCH=\"${RIBKIT_ARCH}\", CMAKE_CXX_FLAGS=\"${CMAKE_CXX_FLAGS}\"")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(ribkit)

find_package(ZLIB REQUIRED)
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4 even without OpenCV installed, so
# OpenImageIO comes through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
if(RIBKIT_JEMALLOC)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
endif()
find_package(Imath CONFIG REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)

add_subdirectory(libcommon)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RIBKIT_BENCH AND NOT RIBKIT_SANITIZE)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
if(RIBKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
