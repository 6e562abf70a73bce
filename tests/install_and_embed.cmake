# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The README's embedding examples (examples/embed: the maps, and the attention controller), built
# and run on a sample video against the project installed into a temporary prefix with
# find_package(saccade) and against the build folder itself; the maps' example also as a plain
# C++ program compiled with the flags of `pkg-config saccade` from the installed prefix. Run by
# ctest as `cmake -P`.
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

# The example's five lines, "frame N: look at [x, y], surprise peak P bit".
function(expect_frame_lines how)
  string(REGEX MATCHALL "frame [0-9]+: look at \\[[0-9.]+, [0-9.]+\\], surprise peak [0-9.e-]+ bit" lines "${output}")
  list(LENGTH lines count)
  if(NOT count EQUAL 5)
    message(FATAL_ERROR "expected 5 frame lines from the embedding example ${how}, got:\n${output}")
  endif()
  message(STATUS "embedding example ${how}:\n${output}")
endfunction()

# The controller's five lines, "frame N: STATE, look at [w x h from (x, y)]…", the first one BU_s
# (searching bottom-up: a task arrived with the controller).
set(cascade /usr/share/opencv4/haarcascades/haarcascade_fullbody.xml)
function(expect_controller_lines how)
  string(REGEX MATCHALL "frame [0-9]+: (BU_e|BU_s|TD_s|TD_o), look at \\[[0-9]+ x [0-9]+ from \\([0-9]+, [0-9]+\\)\\]" lines "${output}")
  list(LENGTH lines count)
  if(NOT count EQUAL 5 OR NOT output MATCHES "^frame 0: (BU_s|TD_s)")
    message(FATAL_ERROR "expected 5 frame lines from the controller example ${how}, got:\n${output}")
  endif()
  message(STATUS "controller example ${how}:\n${output}")
endfunction()

run(${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embed" -B "${build}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${build}")
run("${build}/embed" "${DATA_DIR}/vtest.avi")
expect_frame_lines("built against the installed package")
run("${build}/embed_controller" "${DATA_DIR}/vtest.avi" "${cascade}")
expect_controller_lines("built against the installed package")

run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embed" -B "${build}-tree" "-Dsaccade_DIR=${BINARY_DIR}" -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${build}-tree")
run("${build}-tree/embed" "${DATA_DIR}/vtest.avi")
expect_frame_lines("built against the build folder")
run("${build}-tree/embed_controller" "${DATA_DIR}/vtest.avi" "${cascade}")
expect_controller_lines("built against the build folder")

file(GLOB_RECURSE pc_file "${prefix}/*/saccade.pc")
if(NOT pc_file)
  message(FATAL_ERROR "no saccade.pc installed under ${prefix}")
endif()
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
run(pkg-config --modversion saccade)
string(STRIP "${output}" pc_version)
if(NOT pc_version STREQUAL VERSION)
  message(FATAL_ERROR "pkg-config saccade says version ${pc_version}, the project is ${VERSION}")
endif()
run(pkg-config --variable=libdir saccade)
string(STRIP "${output}" pc_libdir)
run(pkg-config --cflags --libs saccade)
separate_arguments(pc_flags UNIX_COMMAND "${output}")
# -Wl,-rpath: the library of the prefix, not one installed elsewhere on the machine.
run(${CXX} -std=c++20 "${SOURCE_DIR}/examples/embed/main.cpp" -o "${build}-pc" ${pc_flags} "-Wl,-rpath,${pc_libdir}")
run("${build}-pc" "${DATA_DIR}/vtest.avi")
expect_frame_lines("compiled with pkg-config")
