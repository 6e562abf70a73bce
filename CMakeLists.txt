# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.22)
project(saccade VERSION 0.1.0 DESCRIPTION "Visual attention for robots: Itti–Koch saliency and local surprise" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# OFF: the library alone, with only what it needs (OpenCV core and imgproc, yaml-cpp, the Vulkan
# headers, glm, Highway, glslang): no host library, program, tests, benchmarks or fuzz targets.
option(SACCADE_BUILD_PROGRAM "Build the host library and the saccade program, and with them the tests and benchmarks" ON)
option(SACCADE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SACCADE_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(SACCADE_BUILD_PYTHON "Build the Python package (python/; pybind11 and numpy for SACCADE_PYTHON)" ON)
# scripts/sanitize builds every target with -DSACCADE_SANITIZE=address,undefined: any report
# stops the program (no recovery), so that a test with one fails.
set(SACCADE_SANITIZE "" CACHE STRING "Sanitizers for every target (-fsanitize=LIST), e.g. address,undefined; empty: none")
if(SACCADE_SANITIZE)
  add_compile_options(-fsanitize=${SACCADE_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SACCADE_SANITIZE})
endif()
# scripts/fuzz: libFuzzer targets (clang), every target instrumented for coverage.
option(SACCADE_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(SACCADE_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
set(SACCADE_DATA_DIR "${PROJECT_SOURCE_DIR}/.cache/data" CACHE PATH "Sample data fetched by scripts/setup")

include(GNUInstallDirs)

if(SACCADE_BUILD_FUZZ AND NOT SACCADE_BUILD_PROGRAM)
  message(FATAL_ERROR "SACCADE_BUILD_FUZZ needs SACCADE_BUILD_PROGRAM (the task-file target fuzzes the host's reader)")
endif()
set(opencv_components core imgproc objdetect calib3d aruco)  # the library's and the controller's
if(SACCADE_BUILD_PROGRAM)
  list(APPEND opencv_components imgcodecs videoio saliency)
endif()
find_package(OpenCV REQUIRED COMPONENTS ${opencv_components})
find_package(yaml-cpp REQUIRED)

add_subdirectory(src)
# The warnings of everything in host/. Designated initializers that leave members at their
# defaults are the point of the plain structs: GCC 12 would warn about each.
set(saccade_host_warnings -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
add_subdirectory(host/attention)
if(SACCADE_BUILD_PROGRAM)
  add_subdirectory(host)
  if(SACCADE_BUILD_TESTS OR SACCADE_BUILD_FUZZ)
    add_subdirectory(fuzz)  # the fuzz inputs, which the tests run too; the targets only with SACCADE_BUILD_FUZZ
  endif()
  if(SACCADE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  add_subdirectory(bench)  # `saccade bench`'s measurements always; the Google Benchmark programs with SACCADE_BUILD_BENCH
  if(SACCADE_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
endif()

# find_package(saccade) after `cmake --install`, and from this build folder as it is
# (-Dsaccade_DIR=BUILD or CMAKE_PREFIX_PATH=BUILD): the targets saccade::saccade (the maps) and
# saccade::attention (the controller). pkg-config saccade (the maps) after `cmake --install`.
include(CMakePackageConfigHelpers)
install(EXPORT saccadeTargets NAMESPACE saccade:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/saccade)
export(EXPORT saccadeTargets NAMESPACE saccade:: FILE ${PROJECT_BINARY_DIR}/saccadeTargets.cmake)
include(cmake/saccade_pc.cmake)
saccade_pc_paths("${CMAKE_INSTALL_PREFIX}" "${CMAKE_INSTALL_LIBDIR}" "${CMAKE_INSTALL_INCLUDEDIR}")
configure_file(cmake/saccade.pc.in ${PROJECT_BINARY_DIR}/saccade.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/saccade.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
configure_package_config_file(cmake/saccadeConfig.cmake.in ${PROJECT_BINARY_DIR}/saccadeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/saccade)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/saccadeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/saccadeConfig.cmake ${PROJECT_BINARY_DIR}/saccadeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/saccade)
install(DIRECTORY include/saccade DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
