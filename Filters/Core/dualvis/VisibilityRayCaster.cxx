// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/VisibilityRayCaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dualvis
{
namespace
{
// The point m * (x, y, z, 1), divided by its w.
void Unproject(const double m[16], double x, double y, double z, double p[3])
{
  double h[4];
  for (int r = 0; r < 4; ++r)
  {
    h[r] = x * m[4 * r] + y * m[4 * r + 1] + z * m[4 * r + 2] + m[4 * r + 3];
  }
  for (int r = 0; r < 3; ++r)
  {
    p[r] = h[r] / h[3];
  }
}
} // namespace

Ray PixelRay(const double ndcToWorld[16], int column, int row, int width, int height)
{
  const double x = 2.0 * (column + 0.5) / width - 1.0;
  const double y = 2.0 * (row + 0.5) / height - 1.0;
  double farPoint[3];
  Ray ray;
  Unproject(ndcToWorld, x, y, -1.0, ray.Origin);
  Unproject(ndcToWorld, x, y, 1.0, farPoint);
  for (int a = 0; a < 3; ++a)
  {
    ray.Direction[a] = farPoint[a] - ray.Origin[a];
  }
  const double* d = ray.Direction;
  ray.Length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& c : ray.Direction)
  {
    c /= ray.Length;
  }
  return ray;
}

bool VisibilityRayCaster::AddVolume(const RayCastVolume& volume)
{
  if (this->GetNumberOfVolumes() >= MaximumNumberOfVolumes)
  {
    return false;
  }
  this->Volumes.push_back(volume);
  return true;
}

bool VisibilityRayCaster::AddClipPlane(const double origin[3], const double normal[3])
{
  ClipPlane plane;
  std::copy_n(origin, 3, plane.Origin);
  std::copy_n(normal, 3, plane.Normal);
  double* n = plane.Normal;
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (length == 0.0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    n[a] /= length;
  }
  this->ClipPlanes.push_back(plane);
  return true;
}

RayResult VisibilityRayCaster::Cast(const Ray& ray, VisibilityHistogram* histograms) const
{
  const double* o = ray.Origin;
  const double* d = ray.Direction;

  // The ray enters the union of the volumes' point bounds and leaves it, within its length.
  double tEnter = std::numeric_limits<double>::infinity();
  double tExit = -tEnter;
  for (const RayCastVolume& v : this->Volumes)
  {
    double t0, t1;
    if (v.Sampler.GetGrid().RayInterval(o, d, t0, t1))
    {
      tEnter = std::min(tEnter, t0);
      tExit = std::max(tExit, t1);
    }
  }
  tEnter = std::max(tEnter, 0.0);
  tExit = std::min(tExit, ray.Length);
  for (const ClipPlane& plane : this->ClipPlanes) // keep n . (p - o) >= 0
  {
    const double* n = plane.Normal;
    const double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    const double dist = (o[0] - plane.Origin[0]) * n[0] + (o[1] - plane.Origin[1]) * n[1] +
      (o[2] - plane.Origin[2]) * n[2];
    if (std::abs(dn) < 1e-12)
    {
      if (dist < 0.0)
      {
        tExit = -1.0;
      }
      continue;
    }
    const double t = -dist / dn;
    if (dn > 0.0)
    {
      tEnter = std::max(tEnter, t);
    }
    else
    {
      tExit = std::min(tExit, t);
    }
  }

  RayResult result;
  if (!(tEnter <= tExit))
  {
    return result;
  }
  const std::size_t nv = this->Volumes.size();
  double idx[MaximumNumberOfVolumes][3], didx[MaximumNumberOfVolumes][3];
  const double start[3] = { o[0] + tEnter * d[0], o[1] + tEnter * d[1], o[2] + tEnter * d[2] };
  for (std::size_t m = 0; m < nv; ++m)
  {
    this->Volumes[m].Sampler.GetGrid().ToIndex(start, idx[m]);
    this->Volumes[m].Sampler.GetGrid().DirectionToIndex(d, didx[m]);
  }

  RayAlpha alpha;
  // As VTK's ray caster (jittering off): the first sample is one step past the entry, the
  // last one at or before the exit (a small tolerance keeps one on the exit face).
  const auto steps =
    static_cast<long long>(std::floor((tExit - tEnter) / this->SampleDistance + 1e-6));
  for (long long k = 1; k <= steps; ++k)
  {
    const double t = k * this->SampleDistance;
    bool counted = !this->ROI.Enabled;
    bool roiTested = false;
    for (std::size_t m = 0; m < nv; ++m) // first volume, then second, at each position
    {
      const RayCastVolume& v = this->Volumes[m];
      const double at[3] = { idx[m][0] + t * didx[m][0], idx[m][1] + t * didx[m][1],
        idx[m][2] + t * didx[m][2] };
      double scalar;
      if (!v.Sampler.SampleAtIndex(at, scalar) || !std::isfinite(scalar))
      {
        continue; // outside this volume, or touching NaN or +-inf: not a usable sample
      }
      int ti;
      double tf;
      v.TransferFunction.Locate(scalar, ti, tf);
      const double a = v.TransferFunction.OpacityAt(ti, tf);
      if (a <= 0.0)
      {
        continue;
      }
      const double visibility = alpha.Composite(a); // a * (1 - A)
      double color[3];
      v.TransferFunction.ColorAt(ti, tf, color);
      for (int c = 0; c < 3; ++c)
      {
        result.Color[c] += visibility * color[c];
      }
      if (!roiTested && this->ROI.Enabled)
      {
        roiTested = true;
        const double tw = tEnter + t;
        const double p[3] = { o[0] + tw * d[0], o[1] + tw * d[1], o[2] + tw * d[2] };
        counted = !this->ROI.Empty && this->ROI.Contains(p);
      }
      if (counted)
      {
        histograms[m].Add(v.Binning.Bin(scalar), visibility); // VH_m[bin(s)] += visibility
      }
    }
    if (this->EarlyRayTermination && alpha.IsOpaque())
    {
      break;
    }
  }
  result.Alpha = alpha.Value();
  return result;
}

} // namespace dualvis
