# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# saccade_yaml: reading YAML into plain structs with errors that name the file, line and key
# (yaml_fields.hpp). Internal: the library's configuration and the controller's task files both
# link it, and no header of it is installed. The archive is installed (as saccade::yaml) only
# because the installed static saccade::attention needs it at link time; inside libsaccade.so its
# symbols are hidden.
add_library(saccade_yaml STATIC yaml_fields.cpp)
set_target_properties(saccade_yaml PROPERTIES EXPORT_NAME yaml POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(saccade_yaml
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
target_link_libraries(saccade_yaml PUBLIC yaml-cpp)
target_compile_options(saccade_yaml PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS saccade_yaml EXPORT saccadeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
