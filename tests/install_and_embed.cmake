# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# Installs the built project into a temporary prefix, builds examples/embed against it with
# find_package(saccade) and runs it on a sample video. Run by ctest as `cmake -P`.
set(prefix "${BINARY_DIR}/embed-test/prefix")
set(build "${BINARY_DIR}/embed-test/build")
file(REMOVE_RECURSE "${BINARY_DIR}/embed-test")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embed" -B "${build}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${build}")
run("${build}/embed" "${DATA_DIR}/vtest.avi")
string(REGEX MATCHALL "frame [0-9]+: look at \\[[0-9.]+, [0-9.]+\\], surprise peak [0-9.e-]+ bit" lines "${output}")
list(LENGTH lines count)
if(NOT count EQUAL 5)
  message(FATAL_ERROR "expected 5 frame lines from the embedding example, got:\n${output}")
endif()
message(STATUS "embedding example built against the installed package:\n${output}")
