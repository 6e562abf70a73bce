# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# saccade::attention: the controller on top of the maps (docs/host.md), with the library and
# installed beside it, headers in include/saccade/attention/. Detectors, tracking and observation
# uncertainty, the attention state machine (the main paper's Fig. 2), FOA selection, task files.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(saccade_attention STATIC
  host_config.cpp
  observation_uncertainty.cpp
  kalman_filter.cpp
  tracker.cpp
  state_machine.cpp
  foa.cpp
  fovea_attention.cpp
  detector.cpp
  cascade_detector.cpp
  aruco_detector.cpp
  world_marker.cpp
  attention_controller.cpp
  frame_record.cpp
  task_file.cpp
)
add_library(saccade::attention ALIAS saccade_attention)
set_target_properties(saccade_attention PROPERTIES EXPORT_NAME attention POSITION_INDEPENDENT_CODE ON)
# The task files read YAML with the library's readers (src/yaml_fields.hpp), which it exports.
target_include_directories(saccade_attention PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(saccade_attention PUBLIC saccade Eigen3::Eigen opencv_objdetect opencv_aruco PRIVATE opencv_calib3d yaml-cpp)
target_compile_options(saccade_attention PRIVATE ${saccade_host_warnings})
install(TARGETS saccade_attention EXPORT saccadeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
