# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# saccade.pc's paths for relative install directories (relocatable: found from where the file
# lies) and for absolute ones (a distribution's multiarch libdir), read back with pkg-config from
# where each would be installed. Run by ctest as `cmake -P`.
include("${SOURCE_DIR}/cmake/saccade_pc.cmake")
set(root "${BINARY_DIR}/pkg-config-paths")
file(REMOVE_RECURSE "${root}")
set(PROJECT_DESCRIPTION "test")
set(PROJECT_VERSION "0")

# Installs saccade.pc for a prefix and install directories into a copy of the prefix under
# ${root} (where pkg-config finds it), and checks what pkg-config gives for libdir and includedir.
function(expect case install_prefix libdir includedir expected_libdir expected_includedir)
  saccade_pc_paths("${install_prefix}" "${libdir}" "${includedir}")
  if(IS_ABSOLUTE "${libdir}")
    set(pc_dir "${root}/${case}${libdir}/pkgconfig")
  else()
    set(pc_dir "${root}/${case}${install_prefix}/${libdir}/pkgconfig")
  endif()
  configure_file("${SOURCE_DIR}/cmake/saccade.pc.in" "${pc_dir}/saccade.pc" @ONLY)
  foreach(variable libdir includedir)
    execute_process(COMMAND pkg-config --variable=${variable} "${pc_dir}/saccade.pc"
      RESULT_VARIABLE status OUTPUT_VARIABLE value OUTPUT_STRIP_TRAILING_WHITESPACE)
    file(REAL_PATH "${value}" value)
    set(expected "${expected_${variable}}")
    if(NOT status EQUAL 0 OR NOT value STREQUAL expected)
      message(FATAL_ERROR "${case}: pkg-config ${variable} is '${value}', expected '${expected}'")
    endif()
  endforeach()
endfunction()

expect(relative /opt/saccade lib include "${root}/relative/opt/saccade/lib" "${root}/relative/opt/saccade/include")
expect(multiarch /usr lib/x86_64-linux-gnu include
  "${root}/multiarch/usr/lib/x86_64-linux-gnu" "${root}/multiarch/usr/include")
expect(absolute /usr /usr/lib/x86_64-linux-gnu include /usr/lib/x86_64-linux-gnu /usr/include)
expect(absolute_include /usr/local /opt/lib /opt/include /opt/lib /opt/include)
file(REMOVE_RECURSE "${root}")
message(STATUS "saccade.pc's paths hold for relative and absolute install directories")
