// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to DualVisibility::IO: sampling one image at the grid points of another, in world
// coordinates (origin, spacing and direction matrix of both), with trilinear interpolation.
#ifndef dualvisImageSampling_h
#define dualvisImageSampling_h

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>

#include <cmath>

namespace dualvis
{

/// Continuous index in the sampled image (relative to its extent's first point) of a grid
/// point of the target image (relative to the target's extent), as q = A * ijk + b.
struct IndexMap
{
  double A[3][3];
  double b[3];

  void Apply(double i, double j, double k, double q[3]) const
  {
    for (int r = 0; r < 3; ++r)
    {
      q[r] = this->A[r][0] * i + this->A[r][1] * j + this->A[r][2] * k + this->b[r];
    }
  }
};

/// The map from @a target's grid to @a sampled's grid. False if @a sampled's direction
/// matrix cannot be inverted or a spacing is zero.
inline bool MakeIndexMap(vtkImageData* target, vtkImageData* sampled, IndexMap& map)
{
  // world = O + D * diag(S) * (e + ijk), e = the extent's first index.
  const double* so = target->GetSpacing();
  const double* oo = target->GetOrigin();
  const double* st = sampled->GetSpacing();
  const double* ot = sampled->GetOrigin();
  const int* eo = target->GetExtent();
  const int* et = sampled->GetExtent();
  vtkNew<vtkMatrix3x3> inverse;
  inverse->DeepCopy(sampled->GetDirectionMatrix());
  if (std::abs(inverse->Determinant()) < 1e-12)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::abs(st[a]) > 0.0))
    {
      return false;
    }
  }
  inverse->Invert();
  vtkMatrix3x3* d = target->GetDirectionMatrix();
  double firstWorld[3];
  for (int r = 0; r < 3; ++r)
  {
    firstWorld[r] = oo[r];
    for (int c = 0; c < 3; ++c)
    {
      firstWorld[r] += d->GetElement(r, c) * so[c] * eo[2 * c];
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double m = 0.0; // (D_t^-1 D_o)[r][c]
      for (int x = 0; x < 3; ++x)
      {
        m += inverse->GetElement(r, x) * d->GetElement(x, c);
      }
      map.A[r][c] = m * so[c] / st[r];
    }
    double v = 0.0;
    for (int x = 0; x < 3; ++x)
    {
      v += inverse->GetElement(r, x) * (firstWorld[x] - ot[x]);
    }
    map.b[r] = v / st[r] - et[2 * r];
  }
  return true;
}

/// Trilinear interpolation of @a data (dims points, x fastest) at continuous index @a q.
/// Points further than @a tolerance (in voxels) outside the grid give @a outside.
template <typename T>
double SampleTrilinear(
  const T* data, const int dims[3], const double q[3], double outside, double tolerance = 1e-6)
{
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double last = static_cast<double>(dims[a] - 1);
    if (q[a] < -tolerance || q[a] > last + tolerance)
    {
      return outside;
    }
    const double c = q[a] < 0.0 ? 0.0 : (q[a] > last ? last : q[a]);
    int i = static_cast<int>(std::floor(c));
    if (i > dims[a] - 2)
    {
      i = dims[a] - 2;
    }
    if (i < 0)
    {
      i = 0;
    }
    i0[a] = i;
    f[a] = dims[a] > 1 ? c - i : 0.0;
  }
  const long long nx = dims[0], nxy = static_cast<long long>(dims[0]) * dims[1];
  const long long sx = dims[0] > 1 ? 1 : 0, sy = dims[1] > 1 ? nx : 0, sz = dims[2] > 1 ? nxy : 0;
  const long long base = i0[0] + nx * i0[1] + nxy * i0[2];
  const double c000 = static_cast<double>(data[base]);
  const double c100 = static_cast<double>(data[base + sx]);
  const double c010 = static_cast<double>(data[base + sy]);
  const double c110 = static_cast<double>(data[base + sx + sy]);
  const double c001 = static_cast<double>(data[base + sz]);
  const double c101 = static_cast<double>(data[base + sx + sz]);
  const double c011 = static_cast<double>(data[base + sy + sz]);
  const double c111 = static_cast<double>(data[base + sx + sy + sz]);
  const double c00 = c000 + f[0] * (c100 - c000);
  const double c10 = c010 + f[0] * (c110 - c010);
  const double c01 = c001 + f[0] * (c101 - c001);
  const double c11 = c011 + f[0] * (c111 - c011);
  const double c0 = c00 + f[1] * (c10 - c00);
  const double c1 = c01 + f[1] * (c11 - c01);
  return c0 + f[2] * (c1 - c0);
}

} // namespace dualvis

#endif
