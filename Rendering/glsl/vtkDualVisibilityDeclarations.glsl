// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Visibility histograms, DESIGN.md section 1. Two words per bin: the low and high 32 bits of
// a 64-bit fixed-point sum (units of 1/dvFixedPointScale), so totals are exact and the same
// run after run. Layout: [volume][slot][bin][low, high], slots: the label slots (one without
// a label map), then the whole view's where there is one. No binding qualifier: binding 0.
layout(std430) buffer DualVisibilityHistograms
{
  uint dvBins[];
};

mat4 g_dvTexToBox; // ray texture coordinates to the ROI cuboid's frame, set once per ray
float g_dvFront = 1.0; // transparency in front of this piece (several MPI ranks, else 1)

// Adds value to the 64-bit sum at words (word, word + 1), with a carry into the high word.
void dvAddFixed(int word, uint value)
{
  uint dvOld = atomicAdd(dvBins[word], value);
  if (dvOld + value < dvOld)
  {
    atomicAdd(dvBins[word + 1], 1u);
  }
}
