// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
            // DualVisibility, label map: the nearest voxel, round half up on each axis
            // (dualvis::NearestVoxel); outside the label grid, slot 0 (no structure).
            {
              vec3 dvLabelIndex = (g_dvTexToLabel * vec4(g_dataPos.xyz, 1.0)).xyz;
              vec3 dvVoxel = floor(dvLabelIndex + vec3(0.5));
              if (all(greaterThanEqual(dvVoxel, vec3(0.0))) && all(lessThan(dvVoxel, dvLabelDims)))
              {
                dvSlot = int(texelFetch(dvLabelMap, ivec3(dvVoxel), 0).r);
              }
            }
