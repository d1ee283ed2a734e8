// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Rasterising RT structure contours (dualvis::RasterizeStructures, scanlines) against the
// point test at every voxel centre (ContourStack::Inside, the rule as stated), on a body-sized
// outline (an ellipse of 720 points per plane, 2 mm planes) and a small GTV; medians of
// several runs, ratios within one run. Usage: BenchmarkContourRasterizer [runs] [n]
// (grid n x n x 0.3 n at 500 / n mm in plane, 2 mm slices; default 5 runs, n = 256; the point
// test runs on that grid only up to n = 256, it is too slow beyond).
#include "dualvis/ContourRasterizer.h"
#include "dualvis/ContourStack.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

template <typename F>
double Seconds(F&& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

dualvis::Structure Ellipse(double rx, double ry, double cx, int planes, int points)
{
  dualvis::Structure s;
  for (int k = 0; k < planes; ++k)
  {
    dualvis::Contour c;
    const double z = 2.0 * k;
    for (int p = 0; p < points; ++p)
    {
      const double a = 2.0 * 3.14159265358979 * p / points;
      c.Points.insert(c.Points.end(), { cx + rx * std::cos(a), ry * std::sin(a), z });
    }
    s.Contours.push_back(c);
  }
  return s;
}
} // namespace

int main(int argc, char* argv[])
{
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int n = argc > 2 ? std::max(16, std::atoi(argv[2])) : 256;
  const int nz = std::max(2, (3 * n) / 10);
  const double h = 500.0 / n;
  const int dims[3] = { n, n, nz };
  const double origin[3] = { -250.0 + 0.5 * h, -250.0 + 0.5 * h, 0.0 };
  const double spacing[3] = { h, h, 2.0 }, identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  dualvis::ImageGrid grid;
  dualvis::ImageGrid::FromGeometry(dims, origin, spacing, identity, grid);
  const std::vector<dualvis::Structure> structures = { Ellipse(175, 125, 0, nz, 720),
    Ellipse(30, 25, 60, nz / 3, 320) };

  std::vector<double> scan, point;
  std::vector<uint16_t> labels;
  std::size_t voxels = 0, pointVoxels = 0;
  for (int r = 0; r < runs; ++r)
  {
    scan.push_back(Seconds(
      [&]
      {
        const auto result = dualvis::RasterizeStructures(structures, grid, labels);
        voxels = result[0].Voxels + result[0].OverlapVoxels;
      }));
    if (n <= 256)
    {
      point.push_back(Seconds(
        [&]
        {
          const dualvis::ContourStack body(structures[0], 2.0);
          pointVoxels = 0;
          for (int k = 0; k < nz; ++k)
            for (int j = 0; j < n; ++j)
              for (int i = 0; i < n; ++i)
              {
                const double index[3] = { double(i), double(j), double(k) };
                double w[3];
                grid.ToWorld(index, w);
                pointVoxels += body.Inside(w);
              }
        }));
    }
  }
  std::printf("grid %d x %d x %d (%.3f mm, 2 mm slices), body outline 720 points x %d planes, "
              "GTV 320 points x %d planes; %d runs, medians\n",
    n, n, nz, h, nz, nz / 3, runs);
  std::printf("scanlines (RasterizeStructures, both ROIs): %.4f s, body %zu voxels (with those the "
              "GTV took)\n",
    Median(scan), voxels);
  if (!point.empty())
  {
    std::printf("point test at every centre (body only): %.4f s, %zu voxels; scanlines / point "
                "test = %.4f\n",
      Median(point), pointVoxels, Median(scan) / Median(point));
  }
  return 0;
}
