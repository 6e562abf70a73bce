# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The Python package `saccade` (python/saccade/) on pybind11 and numpy, for Debian's
# /usr/bin/python3 by default (SACCADE_PYTHON): its extension saccade/_saccade*.so is built into
# BUILD/python/saccade/ beside a copy of the package's Python files, so that
# PYTHONPATH=BUILD/python imports it; `cmake --install` puts it under SACCADE_PYTHON_INSTALL_DIR.
set(SACCADE_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python interpreter the package is built for")
set(Python_EXECUTABLE "${SACCADE_PYTHON}")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/saccade)
pybind11_add_module(saccade_python MODULE NO_EXTRAS module.cpp saliency_batch.cpp)
set_target_properties(saccade_python PROPERTIES OUTPUT_NAME _saccade LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# The controller's decisions as timeline.jsonl lines, selftest's report and the saliency command's
# run: saccade_run's, built position-independent for a module.
target_link_libraries(saccade_python PRIVATE saccade_core saccade_attention saccade_run)
target_compile_options(saccade_python PRIVATE -Wall -Wextra -Wpedantic)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/saccade/*.py ${CMAKE_CURRENT_SOURCE_DIR}/saccade/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/saccade/py.typed)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

# The interpreter's own site folder from lib/ on (Debian: lib/python3.11/dist-packages, which is on
# its sys.path under /usr/local, the default prefix).
execute_process(COMMAND ${SACCADE_PYTHON} -c "import sysconfig; p = sysconfig.get_path('platlib'); print(p[p.rindex('/lib/') + 1:])"
                OUTPUT_VARIABLE default_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SACCADE_PYTHON_INSTALL_DIR "${default_site}" CACHE PATH "Where `cmake --install` puts the package, relative to the prefix")
install(DIRECTORY ${package_dir} DESTINATION ${SACCADE_PYTHON_INSTALL_DIR} FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "_saccade*.so")

if(SACCADE_BUILD_TESTS)
  # The package's pytest suite (python/tests/), against this build.
  add_test(NAME PythonPackage COMMAND ${SACCADE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(PythonPackage PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;SACCADE_PROGRAM=$<TARGET_FILE:saccade_cli>;SACCADE_DATA=${SACCADE_DATA_DIR};XDG_CACHE_HOME=${PROJECT_BINARY_DIR}/cache")
endif()
