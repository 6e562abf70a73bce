# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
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
