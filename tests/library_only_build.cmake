# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# -DSACCADE_BUILD_PROGRAM=OFF configures the library and the controller alone: with the program's
# and the tests' packages made unfindable (CMAKE_DISABLE_FIND_PACKAGE_*), the configuration still
# succeeds, and its targets are saccade and saccade_attention, none of the program's. Run by ctest as `cmake -P`; it configures
# only (the library's sources are the ones the full build compiles).
set(build "${BINARY_DIR}/library-only")
file(REMOVE_RECURSE "${build}")
set(unfindable)
foreach(package CLI11 spdlog nlohmann_json GTest benchmark)
  list(APPEND unfindable "-DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON")
endforeach()
# Makefiles, whose `help` target lists the targets, whatever generator the outer build uses.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${build}" -G "Unix Makefiles" -DSACCADE_BUILD_PROGRAM=OFF ${unfindable}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the library-only configuration failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${build}" --target help OUTPUT_VARIABLE targets RESULT_VARIABLE status)
foreach(library_target saccade saccade_attention)
  if(NOT status EQUAL 0 OR NOT targets MATCHES "\\.\\.\\. ${library_target}\n")
    message(FATAL_ERROR "no ${library_target} target in the library-only build:\n${targets}")
  endif()
endforeach()
foreach(program_target saccade_cli saccade_sim saccade_run saccade_tests saccade_pass_runner saccade_bench_passes)
  if(targets MATCHES "\\.\\.\\. ${program_target}\n")
    message(FATAL_ERROR "the library-only build has the target ${program_target}")
  endif()
endforeach()
file(REMOVE_RECURSE "${build}")
message(STATUS "the library-only build configures with none of the program's packages")
