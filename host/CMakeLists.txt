# The host library: tracking and observation uncertainty, the attention state machine (the main
# paper's Fig. 2), FOA selection and detection in the FOA. Pure C++ on top of the library; the
# program links it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS objdetect aruco calib3d)

add_library(saccade_host STATIC
  host_config.cpp
  observation_uncertainty.cpp
  kalman_filter.cpp
  tracker.cpp
  state_machine.cpp
  foa.cpp
  cascade_detector.cpp
  aruco_detector.cpp
  attention_controller.cpp
)
target_include_directories(saccade_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_host PUBLIC saccade Eigen3::Eigen opencv_objdetect opencv_aruco PRIVATE opencv_calib3d)
target_compile_options(saccade_host PRIVATE -Wall -Wextra -Wpedantic)

# The program's sources may be absent in a checkout that builds only the host library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)

# The `saccade` program.
add_executable(saccade_cli
  main.cpp
  saliency_command.cpp
  input_file.cpp
  heatmap.cpp
)
set_target_properties(saccade_cli PROPERTIES OUTPUT_NAME saccade)
target_include_directories(saccade_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saccade_cli PRIVATE saccade opencv_imgcodecs opencv_videoio CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_options(saccade_cli PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS saccade_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
