# libFuzzer targets for the input readers, a project of its own so that it builds with clang and
# only the code it fuzzes (models, instances, validation; no solvers, no CBC). Run through
# scripts/fuzz; see docs/fuzzing.md.
cmake_minimum_required(VERSION 3.25)
project(uavcover_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)

get_filename_component(repository "${PROJECT_SOURCE_DIR}/.." ABSOLUTE)
# Any undefined behaviour aborts (a finding), it is not merely printed.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_library(uavcover_fuzzed STATIC
  ${repository}/models/distance_rule.cpp
  ${repository}/models/instance.cpp
  ${repository}/models/solution.cpp
  ${repository}/instances/text_input.cpp
  ${repository}/instances/tsplib_reader.cpp
  ${repository}/instances/chao_reader.cpp
  ${repository}/validation/validator.cpp
  ${repository}/validation/solution_file.cpp)
target_include_directories(uavcover_fuzzed PUBLIC ${repository})
target_link_libraries(uavcover_fuzzed PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(uavcover_fuzzed PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link -Wall -Wextra -Werror)

foreach(target tsplib chao solution_file)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE uavcover_fuzzed)
  target_link_options(fuzz_${target} PRIVATE ${sanitizers} -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
