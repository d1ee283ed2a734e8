// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::Matrices::Init
  // DualVisibility: the ROI cuboid test needs sample positions in the box frame.
  g_dvTexToBox = dvWorldToBox * in_volumeMatrix[0] * in_textureDatasetMatrix[0];
