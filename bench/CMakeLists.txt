find_package(benchmark REQUIRED)
add_executable(saccade_bench_passes bench_pipeline.cpp)
target_link_libraries(saccade_bench_passes PRIVATE saccade benchmark::benchmark opencv_imgcodecs opencv_videoio)
target_compile_definitions(saccade_bench_passes PRIVATE SACCADE_DATA_DIR="${SACCADE_DATA_DIR}")
