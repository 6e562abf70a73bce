# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

# The host library: detectors, tracking and observation uncertainty, the attention state machine
# (the main paper's Fig. 2), FOA selection and the simulated world. Pure C++ on top of the library; the program links it.
add_library(saccade_host STATIC
  host_config.cpp
  observation_uncertainty.cpp
  kalman_filter.cpp
  tracker.cpp
  state_machine.cpp
  foa.cpp
  fovea_attention.cpp
  learning/sign_views.cpp
  learning/weight_policy.cpp
  detection/detector.cpp
  detection/cascade_detector.cpp
  detection/aruco_detector.cpp
  detection/world_marker.cpp
  world/trapezoid.cpp
  world/robot.cpp
  world/scene.cpp
  world/props.cpp
  world/world.cpp
  world/motion.cpp
  world/experiment.cpp
  report/frame_record.cpp
  report/plot_axes.cpp
  report/annotate.cpp
  attention_controller.cpp
  task_file.cpp
)
target_include_directories(saccade_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(saccade_host PUBLIC saccade Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json opencv_objdetect opencv_aruco PRIVATE opencv_calib3d yaml-cpp)
# Designated initializers that leave members at their defaults are the point of the plain structs:
# GCC 12 would warn about each.
target_compile_options(saccade_host PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# What `saccade run` does, without its command line: the frame sources, the run of the controller
# over one and its outputs, and what the subcommands share. A library of its own so that the
# tests can drive a run in the process, with a capture of their own (a camera that stops).
add_library(saccade_run STATIC
  build_info.cpp
  cli_support.cpp
  input_file.cpp
  map_files.cpp
  map_writer.cpp
  fixation_data.cpp
  frame_source.cpp
  run_outputs.cpp
  run_session.cpp
  selftest_results.cpp
)
target_include_directories(saccade_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_run PUBLIC saccade saccade_host saccade_pass_runner opencv_videoio CLI11::CLI11 PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(saccade_run PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# The `saccade` program.
add_executable(saccade_cli
  main.cpp
  run_command.cpp
  demo_command.cpp
  saliency_command.cpp
  eval_command.cpp
  devices_command.cpp
  heatmap.cpp
  fovea_outputs.cpp
  bench_command.cpp
  selftest_command.cpp
  bench/bench_frames.cpp
  bench/timing_row.cpp
  bench/machine_info.cpp
  bench/bench_report.cpp
  bench/pipeline_rows.cpp
  bench/detection_rows.cpp
  bench/peer_rows.cpp
  bench/scaling_rows.cpp
  bench/scaling_plot.cpp
  bench/memory_rows.cpp
)
set_target_properties(saccade_cli PROPERTIES OUTPUT_NAME saccade)
target_include_directories(saccade_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_cli PRIVATE saccade saccade_host saccade_run saccade_pass_runner opencv_imgcodecs opencv_videoio opencv_saliency CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
# `saccade bench` reads the sample video from here unless SACCADE_DATA or --input says otherwise.
target_compile_definitions(saccade_cli PRIVATE SACCADE_DATA_DIR="${SACCADE_DATA_DIR}")
target_compile_options(saccade_cli PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
install(TARGETS saccade_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
