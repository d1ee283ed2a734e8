# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks are programs that print figures, not tests: run them by hand (see README).
add_executable(BenchmarkCPUReference BenchmarkCPUReference.cxx)
target_link_libraries(BenchmarkCPUReference PRIVATE
  DualVisibility::Filters VTK::CommonCore VTK::RenderingCore)
target_compile_options(BenchmarkCPUReference PRIVATE ${DUALVISIBILITY_WARNINGS})

# The GPU benchmarks: our mapper against VTK's stock one in one window (dualvisBenchmark.h).
function(dualvis_add_gpu_benchmark name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE
    DualVisibility::Filters DualVisibility::Rendering
    VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
  target_compile_options(${name} PRIVATE ${DUALVISIBILITY_WARNINGS})
  vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
endfunction()

dualvis_add_gpu_benchmark(BenchmarkGPUMapper)
# Empty-space skipping and tight ray bounds against VTK's stock mapper (issue 9).
dualvis_add_gpu_benchmark(BenchmarkEmptySpaceSkipping)
if (TARGET DualVisibility::IO)
  target_link_libraries(BenchmarkEmptySpaceSkipping PRIVATE DualVisibility::IO)
  target_compile_definitions(BenchmarkEmptySpaceSkipping PRIVATE DUALVISIBILITY_HAVE_IO
    "DUALVISIBILITY_DATA_DIR=\"${DUALVISIBILITY_DATA_DIR}\"")
endif ()
dualvis_add_gpu_benchmark(BenchmarkLevelOfDetail)
# What a label map costs (issue 11).
dualvis_add_gpu_benchmark(BenchmarkLabelMap)
