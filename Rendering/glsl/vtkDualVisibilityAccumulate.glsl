// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
        // DualVisibility, DESIGN.md section 1: visibility = a * (1 - A), added to the bin of
        // this sample's scalar in its modality's histogram; the line after composites A.
        // g_dvFront: the transparency in front of this rank's piece (1 on a single rank).
        if (dvAccumulate != 0)
        {
          float dvVisibility = g_dvFront * g_srcColor.a * (1.0 - g_fragColor.a);
          uint dvFixed = uint(dvVisibility * dvFixedPointScale + 0.5);
          bool dvCounted = dvFixed > 0u;
          if (dvCounted && dvROIEnabled != 0)
          {
            vec3 dvBoxPos = (g_dvTexToBox * vec4(g_dataPos.xyz, 1.0)).xyz;
            dvCounted = all(greaterThanEqual(dvBoxPos, dvROIMin)) &&
              all(lessThanEqual(dvBoxPos, dvROIMax));
          }
          if (dvCounted)
          {
            // scalar.r is the normalised texture value; dvBinMap turns it into a bin index.
            vec2 dvMap = g_dvVolume == 0 ? dvBinMap0 : dvBinMap1;
            int dvBin = clamp(int(floor(scalar.r * dvMap.x + dvMap.y)), 0, dvNumberOfBins - 1);
            int dvWord = 2 * (g_dvVolume * dvNumberOfBins + dvBin);
            uint dvOld = atomicAdd(dvBins[dvWord], dvFixed);
            if (dvOld + dvFixed < dvOld) // carry into the high word
            {
              atomicAdd(dvBins[dvWord + 1], 1u);
            }
          }
        }
