// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
  // DualVisibility, label map: sample positions in the label grid's index space, through
  // world coordinates (as the ROI box's frame) and the label grid's own world-to-index map.
  g_dvTexToLabel = dvWorldToLabel * in_volumeMatrix[0] * in_textureDatasetMatrix[0] *
    inverse(in_cellToPoint[0]);
