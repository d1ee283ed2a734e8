// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/ImageGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace dualvis
{

bool ImageGrid::FromGeometry(const int dims[3], const double origin[3], const double spacing[3],
  const double direction[9], ImageGrid& grid)
{
  // Inverse of the direction matrix by its adjugate.
  const double* d = direction;
  const double cofactor[9] = { d[4] * d[8] - d[5] * d[7], d[5] * d[6] - d[3] * d[8],
    d[3] * d[7] - d[4] * d[6], d[2] * d[7] - d[1] * d[8], d[0] * d[8] - d[2] * d[6],
    d[1] * d[6] - d[0] * d[7], d[1] * d[5] - d[2] * d[4], d[2] * d[3] - d[0] * d[5],
    d[0] * d[4] - d[1] * d[3] };
  const double det = d[0] * cofactor[0] + d[1] * cofactor[1] + d[2] * cofactor[2];
  if (!(std::abs(det) > 1e-12) || !std::isfinite(det))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::abs(spacing[a]) > 0.0) || !std::isfinite(spacing[a]))
    {
      return false;
    }
  }
  ImageGrid g;
  std::copy_n(dims, 3, g.Dimensions);
  for (int r = 0; r < 3; ++r)
  {
    // world = o + D S ijk; ijk = S^-1 D^-1 (world - o), D^-1 (r, c) = cofactor (c, r) / det.
    g.IndexToWorld[4 * r + 3] = origin[r];
    double shift = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      g.IndexToWorld[4 * r + c] = d[3 * r + c] * spacing[c];
      const double inverse = cofactor[3 * c + r] / det / spacing[r];
      g.WorldToIndex[4 * r + c] = inverse;
      shift -= inverse * origin[c];
    }
    g.WorldToIndex[4 * r + 3] = shift;
  }
  grid = g;
  return true;
}

void ImageGrid::ToWorld(const double index[3], double world[3]) const
{
  const double* m = this->IndexToWorld;
  for (int r = 0; r < 3; ++r)
  {
    world[r] =
      m[4 * r] * index[0] + m[4 * r + 1] * index[1] + m[4 * r + 2] * index[2] + m[4 * r + 3];
  }
}

bool ImageGrid::RayInterval(
  const double origin[3], const double direction[3], double& t0, double& t1) const
{
  double io[3], id[3];
  this->ToIndex(origin, io);
  this->DirectionToIndex(direction, id);
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const double lo = 0.0, hi = this->Dimensions[a] - 1;
    if (std::abs(id[a]) < 1e-12) // parallel to the slab: inside it or not at all
    {
      if (io[a] < lo - 1e-9 || io[a] > hi + 1e-9)
      {
        return false;
      }
      continue;
    }
    double ta = (lo - io[a]) / id[a];
    double tb = (hi - io[a]) / id[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

IndexMap IndexMap::Between(const ImageGrid& from, const ImageGrid& to)
{
  // q = W (I ijk + t) + w = (W I) ijk + (W t + w), W and w the linear part and the
  // translation of to.WorldToIndex, I and t those of from.IndexToWorld.
  const double* w = to.WorldToIndex;
  const double* m = from.IndexToWorld;
  IndexMap map;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      map.A[r][c] = w[4 * r] * m[c] + w[4 * r + 1] * m[4 + c] + w[4 * r + 2] * m[8 + c];
    }
    map.b[r] = w[4 * r] * m[3] + w[4 * r + 1] * m[7] + w[4 * r + 2] * m[11] + w[4 * r + 3];
  }
  return map;
}

} // namespace dualvis
