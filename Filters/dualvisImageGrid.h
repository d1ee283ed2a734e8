// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// A vtkImageData's point grid as the VTK-free core describes it (dualvis::ImageGrid): the
// conversion the VTK filters do before they sample with dualvis::TrilinearSampler.
#ifndef dualvisImageGrid_h
#define dualvisImageGrid_h

#include "dualvis/ImageGrid.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <cmath>

namespace dualvis
{

/// The points of @a image (origin, spacing, direction matrix; index 0 is the extent's first
/// point) in @a grid. False, @a grid untouched, where the grid cannot be inverted: a zero
/// spacing or a singular direction matrix.
inline bool MakeImageGrid(vtkImageData* image, ImageGrid& grid)
{
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::abs(spacing[a]) > 0.0))
    {
      return false;
    }
  }
  if (!(std::abs(image->GetDirectionMatrix()->Determinant()) >= 1e-12))
  {
    return false;
  }
  vtkNew<vtkMatrix4x4> indexToWorld;
  indexToWorld->DeepCopy(image->GetIndexToPhysicalMatrix());
  // Extents need not start at 0: shift so that index 0 is the first point.
  const int* extent = image->GetExtent();
  vtkNew<vtkMatrix4x4> shift;
  for (int a = 0; a < 3; ++a)
  {
    shift->SetElement(a, 3, extent[2 * a]);
  }
  vtkMatrix4x4::Multiply4x4(indexToWorld, shift, indexToWorld);
  vtkNew<vtkMatrix4x4> worldToIndex;
  vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
  image->GetDimensions(grid.Dimensions);
  for (int i = 0; i < 16; ++i)
  {
    grid.IndexToWorld[i] = indexToWorld->GetData()[i];
    grid.WorldToIndex[i] = worldToIndex->GetData()[i];
  }
  return true;
}

} // namespace dualvis

#endif
