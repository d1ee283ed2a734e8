// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Structures of an RT Structure Set rasterised onto a reference grid as a label map, in plain
// C++ (no VTK). The inside rule is ContourStack's (dualvis/ContourStack.h): a voxel centre is
// in a structure where it lies inside (even-odd) the contours of the nearest contour plane,
// within that plane's slab. The grid may have any direction matrix: each centre is tested in
// the contours' own plane frame. The grid is filled a row at a time: each run of a row's
// voxels in one plane's slab is one scanline (its crossings with the plane's edges found once),
// which gives the point test's result (ContourStack::Inside) at every centre off an edge.
#ifndef dualvis_ContourRasterizer_h
#define dualvis_ContourRasterizer_h

#include "DualVisibilityCoreModule.h"
#include "dualvis/ImageGrid.h"
#include "dualvis/StructureContours.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dualvis
{

/// What rasterising one structure gave.
struct RasterizedStructure
{
  uint16_t Label = 0;                ///< its value in the label map: 1 + its index
  std::size_t Voxels = 0;            ///< voxels carrying Label at the end
  std::size_t OverlapVoxels = 0;     ///< its voxels that a later structure took over
  std::size_t ContourPlanes = 0;     ///< planes of CLOSED_PLANAR contours
  std::size_t PlanesOutsideGrid = 0; ///< planes whose slab holds no grid slice's offsets
  double ContourVolume = 0.0;        ///< the inside rule's volume in continuous space (mm3)
  double MedianGap = 0.0;            ///< between contour planes (mm), 0 for one plane
  /// "" or what the user should know ("no contours", "only POINT contours", "2 contours are
  /// not parallel to the others", "3 contour planes lie outside the grid" ...).
  std::string Warning;
};

/// The label map of @a structures on @a grid: @a labels gets Dimensions[0] x [1] x [2]
/// values (x fastest), 0 outside every structure, 1 + i inside structures[i]. Where
/// structures overlap, the later one in the list wins (OverlapVoxels counts what the earlier
/// one lost). At most 65535 structures (more: the rest are left out, with a warning).
DUALVISIBILITYCORE_EXPORT std::vector<RasterizedStructure> RasterizeStructures(
  const std::vector<Structure>& structures, const ImageGrid& grid, std::vector<uint16_t>& labels);

/// The grid's extent along unit vector @a normal per voxel: max over axes of
/// spacing_a x |normal . axis_a| (the slice spacing for contours parallel to the slices).
DUALVISIBILITYCORE_EXPORT double GridSpacingAlong(const ImageGrid& grid, const double normal[3]);

} // namespace dualvis

#endif
