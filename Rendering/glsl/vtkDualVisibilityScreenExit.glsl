  // DualVisibility, several MPI ranks (issue 13): this rank's alpha at the ray's pixel.
  if (dvScreenMode == 1 && g_dvPixel >= 0)
  {
    dvScreen[g_dvPixel] = g_fragColor.a;
  }
