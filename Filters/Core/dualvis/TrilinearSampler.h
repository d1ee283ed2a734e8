// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Trilinear interpolation of one volume's point scalars, at a continuous index or a world
// point (no VTK): the one sampler of the CPU reference, the PET resampling and the bed
// template.
#ifndef dualvis_TrilinearSampler_h
#define dualvis_TrilinearSampler_h

#include "dualvis/ImageGrid.h"

#include <algorithm>

namespace dualvis
{

/// Samples @a T scalars (one per point of an ImageGrid, x fastest) between their points.
///
/// Point-data semantics: the value at a grid point is that point's scalar; between points it
/// is interpolated along x, then y, then z. An axis with one point has that value across the
/// whole tolerance. A position further than the tolerance (in point spacings) outside the
/// outermost points, or a NaN position, is outside: the sample functions return false.
/// Within the tolerance the edge value is used (the resampling filters pass 0.5: the voxels'
/// own extent). A sample whose cell (the up to 8 points around it) holds a NaN or infinite
/// scalar is not finite, even where that point's weight is 0; callers decide what that means
/// (the ray caster skips it).
///
/// Differences between neighbours are taken in @a Difference: double by default; the CPU
/// ray caster keeps float (TrilinearSampler<float, float>), as it always has.
template <typename T, typename Difference = double>
class TrilinearSampler
{
public:
  /// Rounding slack at the outermost points.
  static constexpr double DefaultTolerance = 1e-9;

  TrilinearSampler() = default;
  TrilinearSampler(const T* values, const ImageGrid& grid)
    : Values(values)
    , Grid(grid)
  {
  }

  const ImageGrid& GetGrid() const { return this->Grid; }
  const T* GetValues() const { return this->Values; }

  /// The value at continuous index @a index; false (and @a value untouched) outside.
  bool SampleAtIndex(
    const double index[3], double& value, double tolerance = DefaultTolerance) const
  {
    const int* dims = this->Grid.Dimensions;
    long long step[3] = { 1, dims[0], static_cast<long long>(dims[0]) * dims[1] };
    double f[3];
    long long offset = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double x = index[a];
      const int last = dims[a] - 1;
      if (!(x >= -tolerance && x <= last + tolerance)) // also false for NaN
      {
        return false;
      }
      if (last == 0)
      {
        f[a] = 0.0;
        step[a] = 0;
        continue;
      }
      const long long i0 =
        std::min(static_cast<long long>(std::max(x, 0.0)), static_cast<long long>(last - 1));
      f[a] = std::min(std::max(x - i0, 0.0), 1.0);
      offset += i0 * step[a];
    }
    const T* v = this->Values + offset;
    const long long sx = step[0], sy = step[1], sz = step[2];
    const auto lerp = [](T a, T b, double t)
    {
      return static_cast<double>(a) +
        t * static_cast<double>(static_cast<Difference>(b) - static_cast<Difference>(a));
    };
    const double c00 = lerp(v[0], v[sx], f[0]);
    const double c10 = lerp(v[sy], v[sy + sx], f[0]);
    const double c01 = lerp(v[sz], v[sz + sx], f[0]);
    const double c11 = lerp(v[sz + sy], v[sz + sy + sx], f[0]);
    const double c0 = c00 + f[1] * (c10 - c00);
    const double c1 = c01 + f[1] * (c11 - c01);
    value = c0 + f[2] * (c1 - c0);
    return true;
  }

  /// The value at world point @a world; false (and @a value untouched) outside.
  bool SampleAtWorld(
    const double world[3], double& value, double tolerance = DefaultTolerance) const
  {
    double index[3];
    this->Grid.ToIndex(world, index);
    return this->SampleAtIndex(index, value, tolerance);
  }

private:
  const T* Values = nullptr;
  ImageGrid Grid;
};

} // namespace dualvis

#endif
