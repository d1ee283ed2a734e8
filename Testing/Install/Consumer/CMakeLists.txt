# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
#
# A downstream project that uses an installed DualVisibility (Testing/Install/TestInstall.cmake
# builds it against a test install).
cmake_minimum_required(VERSION 3.16)
project(DualVisibilityConsumer LANGUAGES C CXX)

find_package(DualVisibility 0.1 REQUIRED)

add_executable(DualVisibilityConsumer DualVisibilityConsumer.cxx)
target_link_libraries(DualVisibilityConsumer PRIVATE
  DualVisibility::Rendering DualVisibility::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::RenderingCore)
vtk_module_autoinit(TARGETS DualVisibilityConsumer MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
