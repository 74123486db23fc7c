cmake_minimum_required(VERSION 3.25)
project(phong3ds VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION ".3ds Phong materials: reader, exact 3ds Max Phong model, glTF converter, ray-traced previews")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(P3DS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(P3DS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(P3DS_TESTS "Build the tests" ON)
option(P3DS_BENCH "Build the benchmarks" ON)
option(P3DS_REQUIRE_CORPUS "A skipped test fails: CI needs the corpus, the glTF validator, three.js and Chromium" OFF)
option(P3DS_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(P3DS_ASSERTS "Keep assert() on in Release and RelWithDebInfo (CI's sanitizer and fuzz builds)" OFF)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Dependencies.cmake)

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/p3ds/version.h @ONLY)

# Modules, in the order data flows through them (see docs/ARCHITECTURE.md). Every one is
# required: a missing folder is a configuration error, never a module silently left out.
foreach(dir
    src/core src/reader src/writer3ds src/model src/import src/schema src/scene src/image
    src/tracer src/gltf src/pbrfit src/viewer src/figures src/bench src/cli converters/3ds2gltf samples)
  add_subdirectory(${dir})
endforeach()

if(P3DS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
