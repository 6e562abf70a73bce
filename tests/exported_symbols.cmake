# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# libsaccade.so exports its public API and none of its internals: `nm -DC` shows saccade::Pipeline
# and saccade::attend, and no symbol of saccade::cpu::, saccade::vulkan:: or saccade::yaml::. Run
# by ctest as `cmake -P` with LIBRARY (the .so) and NM.
execute_process(COMMAND ${NM} -DC --defined-only "${LIBRARY}" OUTPUT_VARIABLE symbols RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} could not read ${LIBRARY}")
endif()
foreach(public "saccade::Pipeline::process" "saccade::attend" "saccade::load_config" "typeinfo for saccade::Error")
  string(FIND "${symbols}" "${public}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${LIBRARY} does not export ${public}")
  endif()
endforeach()
string(REGEX MATCHALL "[^\n]*saccade::(cpu|vulkan|yaml)::[^\n]*" internal "${symbols}")
if(internal)
  list(LENGTH internal count)
  list(SUBLIST internal 0 5 first)
  string(REPLACE ";" "\n" first "${first}")
  message(FATAL_ERROR "${LIBRARY} exports ${count} internal symbols, among them:\n${first}")
endif()
message(STATUS "${LIBRARY} exports the public API only")
