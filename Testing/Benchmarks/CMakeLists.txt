# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks are programs that print figures, not tests: run them by hand (see README).
add_executable(BenchmarkCPUReference BenchmarkCPUReference.cxx)
target_link_libraries(BenchmarkCPUReference PRIVATE
  DualVisibility::Filters VTK::CommonCore VTK::RenderingCore)
target_compile_options(BenchmarkCPUReference PRIVATE ${DUALVISIBILITY_WARNINGS})

add_executable(BenchmarkGPUMapper BenchmarkGPUMapper.cxx)
target_link_libraries(BenchmarkGPUMapper PRIVATE
  DualVisibility::Filters DualVisibility::Rendering
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
target_compile_options(BenchmarkGPUMapper PRIVATE ${DUALVISIBILITY_WARNINGS})
vtk_module_autoinit(TARGETS BenchmarkGPUMapper MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
