// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The one trilinear sampler (dualvis/TrilinearSampler.h) and the grid geometry it samples in
// (dualvis/ImageGrid.h), on small grids whose values are known functions of the position.
#include "dualvis/ImageGrid.h"
#include "dualvis/TrilinearSampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace dualvis;

namespace
{
const double Identity3[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

ImageGrid MakeGrid(int nx, int ny, int nz, const double origin[3] = nullptr,
  const double spacing[3] = nullptr, const double direction[9] = Identity3)
{
  const int dims[3] = { nx, ny, nz };
  const double zero[3] = { 0, 0, 0 }, one[3] = { 1, 1, 1 };
  ImageGrid grid;
  EXPECT_TRUE(ImageGrid::FromGeometry(
    dims, origin ? origin : zero, spacing ? spacing : one, direction, grid));
  return grid;
}

// Values f(i, j, k) on the points of a grid, x fastest.
template <typename T, typename F>
std::vector<T> Fill(const ImageGrid& grid, F f)
{
  const int* d = grid.Dimensions;
  std::vector<T> values;
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        values.push_back(static_cast<T>(f(i, j, k)));
      }
    }
  }
  return values;
}

double At(const TrilinearSampler<float>& s, double i, double j, double k)
{
  const double q[3] = { i, j, k };
  double value = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(s.SampleAtIndex(q, value)) << i << " " << j << " " << k;
  return value;
}
} // namespace

TEST(TrilinearSampler, ExactAtGridPoints)
{
  // Point-data semantics: at a point the sample is that point's scalar, of any type.
  const ImageGrid grid = MakeGrid(4, 3, 2);
  const auto f = [](int i, int j, int k) { return 100 * i + 10 * j + k - 150; };
  const std::vector<float> floats = Fill<float>(grid, f);
  const std::vector<std::int16_t> shorts = Fill<std::int16_t>(grid, f);
  const std::vector<double> doubles = Fill<double>(grid, f);
  const TrilinearSampler<float> sf(floats.data(), grid);
  const TrilinearSampler<std::int16_t> ss(shorts.data(), grid);
  const TrilinearSampler<double> sd(doubles.data(), grid);
  for (int k = 0; k < 2; ++k)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        const double q[3] = { double(i), double(j), double(k) };
        double a, b, c;
        ASSERT_TRUE(sf.SampleAtIndex(q, a) && ss.SampleAtIndex(q, b) && sd.SampleAtIndex(q, c));
        EXPECT_EQ(a, f(i, j, k));
        EXPECT_EQ(b, f(i, j, k));
        EXPECT_EQ(c, f(i, j, k));
      }
    }
  }
}

TEST(TrilinearSampler, LinearBetweenPoints)
{
  // Halfway between two points: their mean. Trilinear interpolation reproduces any function
  // that is linear along each axis, products i * j * k included.
  const ImageGrid grid = MakeGrid(3, 3, 3);
  const std::vector<float> edge = Fill<float>(grid, [](int i, int, int) { return i == 0 ? 2 : 6; });
  const TrilinearSampler<float> e(edge.data(), grid);
  EXPECT_EQ(At(e, 0.5, 1, 1), 4.0);
  EXPECT_EQ(At(e, 0.25, 0, 2), 3.0);

  const std::vector<float> product =
    Fill<float>(grid, [](int i, int j, int k) { return i * j * k; });
  const TrilinearSampler<float> p(product.data(), grid);
  EXPECT_NEAR(At(p, 0.5, 0.5, 0.5), 0.125, 1e-12);
  EXPECT_NEAR(At(p, 1.25, 1.5, 0.75), 1.25 * 1.5 * 0.75, 1e-12);
  EXPECT_NEAR(At(p, 2, 1.1, 1.9), 2 * 1.1 * 1.9, 1e-6);

  const auto linear = [](double i, double j, double k) { return 3 + 2 * i - 5 * j + 0.5 * k; };
  const std::vector<double> plane = Fill<double>(grid, linear);
  const TrilinearSampler<double> l(plane.data(), grid);
  for (double x : { 0.0, 0.3, 1.0, 1.7, 2.0 })
  {
    const double q[3] = { x, 2.0 - x, 0.6 * x };
    double value;
    ASSERT_TRUE(l.SampleAtIndex(q, value));
    EXPECT_NEAR(value, linear(q[0], q[1], q[2]), 1e-12);
  }
}

TEST(TrilinearSampler, OutsideThePointsIsFalse)
{
  // Outside the outermost points by more than the tolerance: false, the value untouched;
  // within it, the edge value. A NaN position is outside.
  const ImageGrid grid = MakeGrid(2, 2, 2);
  const std::vector<float> values = Fill<float>(grid, [](int i, int, int) { return 10 + i; });
  const TrilinearSampler<float> s(values.data(), grid);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& q : std::vector<std::vector<double>>{
         { -0.01, 0, 0 }, { 1.01, 0, 0 }, { 0, -1, 0 }, { 0, 0, 2 }, { nan, 0, 0 } })
  {
    double value = -7.0;
    EXPECT_FALSE(s.SampleAtIndex(q.data(), value)) << q[0] << " " << q[1] << " " << q[2];
    EXPECT_EQ(value, -7.0);
  }
  double value;
  const double justInside[3] = { -1e-10, 0, 1 + 1e-10 };
  ASSERT_TRUE(s.SampleAtIndex(justInside, value));
  EXPECT_EQ(value, 10.0);
  // The resampling filters' tolerance, half a voxel: the edge value out there.
  const double halfOut[3] = { 1.4, 0.5, -0.4 };
  ASSERT_TRUE(s.SampleAtIndex(halfOut, value, 0.5));
  EXPECT_EQ(value, 11.0);
  const double tooFar[3] = { 1.6, 0.5, 0.5 };
  EXPECT_FALSE(s.SampleAtIndex(tooFar, value, 0.5));
}

TEST(TrilinearSampler, AnAxisWithOnePoint)
{
  // A single slice: exact on it, outside off it; x and y still interpolate.
  const ImageGrid grid = MakeGrid(2, 2, 1);
  const std::vector<float> values = Fill<float>(grid, [](int i, int j, int) { return i + 2 * j; });
  const TrilinearSampler<float> s(values.data(), grid);
  EXPECT_EQ(At(s, 0.5, 0.5, 0), 1.5);
  const double off[3] = { 0.5, 0.5, 0.01 };
  double value;
  EXPECT_FALSE(s.SampleAtIndex(off, value));
}

TEST(TrilinearSampler, NonFiniteScalarsReachOnlyTheSamplesTouchingThem)
{
  // A NaN point makes every sample of the cells around it NaN (at weight 0 too: a sample
  // at point 0 interpolates cell [0, 1]), +inf likewise; the sampler still says the position
  // is inside: callers decide (the ray caster skips such samples). Cell [2, 3] is clean.
  const ImageGrid grid = MakeGrid(4, 1, 1);
  const std::vector<float> values = { 1.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f, 5.0f };
  const TrilinearSampler<float> s(values.data(), grid);
  EXPECT_TRUE(std::isnan(At(s, 0, 0, 0)));
  EXPECT_TRUE(std::isnan(At(s, 0.5, 0, 0)));
  EXPECT_TRUE(std::isnan(At(s, 1.5, 0, 0)));
  EXPECT_EQ(At(s, 2, 0, 0), 3.0);
  EXPECT_EQ(At(s, 2.5, 0, 0), 4.0);
  const std::vector<float> inf = { 1.0f, std::numeric_limits<float>::infinity(), 3.0f, 5.0f };
  const TrilinearSampler<float> t(inf.data(), grid);
  EXPECT_FALSE(std::isfinite(At(t, 0.25, 0, 0)));
  EXPECT_EQ(At(t, 3, 0, 0), 5.0);
}

TEST(TrilinearSampler, WorldPointsThroughADirectionMatrix)
{
  // A grid turned 90 degrees about z, spacing (2, 1, 0.5), origin (10, 0, 0): point (i, j, k)
  // lies at world (10 - j, 2 i, 0.5 k). The value there is f(i, j, k), and between points
  // the sample is linear in world space too.
  const double origin[3] = { 10, 0, 0 }, spacing[3] = { 2, 1, 0.5 };
  const double turn[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  const ImageGrid grid = MakeGrid(3, 4, 2, origin, spacing, turn);
  const auto f = [](double i, double j, double k) { return 1 + i + 10 * j + 100 * k; };
  const std::vector<double> values = Fill<double>(grid, f);
  const TrilinearSampler<double> s(values.data(), grid);
  for (int k = 0; k < 2; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 3; ++i)
      {
        const double world[3] = { 10.0 - j, 2.0 * i, 0.5 * k };
        double value;
        ASSERT_TRUE(s.SampleAtWorld(world, value));
        EXPECT_NEAR(value, f(i, j, k), 1e-12);
        const double index[3] = { double(i), double(j), double(k) };
        double back[3];
        grid.ToWorld(index, back);
        for (int a = 0; a < 3; ++a)
        {
          EXPECT_NEAR(back[a], world[a], 1e-12);
        }
      }
    }
  }
  // World (8.5, 3, 0.25) is index (1.5, 1.5, 0.5).
  const double between[3] = { 8.5, 3, 0.25 };
  double value;
  ASSERT_TRUE(s.SampleAtWorld(between, value));
  EXPECT_NEAR(value, f(1.5, 1.5, 0.5), 1e-12);
  // World x = 10.5 is j = -0.5: outside.
  const double outside[3] = { 10.5, 2, 0 };
  EXPECT_FALSE(s.SampleAtWorld(outside, value));
  // A singular direction or a zero spacing is refused.
  const int dims[3] = { 2, 2, 2 };
  const double flat[9] = { 1, 0, 0, 1, 0, 0, 0, 0, 1 }, noSpacing[3] = { 1, 0, 1 };
  ImageGrid refused;
  EXPECT_FALSE(ImageGrid::FromGeometry(dims, origin, spacing, flat, refused));
  EXPECT_FALSE(ImageGrid::FromGeometry(dims, origin, noSpacing, turn, refused));
}

TEST(TrilinearSampler, IndexMapBetweenTwoGrids)
{
  // A CT-like grid (1 mm from the origin) and a PET-like one (spacing 4, origin (-2, 0, 8)):
  // CT point (i, j, k) is at PET index ((i + 2) / 4, j / 4, (k - 8) / 4).
  const double petOrigin[3] = { -2, 0, 8 }, petSpacing[3] = { 4, 4, 4 };
  const ImageGrid ct = MakeGrid(9, 9, 17);
  const ImageGrid pet = MakeGrid(3, 3, 3, petOrigin, petSpacing);
  const IndexMap map = IndexMap::Between(ct, pet);
  double q[3];
  map.Apply(6, 3, 12, q);
  EXPECT_NEAR(q[0], 2.0, 1e-12);
  EXPECT_NEAR(q[1], 0.75, 1e-12);
  EXPECT_NEAR(q[2], 1.0, 1e-12);
}

TEST(ImageGrid, RayIntervalIsThePointBounds)
{
  // Points span x 0..4, y 0..2, z 0..2 (spacing 2, 1, 1). A ray from x = -6 along +x at
  // (y, z) = (1, 1) is inside for t in [6, 10]; one at y = 3 misses; one along -y from y = 5
  // is inside for t in [3, 5].
  const double spacing[3] = { 2, 1, 1 };
  const ImageGrid grid = MakeGrid(3, 3, 3, nullptr, spacing);
  const double o[3] = { -6, 1, 1 }, d[3] = { 1, 0, 0 };
  double t0, t1;
  ASSERT_TRUE(grid.RayInterval(o, d, t0, t1));
  EXPECT_NEAR(t0, 6.0, 1e-12);
  EXPECT_NEAR(t1, 10.0, 1e-12);
  const double above[3] = { -6, 3, 1 };
  EXPECT_FALSE(grid.RayInterval(above, d, t0, t1));
  const double o2[3] = { 2, 5, 0.5 }, d2[3] = { 0, -1, 0 };
  ASSERT_TRUE(grid.RayInterval(o2, d2, t0, t1));
  EXPECT_NEAR(t0, 3.0, 1e-12);
  EXPECT_NEAR(t1, 5.0, 1e-12);
}
