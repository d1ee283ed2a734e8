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

# Empty-space skipping and tight ray bounds against VTK's stock mapper (issue 9).
add_executable(BenchmarkEmptySpaceSkipping BenchmarkEmptySpaceSkipping.cxx)
target_link_libraries(BenchmarkEmptySpaceSkipping PRIVATE
  DualVisibility::Filters DualVisibility::Rendering
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
if (TARGET DualVisibility::IO)
  target_link_libraries(BenchmarkEmptySpaceSkipping PRIVATE DualVisibility::IO)
  target_compile_definitions(BenchmarkEmptySpaceSkipping PRIVATE DUALVISIBILITY_HAVE_IO
    "DUALVISIBILITY_DATA_DIR=\"${DUALVISIBILITY_DATA_DIR}\"")
endif ()
target_compile_options(BenchmarkEmptySpaceSkipping PRIVATE ${DUALVISIBILITY_WARNINGS})
vtk_module_autoinit(TARGETS BenchmarkEmptySpaceSkipping MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

add_executable(BenchmarkLevelOfDetail BenchmarkLevelOfDetail.cxx)
target_link_libraries(BenchmarkLevelOfDetail PRIVATE
  DualVisibility::Filters DualVisibility::Rendering
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
target_compile_options(BenchmarkLevelOfDetail PRIVATE ${DUALVISIBILITY_WARNINGS})
vtk_module_autoinit(TARGETS BenchmarkLevelOfDetail MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
