# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkCTBedRemoval
  vtkResamplePETToCTGrid)

vtk_module_add_module(DualVisibility::Preprocessing
  CLASSES         ${classes})
vtk_module_compile_options(DualVisibility::Preprocessing
  PRIVATE ${DUALVISIBILITY_WARNINGS})
