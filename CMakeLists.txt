cmake_minimum_required(VERSION 3.25)
project(hairsketch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAIRSKETCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HAIRSKETCH_TESTS "Build the test suites" ON)
option(HAIRSKETCH_FUZZ "Also build the libFuzzer targets of tests/fuzz (needs clang; docs/reliability.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Shaders)
include(Modules)

find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

if(HAIRSKETCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HAIRSKETCH_FUZZ)
  # Every library is instrumented for coverage and checked by ASan and UBSan; only the fuzz
  # programs link libFuzzer's main (tests/fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HAIRSKETCH_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ (scripts/fuzz.sh does)")
  endif()
  if(NOT HAIRSKETCH_TESTS)
    message(FATAL_ERROR "HAIRSKETCH_FUZZ needs HAIRSKETCH_TESTS: the fuzz targets live in tests/fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependency order: app -> {compute, reference} -> engine; shaders are embedded into compute/gpu and
# app/render. Each folder is a target (cmake/Modules.cmake); docs/architecture.md has the rules.
add_subdirectory(engine)
add_subdirectory(shaders)
add_subdirectory(compute)
add_subdirectory(reference)
add_subdirectory(app)

if(HAIRSKETCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
