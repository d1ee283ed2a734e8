// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// DualVisibility, empty-space skipping (issue 9). An occupancy grid over the rendered box: a
// cell's bit is 0 where no input can be non-transparent anywhere in it (dualvisEmptySpace.cxx).
// Words 0-1: skipped steps (64-bit, low and high), words 2-3: steps taken (sampled), word 4:
// rays found empty at their start, words 5-7 unused; the bits from word 8 on, cell index
// x + nx * (y + ny * z).
layout(std430, binding = 1) buffer DualVisibilityOccupancy
{
  uint dvOccupancy[];
};

mat4 g_dvTexToOcc;       // ray texture coordinates to occupancy-cell coordinates
vec3 g_dvOccStep;        // one ray step (g_dirStep) in cell coordinates
float g_dvEnterStep;     // steps before the box of occupied cells: skipped at once
float g_dvNextCheck;     // the step at which the next cell is looked up
uint g_dvSkipped;        // steps this ray skipped
uint g_dvTaken;          // steps this ray sampled

// Steps from cell coordinates o that stay inside o's cell of a grid of dims cells (the cells at
// the grid's edges reach out to infinity, as the CPU side counts them); empty: whether the
// cell is empty. (Uniforms are declared after this text, hence dims as an argument.)
float dvStepsInCell(vec3 o, vec3 dims, out bool empty)
{
  vec3 c = clamp(floor(o), vec3(0.0), dims - vec3(1.0));
  int index = int(c.x) + int(dims.x) * (int(c.y) + int(dims.y) * int(c.z));
  empty = (dvOccupancy[8 + (index >> 5)] & (1u << uint(index & 31))) == 0u;
  float t = 3.0e38;
  for (int a = 0; a < 3; ++a)
  {
    float s = g_dvOccStep[a];
    if (s > 0.0 && c[a] < dims[a] - 1.0)
    {
      t = min(t, (c[a] + 1.0 - o[a]) / s);
    }
    else if (s < 0.0 && c[a] > 0.0)
    {
      t = min(t, (c[a] - o[a]) / s);
    }
  }
  return t;
}
