# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
find_package(GTest REQUIRED)
find_package(hwy REQUIRED)  # CpuSimd picks each SIMD target in turn
include(GoogleTest)

# Every tests/test_*.cpp is one suite file of the one test binary.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(saccade_tests ${test_sources})
target_include_directories(saccade_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_tests PRIVATE saccade_core saccade_attention saccade_sim saccade_run saccade_pass_runner hwy::hwy GTest::gtest GTest::gtest_main opencv_imgcodecs opencv_videoio)
target_compile_definitions(saccade_tests PRIVATE
  SACCADE_DATA_DIR="${SACCADE_DATA_DIR}"
  SACCADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SACCADE_PROGRAM="$<TARGET_FILE:saccade_cli>")
# The sanitizer run (scripts/sanitize) leaves out the suites that run the program: not built there.
if(NOT SACCADE_SANITIZE)
  add_dependencies(saccade_tests saccade_cli)
endif()
# Every Vulkan test runs under the validation layer (tests/vulkan_test_support.hpp counts its messages).
# (A second variable through ENVIRONMENT_MODIFICATION: gtest_discover_tests splits a list.)
gtest_discover_tests(saccade_tests DISCOVERY_TIMEOUT 60 PROPERTIES
  ENVIRONMENT "XDG_CACHE_HOME=${PROJECT_BINARY_DIR}/cache"
  ENVIRONMENT_MODIFICATION "SACCADE_VK_VALIDATION=set:1")

# The README's embedding example, built against the installed package in a temporary prefix, against
# the build folder, and through pkg-config.
add_test(NAME InstallAndEmbed COMMAND ${CMAKE_COMMAND}
  -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DDATA_DIR=${SACCADE_DATA_DIR}
  -DCXX=${CMAKE_CXX_COMPILER} -DVERSION=${PROJECT_VERSION}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_embed.cmake)

# Hidden visibility: the shared library exports what include/saccade/ declares, nothing of src/.
add_test(NAME LibraryExportsOnlyItsApi COMMAND ${CMAKE_COMMAND}
  -DLIBRARY=$<TARGET_FILE:saccade> -DNM=${CMAKE_NM}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.cmake)

# -DSACCADE_BUILD_PROGRAM=OFF needs none of the program's packages.
add_test(NAME LibraryOnlyBuild COMMAND ${CMAKE_COMMAND}
  -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/library_only_build.cmake)

# The soak (tests/soak/): the short one is a suite of saccade_tests, the long one is
# scripts/soak's saccade_soak.
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
add_library(saccade_soak_run STATIC soak/soak.cpp)
target_include_directories(saccade_soak_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(saccade_soak_run PUBLIC saccade_core saccade_sim PRIVATE opencv_videoio spdlog::spdlog)
add_executable(saccade_soak soak/main.cpp)
target_link_libraries(saccade_soak PRIVATE saccade_soak_run CLI11::CLI11)
target_link_libraries(saccade_tests PRIVATE saccade_soak_run saccade_fuzz_inputs)

# saccade.pc for relative and absolute install directories.
add_test(NAME PkgConfigPaths COMMAND ${CMAKE_COMMAND}
  -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config_paths.cmake)
