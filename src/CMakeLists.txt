# The library: configuration, the pass table and its CPU reference backend, winner-take-all.
add_library(saccade SHARED
  config.cpp
  yaml_fields.cpp
  maps.cpp
  attend.cpp
  frame_input.cpp
  pipeline.cpp
  cpu/channels.cpp
  cpu/pyr_down.cpp
  cpu/gabor.cpp
  cpu/interpolate.cpp
  cpu/center_surround.cpp
  cpu/normalize.cpp
  cpu/across_scale_sum.cpp
  cpu/saliency.cpp
  cpu/surprise.cpp
  cpu/cpu_engine.cpp
)
add_library(saccade::saccade ALIAS saccade)
set_target_properties(saccade PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(saccade
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(saccade PUBLIC opencv_core opencv_imgproc PRIVATE yaml-cpp)
target_compile_options(saccade PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS saccade EXPORT saccadeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
