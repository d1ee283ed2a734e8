// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
    // DualVisibility, empty-space skipping (issue 9): in an empty cell, the steps that stay in
    // it are taken as VTK takes them (the same additions to g_dataPos, no texture reads), so
    // every later sample sits where it would without skipping. Both of VTK's stop tests below
    // are monotone along the ray, so testing them once after the skipped steps is the same as
    // testing them after each: a ray that would have stopped inside the skipped stretch stops.
    if (dvSkipEnabled != 0 && g_currentT >= g_dvNextCheck)
    {
      bool dvEmpty = true;
      float dvSteps = g_dvEnterStep - g_currentT;
      if (dvSteps < 1.0)
      {
        vec3 dvCell = (g_dvTexToOcc * vec4(g_dataPos, 1.0)).xyz;
        dvSteps = min(floor(dvStepsInCell(dvCell, dvOccDims, dvEmpty)), dvMaxSkip);
      }
      if (dvEmpty && dvSteps >= 1.0)
      {
        int dvN = int(dvSteps);
        for (int dvI = 0; dvI < dvN; ++dvI)
        {
          g_dataPos += g_dirStep;
        }
        g_currentT += dvSteps;
        g_dvSkipped += uint(dvN);
        if (any(greaterThan(max(g_dirStep, vec3(0.0)) * (g_dataPos - in_texMax[0]), vec3(0.0))) ||
          any(greaterThan(min(g_dirStep, vec3(0.0)) * (g_dataPos - in_texMin[0]), vec3(0.0))) ||
          g_currentT - 1.0 >= g_terminatePointMax)
        {
          break;
        }
        continue;
      }
      g_dvNextCheck = g_currentT + max(dvSteps, 1.0);
    }
    ++g_dvTaken;
