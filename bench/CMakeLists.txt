# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# Every benchmark of saccade: command/ is what `saccade bench` measures and reports (built with
# the program, which links it); the Google Benchmark programs here need SACCADE_BUILD_BENCH.
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
add_library(saccade_bench STATIC
  command/bench_frames.cpp
  command/timing_row.cpp
  command/machine_info.cpp
  command/bench_report.cpp
  command/pipeline_rows.cpp
  command/detection_rows.cpp
  command/peer_rows.cpp
  command/scaling_rows.cpp
  command/scaling_plot.cpp
  command/memory_rows.cpp
)
target_include_directories(saccade_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(saccade_bench PUBLIC saccade_core saccade_attention saccade_run
  PRIVATE opencv_videoio opencv_saliency nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(saccade_bench PRIVATE ${saccade_host_warnings})
if(NOT SACCADE_BUILD_BENCH)
  return()
endif()

find_package(benchmark REQUIRED)
add_executable(saccade_bench_passes bench_pipeline.cpp)
target_link_libraries(saccade_bench_passes PRIVATE saccade_core benchmark::benchmark opencv_imgcodecs opencv_videoio)
target_compile_definitions(saccade_bench_passes PRIVATE SACCADE_DATA_DIR="${SACCADE_DATA_DIR}")

add_executable(saccade_bench_detection bench_detection.cpp)
target_link_libraries(saccade_bench_detection PRIVATE saccade_core saccade_attention benchmark::benchmark opencv_videoio)
target_compile_definitions(saccade_bench_detection PRIVATE SACCADE_DATA_DIR="${SACCADE_DATA_DIR}")

add_executable(saccade_bench_each_pass bench_each_pass.cpp)
target_link_libraries(saccade_bench_each_pass PRIVATE saccade_pass_runner benchmark::benchmark opencv_videoio)
target_compile_definitions(saccade_bench_each_pass PRIVATE SACCADE_DATA_DIR="${SACCADE_DATA_DIR}")
