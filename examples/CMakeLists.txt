# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
add_executable(PhantomHistograms Cxx/PhantomHistograms.cxx)
target_link_libraries(PhantomHistograms PRIVATE
  DualVisibility::Filters DualVisibility::Rendering
  VTK::CommonCore VTK::RenderingCore VTK::IOImage VTK::IOCore VTK::ChartsCore VTK::ViewsContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
target_compile_options(PhantomHistograms PRIVATE ${DUALVISIBILITY_WARNINGS})
vtk_module_autoinit(TARGETS PhantomHistograms MODULES
  VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
