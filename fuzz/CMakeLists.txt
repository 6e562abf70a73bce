# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# What the fuzz targets do with their bytes: a library of its own, which the test suite also links
# to run the kept corpus.
add_library(saccade_fuzz_inputs STATIC fuzz_inputs.cpp)
target_include_directories(saccade_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_fuzz_inputs PUBLIC saccade_core PRIVATE saccade_attention)
target_compile_options(saccade_fuzz_inputs PRIVATE -Wall -Wextra -Wpedantic)
if(NOT SACCADE_BUILD_FUZZ)
  return()
endif()

# libFuzzer targets (scripts/fuzz): clang only, with the whole build under
# -DSACCADE_SANITIZE=address,undefined; the coverage instrumentation goes to every target.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SACCADE_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target config task frame)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE saccade_fuzz_inputs)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
