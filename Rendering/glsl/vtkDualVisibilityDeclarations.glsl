// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Visibility histograms, DESIGN.md section 1. Two words per bin: the low and high 32 bits of
// a 64-bit fixed-point sum (units of 1/dvFixedPointScale), so totals are exact and the same
// run after run. Layout: [volume][bin][low, high]. No binding qualifier: block binding 0.
layout(std430) buffer DualVisibilityHistograms
{
  uint dvBins[];
};

mat4 g_dvTexToBox; // ray texture coordinates to the ROI cuboid's frame, set once per ray
float g_dvFront = 1.0; // transparency in front of this piece (several MPI ranks, else 1)
