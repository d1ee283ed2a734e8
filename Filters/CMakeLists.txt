set(classes
  vtkDualVisibilityHistogramFilter
  vtkPETCTPhantomSource
  vtkPETCTTransferFunctionPresets)

set(sources
  dualvisHistogramTable.cxx)

# Plain C++ (no VTK classes): not wrapped for Python.
set(nowrap_headers
  Core/dualvis/VisibilityMath.h
  dualvisHistogramTable.h
  dualvisParallel.h
  dualvisPipeline.h)

vtk_module_add_module(DualVisibility::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  NOWRAP_HEADERS  ${nowrap_headers})
vtk_module_include(DualVisibility::Filters
  PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
vtk_module_compile_options(DualVisibility::Filters
  PRIVATE ${DUALVISIBILITY_WARNINGS})
