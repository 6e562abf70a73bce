# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The library: configuration, the pass table with its CPU reference and Vulkan backends, winner-take-all.
find_package(Vulkan REQUIRED)  # the headers only: the loader is opened at run time (src/vulkan/loader.cpp)
find_package(glm REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Every shaders/*.comp becomes SPIR-V in a generated C header (array spirv_<name>) that
# src/vulkan/kernels.cpp includes: no shader file is read at run time.
file(GLOB shader_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.comp)
file(GLOB shader_includes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(shader_headers)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/shaders)
foreach(source ${shader_sources})
  get_filename_component(name ${source} NAME_WE)
  set(header ${CMAKE_CURRENT_BINARY_DIR}/shaders/${name}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 --quiet -I${PROJECT_SOURCE_DIR}/shaders
            --vn spirv_${name} -o ${header} ${source}
    DEPENDS ${source} ${shader_includes}
    COMMENT "glslang: shaders/${name}.comp")
  list(APPEND shader_headers ${header})
endforeach()
add_custom_target(saccade_shaders DEPENDS ${shader_headers})

# saccade::git_commit() is generated at every build (cmake/git_commit.cmake), so that a build
# after a commit names the new commit; saccade::version() is the project's version.
set(git_commit_source ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(saccade_git_commit BYPRODUCTS ${git_commit_source}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_commit_source}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  COMMENT "git commit for saccade::git_commit()" VERBATIM)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS SACCADE_VERSION="${PROJECT_VERSION}")

add_library(saccade SHARED
  version.cpp
  ${git_commit_source}
  config.cpp
  yaml_fields.cpp
  maps.cpp
  attend.cpp
  postprocess.cpp
  fixation_metrics.cpp
  frame_input.cpp
  frame_surround.cpp
  pipeline.cpp
  pipeline_batch.cpp
  cpu/channels.cpp
  cpu/pyr_down.cpp
  cpu/gabor.cpp
  cpu/interpolate.cpp
  cpu/center_surround.cpp
  cpu/normalize.cpp
  cpu/normalize_iterative.cpp
  cpu/across_scale_sum.cpp
  cpu/saliency.cpp
  cpu/surprise.cpp
  cpu/pass_clock.cpp
  cpu/cpu_engine.cpp
  fovea_inputs.cpp
  cpu/fovea.cpp
  cpu/gaussian_derivatives.cpp
  cpu/disparity.cpp
  cpu/salience.cpp
  cpu/fovea_engine.cpp
  vulkan/loader.cpp
  vulkan/context.cpp
  vulkan/devices.cpp
  vulkan/kernels.cpp
  vulkan/gpu.cpp
  vulkan/arena.cpp
  vulkan/recorder.cpp
  vulkan/pass_timer.cpp
  vulkan/frame_layout.cpp
  vulkan/vulkan_engine.cpp
  vulkan/fovea_engine.cpp
  vulkan/fault_injection.cpp
  vulkan/spirv_check.cpp
)
add_library(saccade::saccade ALIAS saccade)
set_target_properties(saccade PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(saccade
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(saccade saccade_shaders saccade_git_commit)
target_link_libraries(saccade PUBLIC opencv_core opencv_imgproc PRIVATE yaml-cpp Vulkan::Headers glm::glm ${CMAKE_DL_LIBS})
target_compile_features(saccade PUBLIC cxx_std_20)  # its headers need C++20, so its users do too
target_compile_options(saccade PRIVATE -Wall -Wextra -Wpedantic)
# Vulkan's C structs are zero-initialised as `{VK_STRUCTURE_TYPE_…}` and filled field by field.
file(GLOB vulkan_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vulkan/*.cpp)
set_source_files_properties(${vulkan_sources} PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
install(TARGETS saccade EXPORT saccadeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Each pass alone on both backends (src/pass_runner.hpp) and its conformance check
# (src/conformance.hpp), for the conformance tests, `saccade selftest` and the per-pass benchmarks;
# not installed, and not built for the library alone.
if(SACCADE_BUILD_PROGRAM)
  add_library(saccade_pass_runner STATIC pass_runner.cpp conformance.cpp)
  target_include_directories(saccade_pass_runner PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(saccade_pass_runner PUBLIC saccade Vulkan::Headers glm::glm)
  target_compile_options(saccade_pass_runner PRIVATE -Wall -Wextra -Wpedantic)
endif()
