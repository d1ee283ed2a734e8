# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkDualVisibilityHistogramFilter
  vtkPETCTPhantomSource
  vtkPETCTTransferFunctionPresets)

set(sources
  dualvisHistogramTable.cxx
  dualvisTransferFunctionCheck.cxx)

# Plain C++ (no VTK classes): not wrapped for Python.
set(nowrap_headers
  dualvisHistogramTable.h
  dualvisTransferFunctionCheck.h
  dualvisParallel.h
  dualvisPipeline.h)

vtk_module_add_module(DualVisibility::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  NOWRAP_HEADERS  ${nowrap_headers})
# The VTK-free core keeps its folder when installed: headers include "dualvis/VisibilityMath.h".
vtk_module_install_headers(
  FILES   Core/dualvis/VisibilityMath.h
  SUBDIR  "dualvis")
vtk_module_include(DualVisibility::Filters
  PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
vtk_module_compile_options(DualVisibility::Filters
  PRIVATE ${DUALVISIBILITY_WARNINGS})
