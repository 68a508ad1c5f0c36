# SiloCSD: a LAMMPS plugin for obstacles in granular silo flow, and the analysis that turns its
# output into the dimensionless number C_SD (Katsuragi, Anki Reddy and Endo).
cmake_minimum_required(VERSION 3.16)
project(SiloCSD VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SiloWarnings)

option(SILO_BUILD_PLUGIN "Build the LAMMPS styles (siloplugin.so and lmp_silo)" ON)
option(SILO_BUILD_ANALYSIS "Build the analysis library and the csd CLI" ON)
option(SILO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BUILD_TESTING "Build the tests" ON)
option(SILO_BUILD_BENCHMARKS "Build the benchmarks (not part of the test suite)" ON)
option(SILO_FUZZ "Build the readers' libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

if(SILO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SILO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR BUILD_TESTING OR SILO_BUILD_PLUGIN)
    message(FATAL_ERROR "SILO_FUZZ needs clang++, BUILD_TESTING=OFF and SILO_BUILD_PLUGIN=OFF "
                        "(scripts/fuzz.sh configures it).")
  endif()
  # Every library coverage-instrumented for libFuzzer; any sanitizer report ends the run.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

if(SILO_BUILD_PLUGIN OR SILO_BUILD_ANALYSIS)
  add_subdirectory(core) # shared by both; the plugin links nothing else of ours
endif()
if(SILO_BUILD_ANALYSIS)
  add_subdirectory(analysis)
endif()
if(SILO_BUILD_PLUGIN)
  include(SiloLAMMPS)    # imported LAMMPS and MPI targets, visible to every directory
  add_subdirectory(lammps-plugin)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
elseif(SILO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SILO_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
