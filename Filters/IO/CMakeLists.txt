# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
include("${CMAKE_CURRENT_SOURCE_DIR}/dualvisFindGDCM.cmake")

set(classes
  vtkPatientFrameImageReader
  vtkPETCTDICOMReader)

set(sources
  dualvisDICOMFileWalker.cxx
  dualvisDICOMSlice.cxx
  dualvisDICOMStructureCheck.cxx
  dualvisSeriesGeometry.cxx
  dualvisSUV.cxx)

# Plain C++ (no VTK classes): installed, not wrapped for Python.
set(nowrap_headers
  dualvisSUV.h)

# GDCM stays inside the module: it is used in dualvisDICOMSlice.cxx
# only; the file walker, the structure check and the series geometry are plain C++.
set(private_headers
  dualvisDICOMFileWalker.h
  dualvisDICOMSlice.h
  dualvisDICOMStructureCheck.h
  dualvisSeriesGeometry.h)

vtk_module_add_module(DualVisibility::IO
  CLASSES         ${classes}
  SOURCES         ${sources}
  NOWRAP_HEADERS  ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DualVisibility::IO
  PRIVATE
    gdcmMSFF)
vtk_module_compile_options(DualVisibility::IO
  PRIVATE ${DUALVISIBILITY_WARNINGS})
