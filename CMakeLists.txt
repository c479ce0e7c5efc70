cmake_minimum_required(VERSION 3.20)
project(uavroute VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVROUTE_WERROR "Treat compiler warnings as errors" OFF)
option(UAVROUTE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(UAVROUTE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(UAVROUTE_FUZZ "Build the libFuzzer harnesses (clang; instruments every target)" OFF)
if(UAVROUTE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "UAVROUTE_FUZZ needs clang (libFuzzer)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every dependency comes from a Debian package through its CMake config.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(SQLiteCpp REQUIRED)
find_package(CGAL REQUIRED)
find_package(lemon REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# libpqxx (Debian libpqxx-dev, 6.4 on Debian 12) ships a pkg-config file only.
pkg_check_modules(libpqxx REQUIRED IMPORTED_TARGET libpqxx>=6.4)
# GeographicLib (Debian libgeographiclib-dev) ships a pkg-config file.
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)

# LEMON's Debian config sets variables only; wrap them in an imported target.
if(NOT TARGET lemon::lemon)
  add_library(lemon::lemon UNKNOWN IMPORTED)
  set_target_properties(lemon::lemon PROPERTIES
    IMPORTED_LOCATION "${LEMON_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LEMON_INCLUDE_DIRS}")
endif()

# Project-wide warning policy, applied target by target.
add_library(uavroute_warnings INTERFACE)
target_compile_options(uavroute_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string operator+ at -O3
# (GCC bug 105329, a false positive); it is not about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(uavroute_warnings INTERFACE -Wno-restrict)
endif()
if(UAVROUTE_WERROR)
  target_compile_options(uavroute_warnings INTERFACE -Werror)
endif()

# Layers the build enforces (docs/architecture.md). No library has the source
# root on its include path: uavroute_layer(TARGET DIR) gives TARGET a
# directory of the build tree that holds only a link named DIR to the source
# directory DIR, so TARGET and what links it see "DIR/x.hpp" and nothing of
# the layers it does not link. Tests, benchmarks and fuzzers link
# uavroute_source_root instead, which sees everything.
function(uavroute_layer target dir)
  string(REPLACE "/" "_" name "${dir}")
  set(root "${CMAKE_BINARY_DIR}/layers/${name}")
  if(NOT EXISTS "${root}/${dir}")
    get_filename_component(parent "${root}/${dir}" DIRECTORY)
    file(MAKE_DIRECTORY "${parent}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${dir}" "${root}/${dir}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
add_library(uavroute_source_root INTERFACE)
target_include_directories(uavroute_source_root INTERFACE ${PROJECT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(incremental)
add_subdirectory(server)
add_subdirectory(clients)

if(UAVROUTE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(UAVROUTE_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  enable_testing()
  include(Catch)
  add_subdirectory(tests)
endif()
