# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCTBedRemoval
  vtkResamplePETToCTGrid)

set(private_headers
  dualvisImageSampling.h)

vtk_module_add_module(DualVisibility::Preprocessing
  CLASSES         ${classes}
  PRIVATE_HEADERS ${private_headers})
vtk_module_compile_options(DualVisibility::Preprocessing
  PRIVATE ${DUALVISIBILITY_WARNINGS})
