// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/ContourStack.h"

#include <algorithm>
#include <cmath>

namespace dualvis
{
namespace
{
// Contours whose offsets differ by less than this share a plane (mm).
constexpr double PlaneTolerance = 0.05;
// cos(0.8 degrees): contours less parallel than this to the stack's normal are left out.
constexpr double ParallelCosine = 0.9999;
// A gap over this many median gaps is a break in the ROI, not a missing slice's worth.
constexpr double BreakFactor = 1.5;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

bool Normalize(double v[3])
{
  const double n = std::sqrt(Dot(v, v));
  if (!(n > 0.0) || !std::isfinite(n))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    v[a] /= n;
  }
  return true;
}

// Crossing-number test of (u, v) against one polygon (u0, v0, u1, v1 ...): half-open in v,
// so a point on a shared edge belongs to exactly one of two neighbouring polygons.
bool Crosses(const std::vector<double>& polygon, double u, double v)
{
  bool inside = false;
  const std::size_t n = polygon.size() / 2;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const double ui = polygon[2 * i], vi = polygon[2 * i + 1];
    const double uj = polygon[2 * j], vj = polygon[2 * j + 1];
    if ((vi > v) != (vj > v) && u < ui + (v - vi) * (uj - ui) / (vj - vi))
    {
      inside = !inside;
    }
  }
  return inside;
}

double ShoelaceArea(const std::vector<double>& polygon)
{
  double twice = 0.0;
  const std::size_t n = polygon.size() / 2;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    twice += polygon[2 * j] * polygon[2 * i + 1] - polygon[2 * i] * polygon[2 * j + 1];
  }
  return 0.5 * std::abs(twice);
}

struct PlacedContour
{
  double Offset;
  const Contour* Source;
};
} // namespace

void ContourStack::NewellNormal(const std::vector<double>& p, double normal[3])
{
  normal[0] = normal[1] = normal[2] = 0.0;
  const std::size_t n = p.size() / 3;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* a = &p[3 * i];
    const double* b = &p[3 * ((i + 1) % n)];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
}

ContourStack::ContourStack(const Structure& structure, double fallbackGap)
  : FallbackGap(fallbackGap > 0.0 ? fallbackGap : 1.0)
{
  // The normal: the first usable closed contour's; the others must be parallel to it.
  std::vector<PlacedContour> placed;
  bool haveNormal = false;
  for (const Contour& contour : structure.Contours)
  {
    if (contour.Type == ContourType::Point)
    {
      ++this->Count.Points;
      continue;
    }
    if (contour.Type != ContourType::ClosedPlanar)
    {
      ++this->Count.Open;
      continue;
    }
    double n[3];
    NewellNormal(contour.Points, n);
    if (contour.NumberOfPoints() < 3 || !Normalize(n))
    {
      ++this->Count.Degenerate;
      continue;
    }
    if (!haveNormal)
    {
      std::copy(n, n + 3, this->Normal);
      // Make the normal point along +x, +y or +z, whichever it is closest to, so that planes
      // sort head to foot the way the slices do, whatever the first contour's winding.
      const double* m = this->Normal;
      const int axis = std::abs(m[0]) > std::abs(m[1]) ? (std::abs(m[0]) > std::abs(m[2]) ? 0 : 2)
                                                       : (std::abs(m[1]) > std::abs(m[2]) ? 1 : 2);
      if (m[axis] < 0.0)
      {
        for (double& c : this->Normal)
        {
          c = -c;
        }
      }
      haveNormal = true;
    }
    else if (std::abs(Dot(n, this->Normal)) < ParallelCosine)
    {
      ++this->Count.NotParallel;
      continue;
    }
    // The offset of the plane: the mean of the points' offsets.
    double offset = 0.0;
    for (std::size_t i = 0; i < contour.NumberOfPoints(); ++i)
    {
      offset += Dot(&contour.Points[3 * i], this->Normal);
    }
    placed.push_back({ offset / static_cast<double>(contour.NumberOfPoints()), &contour });
    ++this->Count.ClosedPlanar;
  }
  if (placed.empty())
  {
    return;
  }

  // In-plane axes: U along the world axis least aligned with the normal, made orthogonal.
  const double* m = this->Normal;
  double seed[3] = { 0.0, 0.0, 0.0 };
  const int least = std::abs(m[0]) < std::abs(m[1]) ? (std::abs(m[0]) < std::abs(m[2]) ? 0 : 2)
                                                    : (std::abs(m[1]) < std::abs(m[2]) ? 1 : 2);
  seed[least] = 1.0;
  Cross(seed, this->Normal, this->V);
  Normalize(this->V);
  Cross(this->V, this->Normal, this->U);
  Normalize(this->U);

  std::stable_sort(placed.begin(), placed.end(),
    [](const PlacedContour& a, const PlacedContour& b) { return a.Offset < b.Offset; });
  for (const PlacedContour& c : placed)
  {
    if (this->Planes.empty() || c.Offset - this->Planes.back().Offset > PlaneTolerance)
    {
      this->Planes.emplace_back();
      this->Planes.back().Offset = c.Offset;
    }
    Plane& plane = this->Planes.back();
    std::vector<double> polygon;
    std::vector<double> bounds = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
    const std::vector<double>& p = c.Source->Points;
    for (std::size_t i = 0; i < c.Source->NumberOfPoints(); ++i)
    {
      const double u = Dot(&p[3 * i], this->U);
      const double v = Dot(&p[3 * i], this->V);
      polygon.push_back(u);
      polygon.push_back(v);
      bounds[0] = std::min(bounds[0], u);
      bounds[1] = std::max(bounds[1], u);
      bounds[2] = std::min(bounds[2], v);
      bounds[3] = std::max(bounds[3], v);
    }
    plane.Polygons.push_back(std::move(polygon));
    plane.Bounds.push_back(std::move(bounds));
  }

  // Even-odd area: a polygon enclosed by an odd number of the plane's others is a hole.
  for (Plane& plane : this->Planes)
  {
    for (std::size_t i = 0; i < plane.Polygons.size(); ++i)
    {
      const std::vector<double>& polygon = plane.Polygons[i];
      int enclosing = 0;
      for (std::size_t j = 0; j < plane.Polygons.size(); ++j)
      {
        enclosing += j != i && Crosses(plane.Polygons[j], polygon[0], polygon[1]) ? 1 : 0;
      }
      plane.Area += (enclosing % 2 ? -1.0 : 1.0) * ShoelaceArea(polygon);
    }
  }

  std::vector<double> gaps;
  for (std::size_t k = 1; k < this->Planes.size(); ++k)
  {
    gaps.push_back(this->Planes[k].Offset - this->Planes[k - 1].Offset);
  }
  if (!gaps.empty())
  {
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    this->MedianGap = gaps[gaps.size() / 2];
  }
  this->ComputeSlabs();
}

void ContourStack::SetFallbackGap(double gap)
{
  if (gap > 0.0 && std::isfinite(gap))
  {
    this->FallbackGap = gap;
    this->ComputeSlabs();
  }
}

void ContourStack::ComputeSlabs()
{
  const double typical = this->Planes.size() > 1 ? this->MedianGap : this->FallbackGap;
  for (std::size_t k = 0; k < this->Planes.size(); ++k)
  {
    Plane& plane = this->Planes[k];
    const auto half = [typical](double gap)
    { return gap > BreakFactor * typical ? 0.5 * typical : 0.5 * gap; };
    plane.Below = k > 0 ? half(plane.Offset - this->Planes[k - 1].Offset) : 0.5 * typical;
    plane.Above =
      k + 1 < this->Planes.size() ? half(this->Planes[k + 1].Offset - plane.Offset) : 0.5 * typical;
  }
}

int ContourStack::PlaneAt(const double world[3]) const
{
  return this->PlaneAtOffset(Dot(world, this->Normal));
}

int ContourStack::PlaneAtOffset(double s) const
{
  // The last plane whose slab starts at or below s; slabs are sorted and do not overlap.
  const auto after = std::upper_bound(this->Planes.begin(), this->Planes.end(), s,
    [](double value, const Plane& plane) { return value < plane.Offset - plane.Below; });
  if (after == this->Planes.begin())
  {
    return -1;
  }
  const Plane& plane = *(after - 1);
  return s < plane.Offset + plane.Above ? static_cast<int>(after - 1 - this->Planes.begin()) : -1;
}

bool ContourStack::InsidePlane(int index, const double world[3]) const
{
  const Plane& plane = this->Planes[static_cast<std::size_t>(index)];
  const double u = Dot(world, this->U);
  const double v = Dot(world, this->V);
  bool inside = false;
  for (std::size_t i = 0; i < plane.Polygons.size(); ++i)
  {
    const std::vector<double>& b = plane.Bounds[i];
    if (u >= b[0] && u <= b[1] && v >= b[2] && v <= b[3] && Crosses(plane.Polygons[i], u, v))
    {
      inside = !inside;
    }
  }
  return inside;
}

void ContourStack::InsideAlongLine(int index, const double origin[3], const double step[3],
  int first, int last, std::vector<unsigned char>& inside) const
{
  inside.assign(static_cast<std::size_t>(std::max(0, last - first + 1)), 0);
  const Plane& plane = this->Planes[static_cast<std::size_t>(index)];
  const double au = Dot(origin, this->U), av = Dot(origin, this->V);
  const double du = Dot(step, this->U), dv = Dot(step, this->V);
  const double length2 = du * du + dv * dv;
  if (!(length2 > 1e-24 * Dot(step, step)))
  {
    // The line runs along the normal: every point projects to the same place.
    double p[3];
    for (int a = 0; a < 3; ++a)
    {
      p[a] = origin[a] + first * step[a];
    }
    std::fill(inside.begin(), inside.end(), this->InsidePlane(index, p) ? 1 : 0);
    return;
  }
  // Where the line A + t D crosses the edges: an edge crosses where its ends lie on strictly
  // different sides (the same half-open rule as the point test, so a vertex touching the
  // line counts twice or not at all).
  std::vector<double> crossings;
  for (const std::vector<double>& polygon : plane.Polygons)
  {
    const std::size_t n = polygon.size() / 2;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    {
      const double ua = polygon[2 * j] - au, va = polygon[2 * j + 1] - av;
      const double ub = polygon[2 * i] - au, vb = polygon[2 * i + 1] - av;
      const double sa = du * va - dv * ua, sb = du * vb - dv * ub;
      if ((sa > 0.0) != (sb > 0.0))
      {
        const double f = sa / (sa - sb);
        const double u = ua + f * (ub - ua), v = va + f * (vb - va);
        crossings.push_back((u * du + v * dv) / length2);
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());
  std::size_t before = 0; // crossings at parameters below the point's
  for (int i = first; i <= last; ++i)
  {
    while (before < crossings.size() && crossings[before] < i)
    {
      ++before;
    }
    inside[static_cast<std::size_t>(i - first)] = before % 2 ? 1 : 0;
  }
}

double ContourStack::Volume() const
{
  double volume = 0.0;
  for (const Plane& plane : this->Planes)
  {
    volume += plane.Area * (plane.Below + plane.Above);
  }
  return volume;
}

} // namespace dualvis
