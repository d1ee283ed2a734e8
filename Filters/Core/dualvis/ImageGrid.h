// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Where a volume's points lie in world coordinates, in plain arrays (no VTK): the number of
// points per axis and the 4x4 maps between continuous point indices and world coordinates.
// The VTK classes fill it from a vtkImageData (dualvisImageGrid.h in Filters); FromGeometry
// does the same from an origin, spacings and a direction matrix.
#ifndef dualvis_ImageGrid_h
#define dualvis_ImageGrid_h

#include "DualVisibilityCoreModule.h"

namespace dualvis
{

/// The points of a regular grid (point data: values sit on the points, so the grid spans
/// index 0 to Dimensions - 1 on each axis; index 0 is the first point, whatever the extent).
struct DUALVISIBILITYCORE_EXPORT ImageGrid
{
  int Dimensions[3] = { 1, 1, 1 };
  /// Row-major 4x4: world = IndexToWorld * (i, j, k, 1).
  double IndexToWorld[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  /// Row-major 4x4, the inverse of IndexToWorld.
  double WorldToIndex[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

  /// The grid of @a dims points at world = origin + direction * diag(spacing) * ijk
  /// (direction row-major, its columns the i, j, k axes). False, @a grid untouched, where
  /// that cannot be inverted: a zero or non-finite spacing, a singular direction matrix.
  static bool FromGeometry(const int dims[3], const double origin[3], const double spacing[3],
    const double direction[9], ImageGrid& grid);

  /// Continuous index of world point @a world.
  void ToIndex(const double world[3], double index[3]) const
  {
    const double* m = this->WorldToIndex;
    for (int r = 0; r < 3; ++r)
    {
      index[r] =
        m[4 * r] * world[0] + m[4 * r + 1] * world[1] + m[4 * r + 2] * world[2] + m[4 * r + 3];
    }
  }

  /// Index-space step of a world-space direction (no translation).
  void DirectionToIndex(const double direction[3], double index[3]) const
  {
    const double* m = this->WorldToIndex;
    for (int r = 0; r < 3; ++r)
    {
      index[r] =
        m[4 * r] * direction[0] + m[4 * r + 1] * direction[1] + m[4 * r + 2] * direction[2];
    }
  }

  /// World point of continuous index @a index.
  void ToWorld(const double index[3], double world[3]) const;

  /// The parameter interval [t0, t1] in which origin + t * direction lies inside the point
  /// bounds (a slab test in index space). False when the line misses them.
  bool RayInterval(const double origin[3], const double direction[3], double& t0, double& t1) const;
};

/// Continuous index in one grid of each point of another: q = A * (i, j, k) + b.
struct DUALVISIBILITYCORE_EXPORT IndexMap
{
  double A[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double b[3] = { 0, 0, 0 };

  /// The map from the points of @a from to continuous indices of @a to, through world space.
  static IndexMap Between(const ImageGrid& from, const ImageGrid& to);

  void Apply(double i, double j, double k, double q[3]) const
  {
    for (int r = 0; r < 3; ++r)
    {
      q[r] = this->A[r][0] * i + this->A[r][1] * j + this->A[r][2] * k + this->b[r];
    }
  }
};

} // namespace dualvis

#endif
