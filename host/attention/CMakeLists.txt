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
  colour_model.cpp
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
# Its link to the maps differs by where it is used, which CMake 3.25 cannot say in the target:
# in this build its users link saccade_core (src/CMakeLists.txt) beside it, and after
# find_package(saccade) saccadeConfig.cmake adds saccade::saccade to it. Here it takes only the
# public headers; the task files read YAML with the internal saccade_yaml.
target_include_directories(saccade_attention PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(saccade_attention PUBLIC cxx_std_20)
target_link_libraries(saccade_attention PUBLIC opencv_core opencv_imgproc Eigen3::Eigen opencv_objdetect opencv_aruco PRIVATE opencv_calib3d saccade_yaml)
target_compile_options(saccade_attention PRIVATE ${saccade_host_warnings})
install(TARGETS saccade_attention EXPORT saccadeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
