find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)

# The `saccade` program.
add_executable(saccade_cli
  main.cpp
  saliency_command.cpp
  devices_command.cpp
  input_file.cpp
  heatmap.cpp
)
set_target_properties(saccade_cli PROPERTIES OUTPUT_NAME saccade)
target_include_directories(saccade_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_cli PRIVATE saccade opencv_imgcodecs opencv_videoio CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(saccade_cli PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS saccade_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
