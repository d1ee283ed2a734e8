# Benchmarks are programs that print figures, not tests: run them by hand (see README).
add_executable(BenchmarkCPUReference BenchmarkCPUReference.cxx)
target_link_libraries(BenchmarkCPUReference PRIVATE
  DualVisibility::Filters VTK::CommonCore VTK::RenderingCore)
target_compile_options(BenchmarkCPUReference PRIVATE ${DUALVISIBILITY_WARNINGS})
