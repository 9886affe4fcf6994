cmake_minimum_required(VERSION 3.25)
project(uavcover VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVCOVER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(UAVCOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UAVCOVER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(UAVCOVER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(UavcoverTargets)

# All dependencies come from Debian 12 packages; none is fetched or vendored.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(nanoflann 1.4 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's CBC ships pkg-config files only, no CMake package.
pkg_check_modules(COIN REQUIRED IMPORTED_TARGET cbc osi-clp cgl coinutils)

# Dependency direction: models <- instances, validation, solvers <- reports <- experiments <- cli.
add_subdirectory(models)
add_subdirectory(instances)
add_subdirectory(validation)
add_subdirectory(solvers)
add_subdirectory(reports)
add_subdirectory(experiments)
add_subdirectory(cli)

if(UAVCOVER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(UAVCOVER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
