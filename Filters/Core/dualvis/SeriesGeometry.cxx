// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/SeriesGeometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace dualvis
{
namespace dicom
{
namespace
{
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
} // namespace

SeriesGeometry ComputeSeriesGeometry(
  const std::vector<SliceHeader>& slices, double positionTolerance)
{
  SeriesGeometry g;
  if (slices.empty())
  {
    g.Error = "no slices";
    return g;
  }
  const SliceHeader& first = slices.front();
  for (const SliceHeader& s : slices)
  {
    if (!s.HasPosition)
    {
      g.Error = "ImagePositionPatient (0020,0032) is missing in '" + s.FileName + "'";
      return g;
    }
    if (!s.HasOrientation)
    {
      g.Error = "ImageOrientationPatient (0020,0037) is missing in '" + s.FileName + "'";
      return g;
    }
    if (!s.HasPixelSpacing)
    {
      g.Error = "PixelSpacing (0028,0030) is missing in '" + s.FileName + "'";
      return g;
    }
    if (s.Rows != first.Rows || s.Columns != first.Columns)
    {
      g.Error = "slices differ in size: '" + s.FileName + "' is " + std::to_string(s.Columns) +
        " x " + std::to_string(s.Rows) + ", '" + first.FileName + "' " +
        std::to_string(first.Columns) + " x " + std::to_string(first.Rows);
      return g;
    }
    for (int a = 0; a < 6; ++a)
    {
      if (std::abs(s.Orientation[a] - first.Orientation[a]) > 1e-4)
      {
        g.Error = "slices differ in ImageOrientationPatient: '" + s.FileName + "' and '" +
          first.FileName + "'";
        return g;
      }
    }
    for (int a = 0; a < 2; ++a)
    {
      if (std::abs(s.PixelSpacing[a] - first.PixelSpacing[a]) > 1e-4 * first.PixelSpacing[a])
      {
        g.Error =
          "slices differ in PixelSpacing: '" + s.FileName + "' and '" + first.FileName + "'";
        return g;
      }
    }
  }
  if (!(first.PixelSpacing[0] > 0.0) || !(first.PixelSpacing[1] > 0.0))
  {
    g.Error = "PixelSpacing (0028,0030) is not positive in '" + first.FileName + "'";
    return g;
  }

  // Axes: i along the row direction (columns increase), j along the column direction, k the
  // normal r x c.
  double r[3] = { first.Orientation[0], first.Orientation[1], first.Orientation[2] };
  double c[3] = { first.Orientation[3], first.Orientation[4], first.Orientation[5] };
  const double nr = std::sqrt(Dot(r, r)), nc = std::sqrt(Dot(c, c));
  if (std::abs(nr - 1.0) > 1e-3 || std::abs(nc - 1.0) > 1e-3 || std::abs(Dot(r, c)) > 1e-3)
  {
    g.Error = "ImageOrientationPatient (0020,0037) of '" + first.FileName +
      "' is not two orthogonal unit vectors";
    return g;
  }
  for (int a = 0; a < 3; ++a)
  {
    r[a] /= nr;
    c[a] /= nc;
  }
  const double n[3] = { r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2],
    r[0] * c[1] - r[1] * c[0] };

  const std::size_t count = slices.size();
  std::vector<double> s(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    s[i] = Dot(n, slices[i].Position);
  }
  g.Order.resize(count);
  std::iota(g.Order.begin(), g.Order.end(), std::size_t(0));
  std::stable_sort(
    g.Order.begin(), g.Order.end(), [&s](std::size_t a, std::size_t b) { return s[a] < s[b]; });
  g.Positions.resize(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    g.Positions[k] = s[g.Order[k]];
  }

  const SliceHeader& base = slices[g.Order[0]];
  const double pixel = std::min(first.PixelSpacing[0], first.PixelSpacing[1]);
  for (std::size_t k = 1; k < count; ++k)
  {
    const SliceHeader& slice = slices[g.Order[k]];
    double d[3];
    for (int a = 0; a < 3; ++a)
    {
      d[a] = slice.Position[a] - base.Position[a];
    }
    const double along = Dot(d, n);
    double side = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      side += (d[a] - along * n[a]) * (d[a] - along * n[a]);
    }
    side = std::sqrt(side);
    if (side > std::max(0.01, 0.05 * pixel))
    {
      g.Error = "slice positions are not along the slice normal: '" + slice.FileName + "' is " +
        std::to_string(side) + " mm off the normal through the first slice (gantry tilt? " +
        "GantryDetectorTilt (0018,1120) = '" + slice.GantryDetectorTilt +
        "'); tilted or sheared series are not supported";
      return g;
    }
  }

  for (int a = 0; a < 3; ++a)
  {
    g.Origin[a] = base.Position[a];
    g.Direction[3 * a + 0] = r[a];
    g.Direction[3 * a + 1] = c[a];
    g.Direction[3 * a + 2] = n[a];
  }
  g.Dimensions[0] = first.Columns;
  g.Dimensions[1] = first.Rows;
  g.Dimensions[2] = static_cast<int>(count);
  g.Spacing[0] = first.PixelSpacing[1]; // between columns
  g.Spacing[1] = first.PixelSpacing[0]; // between rows

  if (count == 1)
  {
    g.Spacing[2] = first.SliceThickness > 0.0 ? first.SliceThickness : 1.0;
    g.Warning = "a single slice: its thickness (" + std::to_string(g.Spacing[2]) +
      " mm) is used as the slice spacing";
    return g;
  }

  std::vector<double> gaps(count - 1);
  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    gaps[k] = g.Positions[k + 1] - g.Positions[k];
  }
  std::vector<double> sorted = gaps;
  std::sort(sorted.begin(), sorted.end());
  g.GapMin = sorted.front();
  g.GapMax = sorted.back();
  g.GapMedian = sorted[sorted.size() / 2];
  g.GapMean = (g.Positions.back() - g.Positions.front()) / static_cast<double>(count - 1);

  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    if (gaps[k] <= 1e-3 * std::max(g.GapMedian, 1e-3))
    {
      g.Error = "two slices lie at the same position " + std::to_string(g.Positions[k]) +
        " mm along the normal ('" + slices[g.Order[k]].FileName + "' and '" +
        slices[g.Order[k + 1]].FileName +
        "'): a dynamic, multi-phase or duplicated series is not supported; select one series "
        "or one time frame";
      return g;
    }
  }
  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    if (gaps[k] > 1.5 * g.GapMedian)
    {
      const long missing = std::lround(gaps[k] / g.GapMedian) - 1;
      g.Error = "missing slices: a gap of " + std::to_string(gaps[k]) + " mm between '" +
        slices[g.Order[k]].FileName + "' and '" + slices[g.Order[k + 1]].FileName +
        "' (the median gap is " + std::to_string(g.GapMedian) + " mm; about " +
        std::to_string(std::max(missing, 1L)) + " slice(s) missing)";
      return g;
    }
  }

  g.Spacing[2] = g.GapMean;
  for (std::size_t k = 0; k < count; ++k)
  {
    const double uniform = g.Positions.front() + static_cast<double>(k) * g.GapMean;
    g.MaxPositionDeviation = std::max(g.MaxPositionDeviation, std::abs(g.Positions[k] - uniform));
  }
  // What matters is where the slices end up: the volume puts slice k at k x the mean gap,
  // so the warning waits until some slice lands more than positionTolerance x the mean gap
  // from its recorded position, not for gaps that merely differ. A whole-body PET is
  // reconstructed bed position by bed position, and each bed's first plane position is
  // written to 0.1 mm: STS_001's gaps are exactly 3.27 mm within a bed and 3.19 or 3.29 mm
  // at the five bed boundaries (3 % of the gap), which leaves every slice within 0.04 mm
  // (1.2 % of a gap, under a hundredth of a PET voxel's 4.7 mm) of the uniform grid. That is
  // normal and not worth a message on every load; the figures stay in the field data.
  if (g.MaxPositionDeviation > positionTolerance * g.GapMean)
  {
    std::ostringstream w;
    w << "uneven slice spacing: gaps between slice positions range from " << g.GapMin << " to "
      << g.GapMax << " mm; the volume uses the mean gap " << g.GapMean
      << " mm, so slices are placed up to " << g.MaxPositionDeviation << " mm ("
      << 100.0 * g.MaxPositionDeviation / g.GapMean
      << " % of the mean gap) from their recorded positions (field data SliceGapMin, "
         "SliceGapMax, SlicePositionMaxDeviation, SlicePositions)";
    g.Warning = w.str();
  }
  return g;
}

} // namespace dicom
} // namespace dualvis
