# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.22)
project(embed LANGUAGES CXX)
find_package(saccade REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS videoio)
add_executable(embed main.cpp)
target_compile_features(embed PRIVATE cxx_std_20)
target_link_libraries(embed PRIVATE saccade::saccade opencv_videoio)
# The attention controller (saccade::attention) on the same video.
add_executable(embed_controller controller.cpp)
target_compile_features(embed_controller PRIVATE cxx_std_20)
target_link_libraries(embed_controller PRIVATE saccade::attention opencv_videoio)
