# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

# host/ holds the layers on top of the library, each depending only on those before it
# (docs/host.md): attention/ (saccade::attention, built and installed with the library, in
# attention/CMakeLists.txt), then here
#   sim/  the simulated world, its experiments and the learning of weights;
#   app/  the `saccade` program: its commands, their outputs and report pictures.
add_library(saccade_sim STATIC
  sim/trapezoid.cpp
  sim/robot.cpp
  sim/scene.cpp
  sim/props.cpp
  sim/world.cpp
  sim/motion.cpp
  sim/experiment.cpp
  sim/visited_directions.cpp
  sim/environment_map.cpp
  sim/fovea_demo.cpp
  sim/learning/sign_views.cpp
  sim/learning/weight_policy.cpp
  sim/learning/finding_stats.cpp
)
target_include_directories(saccade_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_sim PUBLIC saccade_core saccade_attention glm::glm)
target_compile_options(saccade_sim PRIVATE ${saccade_host_warnings})

# What `saccade run` does, without its command line: the frame sources, the run of the controller
# over one and its outputs, and what the subcommands share. A library of its own so that the
# tests can drive a run in the process, with a capture of their own (a camera that stops).
add_library(saccade_run STATIC
  app/build_info.cpp
  app/cli_support.cpp
  app/input_file.cpp
  app/map_files.cpp
  app/map_writer.cpp
  app/fixation_data.cpp
  app/frame_source.cpp
  app/output_files.cpp
  app/fovea_run_outputs.cpp
  app/fovea_run_session.cpp
  app/run_outputs.cpp
  app/run_session.cpp
  app/selftest_results.cpp
  app/saliency_run.cpp
  app/heatmap.cpp
  app/fovea_outputs.cpp
  app/report/plot_axes.cpp
  app/report/annotate.cpp
  app/report/frame_json.cpp
)
target_include_directories(saccade_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(saccade_run PROPERTIES POSITION_INDEPENDENT_CODE ON)  # the Python module links it
target_link_libraries(saccade_run PUBLIC saccade_core saccade_attention saccade_pass_runner opencv_videoio CLI11::CLI11 PRIVATE opencv_imgcodecs opencv_saliency nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(saccade_run PRIVATE ${saccade_host_warnings})

# The `saccade` program.
add_executable(saccade_cli
  app/main.cpp
  app/run_command.cpp
  app/demo_command.cpp
  app/demo_learning.cpp
  app/saliency_command.cpp
  app/eval_command.cpp
  app/devices_command.cpp
  app/bench_command.cpp
  app/selftest_command.cpp
)
set_target_properties(saccade_cli PROPERTIES OUTPUT_NAME saccade)
target_link_libraries(saccade_cli PRIVATE saccade_core saccade_attention saccade_sim saccade_run saccade_bench saccade_pass_runner opencv_imgcodecs opencv_videoio opencv_saliency CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
# `saccade bench` reads the sample video from here unless SACCADE_DATA or --input says otherwise.
target_compile_definitions(saccade_cli PRIVATE SACCADE_DATA_DIR="${SACCADE_DATA_DIR}")
target_compile_options(saccade_cli PRIVATE ${saccade_host_warnings})
install(TARGETS saccade_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
