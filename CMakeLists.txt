cmake_minimum_required(VERSION 3.25)
project(seiche VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "SPH-FEM fluid-structure interaction for civil structures in contact with water")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEICHE_WERROR "Treat warnings as errors (CI)" OFF)
option(SEICHE_BUILD_TESTS "Build the test suite" ON)
option(SEICHE_BUILD_BENCH "Build the benchmarks" ON)
option(SEICHE_NATIVE "Optimise for the build machine (-march=native)" OFF)
# The libFuzzer targets (tests/fuzz) instead of the test suite: clang only, see the `fuzz` preset.
option(SEICHE_BUILD_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
if(SEICHE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEICHE_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  if(SEICHE_BUILD_TESTS)
    message(FATAL_ERROR "SEICHE_BUILD_FUZZ builds tests/fuzz on its own: set SEICHE_BUILD_TESTS=OFF")
  endif()
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(SEICHE_BUILD_FUZZ)
  # toml++ in its header-only mode, so that its parser is compiled here with the fuzzer's coverage
  # instrumentation and the sanitizers (Debian's libtomlplusplus.so has neither).
  find_path(SEICHE_TOMLPP_INCLUDE toml++/toml.h REQUIRED)
  add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
  target_include_directories(tomlplusplus::tomlplusplus INTERFACE ${SEICHE_TOMLPP_INCLUDE})
  target_compile_definitions(tomlplusplus::tomlplusplus INTERFACE TOML_HEADER_ONLY=1)
  # Its internal assertions off, as in Debian's build of it (see the header).
  target_compile_options(tomlplusplus::tomlplusplus INTERFACE
                         "SHELL:-include ${PROJECT_SOURCE_DIR}/tests/fuzz/toml_assert_off.hpp")
else()
  find_package(tomlplusplus REQUIRED)
endif()
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Warnings for every seiche target (docs/architecture.md: -Wall -Wextra -Wpedantic, -Werror in CI).
add_library(seiche_warnings INTERFACE)
# Designated initialisers with member defaults are idiomatic C++20: no missing-initializer noise.
target_compile_options(seiche_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers
                       $<$<BOOL:${SEICHE_WERROR}>:-Werror>)
if(SEICHE_NATIVE)
  target_compile_options(seiche_warnings INTERFACE -march=native)
endif()


add_subdirectory(src)

if(SEICHE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEICHE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SEICHE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
