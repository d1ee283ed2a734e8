// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Empty-space skipping of the CPU ray caster (dualvis/EmptySpace.h): the block table and the
// occupancy against brute force, and rays with skipping on equal to rays with it off, bit for
// bit (image colour, alpha and every histogram bin), whatever the mix of empty and full
// blocks, grids, clip planes, ROI, early termination and NaN voxels.
#include "dualvis/EmptySpace.h"
#include "dualvis/VisibilityRayCaster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace dualvis;

namespace
{
constexpr int B = BlockMinMaxTable::BlockSize;

struct Volume
{
  std::vector<float> Values;
  ImageGrid Grid;
  int Dims[3] = { 1, 1, 1 };
};

// A volume of @a dims points, spacing @a spacing, rotated by @a angle about z, at @a origin,
// its value at point (i, j, k) given by @a value.
template <typename F>
Volume MakeVolume(const int dims[3], double spacing, double angle, const double origin[3], F value)
{
  Volume v;
  std::copy_n(dims, 3, v.Dims);
  const double s[3] = { spacing, spacing, spacing };
  const double c = std::cos(angle), sn = std::sin(angle);
  const double direction[9] = { c, -sn, 0, sn, c, 0, 0, 0, 1 };
  EXPECT_TRUE(ImageGrid::FromGeometry(dims, origin, s, direction, v.Grid));
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        v.Values.push_back(static_cast<float>(value(i, j, k)));
      }
    }
  }
  return v;
}

// A ball of value 100 (radius r points, centre c in point indices) in 0, with a linear edge.
auto Ball(double ci, double cj, double ck, double r)
{
  return [=](int i, int j, int k)
  {
    const double d = std::sqrt((i - ci) * (i - ci) + (j - cj) * (j - cj) + (k - ck) * (k - ck));
    return 100.0 * std::min(std::max(r - d + 0.5, 0.0), 1.0);
  };
}

// An opacity table over @a range from @a opacity(scalar), corrected for @a sampleDistance.
template <typename F>
TransferFunctionTable MakeTable(const double range[2], double sampleDistance, F opacity)
{
  TransferFunctionTable table;
  table.SetRange(range);
  std::vector<double> a(TransferFunctionTable::Size);
  for (int i = 0; i < TransferFunctionTable::Size; ++i)
  {
    a[i] = opacity(table.GetLow() + (table.GetHigh() - table.GetLow()) * i / (a.size() - 1));
  }
  table.SetOpacity(a.data(), sampleDistance, 1.0);
  return table;
}

// The opacity the kernel gives a sample of @a v at index position @a at (0 outside or not
// finite), as VisibilityRayCaster::Cast computes it.
double KernelOpacity(const Volume& v, const TransferFunctionTable& table, const double at[3])
{
  const RayCastVolume::SamplerType sampler(v.Values.data(), v.Grid);
  double scalar;
  if (!sampler.SampleAtIndex(at, scalar) || !std::isfinite(scalar))
  {
    return 0.0;
  }
  int i;
  double f;
  table.Locate(scalar, i, f);
  return table.OpacityAt(i, f);
}

std::size_t BlockOfPosition(const BlockMinMaxTable& blocks, const double at[3])
{
  return blocks.BlockIndex(
    blocks.BlockOf(0, at[0]), blocks.BlockOf(1, at[1]), blocks.BlockOf(2, at[2]));
}
} // namespace

TEST(EmptySpace, BlockTableIsTheMinAndMaxOfEachGrownBlock)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-50.0, 50.0);
  const int shapes[][3] = { { 1, 1, 1 }, { 8, 8, 8 }, { 9, 9, 9 }, { 17, 23, 5 }, { 31, 2, 40 } };
  for (const auto& dims : shapes)
  {
    const double origin[3] = { 0, 0, 0 };
    int count = 0;
    Volume v = MakeVolume(dims, 1.0, 0.0, origin,
      [&](int, int, int)
      {
        ++count;
        return count % 41 == 0 ? std::numeric_limits<double>::quiet_NaN()
          : count % 53 == 0    ? std::numeric_limits<double>::infinity()
                               : uniform(random);
      });
    BlockMinMaxTable blocks;
    EXPECT_FALSE(blocks.IsBuilt());
    blocks.Build(v.Values.data(), dims);
    EXPECT_TRUE(blocks.IsBuilt());
    const int* nb = blocks.GetBlockDimensions();
    for (int a = 0; a < 3; ++a)
    {
      // The block of the last point (index dims - 1) is the last block.
      EXPECT_EQ(nb[a], static_cast<int>(std::floor((dims[a] - 0.5) / B)) + 1);
    }
    for (int bz = 0; bz < nb[2]; ++bz)
      for (int by = 0; by < nb[1]; ++by)
        for (int bx = 0; bx < nb[0]; ++bx)
        {
          // Brute force: every finite point within one point of the block's positions.
          const int b[3] = { bx, by, bz };
          float lo = std::numeric_limits<float>::infinity(), hi = -lo;
          for (int k = 0; k < dims[2]; ++k)
            for (int j = 0; j < dims[1]; ++j)
              for (int i = 0; i < dims[0]; ++i)
              {
                const int p[3] = { i, j, k };
                bool inside = true;
                for (int a = 0; a < 3; ++a)
                {
                  const double first = b[a] == 0 ? -1e9 : b[a] * B - 0.5;
                  const double last = b[a] == nb[a] - 1 ? 1e9 : (b[a] + 1) * B - 0.5;
                  inside = inside && p[a] >= std::floor(first) && p[a] <= std::ceil(last);
                }
                const float value = v.Values[i + dims[0] * (j + dims[1] * k)];
                if (inside && std::isfinite(value))
                {
                  lo = std::min(lo, value);
                  hi = std::max(hi, value);
                }
              }
          const std::size_t index = blocks.BlockIndex(bx, by, bz);
          EXPECT_EQ(blocks.GetMin(index), lo) << bx << " " << by << " " << bz;
          EXPECT_EQ(blocks.GetMax(index), hi) << bx << " " << by << " " << bz;
        }
  }
}

TEST(EmptySpace, EverySampleLiesInItsBlocksRange)
{
  // The property skipping rests on: a finite sample at any position of the grid, read as the
  // kernel reads it, lies within its block's [min, max] (up to the sampler's rounding margin).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1000.0, 3000.0);
  const int dims[3] = { 21, 18, 13 };
  const double origin[3] = { 0, 0, 0 };
  Volume v = MakeVolume(dims, 1.0, 0.0, origin, [&](int, int, int) { return uniform(random); });
  v.Values[100] = std::numeric_limits<float>::quiet_NaN();
  BlockMinMaxTable blocks;
  blocks.Build(v.Values.data(), dims);
  const RayCastVolume::SamplerType sampler(v.Values.data(), v.Grid);
  std::uniform_real_distribution<double> position(-1e-9, 1.0);
  int finite = 0;
  for (int n = 0; n < 200000; ++n)
  {
    double at[3];
    for (int a = 0; a < 3; ++a)
    {
      at[a] = position(random) * (dims[a] - 1 + 2e-9) - 1e-9;
    }
    if (n % 3 == 0) // on block boundaries too
    {
      at[n % 9 / 3] = std::round(at[n % 9 / 3] / B) * B - 0.5;
    }
    double value;
    if (!sampler.SampleAtIndex(at, value) || !std::isfinite(value))
    {
      continue;
    }
    ++finite;
    const std::size_t b = BlockOfPosition(blocks, at);
    const double margin = BlockOccupancy::SamplerMargin(blocks.GetMin(b), blocks.GetMax(b));
    ASSERT_GE(value, blocks.GetMin(b) - margin) << at[0] << " " << at[1] << " " << at[2];
    ASSERT_LE(value, blocks.GetMax(b) + margin) << at[0] << " " << at[1] << " " << at[2];
  }
  EXPECT_GT(finite, 100000);
}

TEST(EmptySpace, OccupancyAgainstBruteForce)
{
  // A ball in air; the transfer function makes air and part of the ball's edge transparent.
  const int dims[3] = { 40, 33, 27 };
  const double origin[3] = { 0, 0, 0 };
  Volume v = MakeVolume(dims, 1.0, 0.0, origin, Ball(20, 16, 13, 10));
  BlockMinMaxTable blocks;
  blocks.Build(v.Values.data(), dims);
  const double range[2] = { 0, 100 };
  const double sampleDistance = 0.7;
  for (double low : { -1.0, 0.0, 30.0, 99.9, 100.0, 150.0 })
  {
    const TransferFunctionTable table =
      MakeTable(range, sampleDistance, [&](double s) { return s > low ? 0.3 : 0.0; });
    BlockOccupancy occupancy;
    EXPECT_TRUE(occupancy.Update(blocks, table));
    EXPECT_FALSE(occupancy.Update(blocks, table)); // nothing changed: nothing recomputed
    std::size_t visible = 0;
    const std::vector<float>& entries = table.GetOpacities();
    for (std::size_t b = 0; b < blocks.GetNumberOfBlocks(); ++b)
    {
      // Brute force over the entries: the ones Locate gives between min and max (with the
      // sampler's margin), and the next one.
      bool anyPositive = false;
      const double lo = blocks.GetMin(b), hi = blocks.GetMax(b);
      const double margin = BlockOccupancy::SamplerMargin(lo, hi);
      for (int e = 0; e < TransferFunctionTable::Size; ++e)
      {
        int first, last;
        table.EntriesRead(lo - margin, hi + margin, first, last);
        anyPositive = anyPositive || (e >= first && e <= last && entries[e] > 0.0f);
      }
      EXPECT_EQ(occupancy.IsVisible(b), anyPositive) << "block " << b << " low " << low;
      visible += anyPositive ? 1 : 0;
    }
    EXPECT_EQ(occupancy.GetNumberOfVisibleBlocks(), visible);
    if (low >= 100.0)
    {
      EXPECT_EQ(visible, 0u); // nothing above the ball's value
    }
    if (low < 0.0)
    {
      EXPECT_EQ(visible, blocks.GetNumberOfBlocks()); // air is visible too
    }
    if (low == 30.0)
    {
      EXPECT_GT(visible, 0u);
      EXPECT_LT(visible, blocks.GetNumberOfBlocks() / 2);
    }

    // Sound: a sample of opacity > 0 anywhere lies in a visible block.
    const double step[3] = { 0.37, 0.41, 0.29 };
    for (double z = 0; z <= dims[2] - 1; z += step[2])
      for (double y = 0; y <= dims[1] - 1; y += step[1])
        for (double x = 0; x <= dims[0] - 1; x += step[0])
        {
          const double at[3] = { x, y, z };
          if (KernelOpacity(v, table, at) > 0.0)
          {
            ASSERT_TRUE(occupancy.IsVisible(BlockOfPosition(blocks, at)))
              << x << " " << y << " " << z;
          }
        }
  }
}

TEST(EmptySpace, OccupancyFollowsTheTransferFunctionAndTheData)
{
  const int dims[3] = { 24, 24, 24 };
  const double origin[3] = { 0, 0, 0 };
  Volume v = MakeVolume(dims, 1.0, 0.0, origin, Ball(12, 12, 12, 6));
  BlockMinMaxTable blocks;
  blocks.Build(v.Values.data(), dims);
  const double range[2] = { 0, 100 };
  BlockOccupancy occupancy;
  const auto none = MakeTable(range, 1.0, [](double) { return 0.0; });
  EXPECT_TRUE(occupancy.Update(blocks, none));
  EXPECT_EQ(occupancy.GetNumberOfVisibleBlocks(), 0u);
  // An edit that makes air visible: every block.
  const auto air = MakeTable(range, 1.0, [](double s) { return s < 1.0 ? 0.1 : 0.0; });
  EXPECT_TRUE(occupancy.Update(blocks, air));
  EXPECT_EQ(occupancy.GetNumberOfVisibleBlocks(), blocks.GetNumberOfBlocks());
  // And back: every block transparent again.
  EXPECT_TRUE(occupancy.Update(blocks, none));
  EXPECT_EQ(occupancy.GetNumberOfVisibleBlocks(), 0u);
  // Rebuilt data: recomputed, and no longer the old table's generation.
  const std::uint64_t generation = blocks.GetGeneration();
  std::fill(v.Values.begin(), v.Values.end(), 50.0f);
  blocks.Build(v.Values.data(), dims);
  EXPECT_NE(blocks.GetGeneration(), generation);
  EXPECT_FALSE(occupancy.IsFor(blocks));
  const auto middle =
    MakeTable(range, 1.0, [](double s) { return std::abs(s - 50) < 1 ? 1.0 : 0.0; });
  EXPECT_TRUE(occupancy.Update(blocks, middle));
  EXPECT_TRUE(occupancy.IsFor(blocks));
  EXPECT_EQ(occupancy.GetNumberOfVisibleBlocks(), blocks.GetNumberOfBlocks());
  // A block of NaN only is empty whatever the transfer function.
  EXPECT_FALSE(BlockOccupancy::CanBeVisible(
    air, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(BlockOccupancy::CanBeVisible(air, 0.0, 0.0));
  EXPECT_FALSE(BlockOccupancy::CanBeVisible(air, 2.0, 100.0));
}

namespace
{
// Two volumes (a ball on a fine grid, hot spots on a coarse, shifted and rotated one) and
// many rays through them, cast with skipping on and off.
struct SkippingScene
{
  Volume CT, PET;
  BlockMinMaxTable CTBlocks, PETBlocks;
  BlockOccupancy CTOccupancy, PETOccupancy;
  RayCastVolume CTVolume, PETVolume;

  SkippingScene()
  {
    const int ctDims[3] = { 48, 40, 36 }, petDims[3] = { 20, 19, 17 };
    const double ctOrigin[3] = { -24, -20, -18 }, petOrigin[3] = { -17.3, -23.1, -19.7 };
    this->CT = MakeVolume(ctDims, 1.0, 0.0, ctOrigin, Ball(24, 20, 18, 11));
    this->PET = MakeVolume(petDims, 2.3, 0.35, petOrigin,
      [](int i, int j, int k)
      { return (i - 12) * (i - 12) + (j - 6) * (j - 6) + (k - 9) * (k - 9) < 9 ? 10.0 : 0.5; });
    this->CT.Values[24 + 48 * (20 + 40 * 18)] = std::numeric_limits<float>::quiet_NaN();
    this->CTBlocks.Build(this->CT.Values.data(), ctDims);
    this->PETBlocks.Build(this->PET.Values.data(), petDims);
  }

  // Builds the caster for sample distance @a sd, CT visible above @a ctLow, PET above 2.
  VisibilityRayCaster Caster(double sd, double ctLow, bool skipping, bool withOccupancy = true)
  {
    const double ctRange[2] = { 0, 100 }, petRange[2] = { 0.5, 10 };
    this->CTVolume.Sampler = RayCastVolume::SamplerType(this->CT.Values.data(), this->CT.Grid);
    this->CTVolume.TransferFunction = MakeTable(
      ctRange, sd, [=](double s) { return s > ctLow ? 0.05 + (s - ctLow) * 0.002 : 0.0; });
    this->CTVolume.Binning = HistogramBinning(0, 100, 16);
    this->PETVolume.Sampler = RayCastVolume::SamplerType(this->PET.Values.data(), this->PET.Grid);
    this->PETVolume.TransferFunction =
      MakeTable(petRange, sd, [](double s) { return s > 2.0 ? 0.2 : 0.0; });
    this->PETVolume.Binning = HistogramBinning(0.5, 10, 16);
    this->CTOccupancy.Update(this->CTBlocks, this->CTVolume.TransferFunction);
    this->PETOccupancy.Update(this->PETBlocks, this->PETVolume.TransferFunction);
    this->CTVolume.EmptySpace = withOccupancy ? &this->CTOccupancy : nullptr;
    this->PETVolume.EmptySpace = withOccupancy ? &this->PETOccupancy : nullptr;
    VisibilityRayCaster caster;
    caster.AddVolume(this->CTVolume);
    caster.AddVolume(this->PETVolume);
    caster.SetSampleDistance(sd);
    caster.SetEmptySpaceSkipping(skipping);
    return caster;
  }
};

// Random rays from a sphere of radius 80 towards points within 25 of the centre.
std::vector<Ray> RandomRays(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-25.0, 25.0);
  std::vector<Ray> rays;
  for (int r = 0; r < n; ++r)
  {
    double from[3], to[3], len = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      from[a] = normal(random);
      len += from[a] * from[a];
    }
    Ray ray;
    double dlen = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      from[a] *= 80.0 / std::sqrt(len);
      to[a] = uniform(random);
      ray.Origin[a] = from[a];
      ray.Direction[a] = to[a] - from[a];
      dlen += ray.Direction[a] * ray.Direction[a];
    }
    for (double& c : ray.Direction)
    {
      c /= std::sqrt(dlen);
    }
    ray.Length = r % 5 == 0 ? 70.0 : 200.0; // some end inside the volumes
    rays.push_back(ray);
  }
  return rays;
}

// Casts every ray with both casters: colour, alpha and every bin bit-identical; the
// positions add up. Returns the skipping caster's totals.
RayStatistics ExpectSameRays(
  const VisibilityRayCaster& off, const VisibilityRayCaster& on, const std::vector<Ray>& rays)
{
  RayStatistics total;
  for (std::size_t r = 0; r < rays.size(); ++r)
  {
    std::vector<VisibilityHistogram> hOff(2, VisibilityHistogram(16));
    std::vector<VisibilityHistogram> hOn(2, VisibilityHistogram(16));
    RayStatistics sOff, sOn;
    const RayResult a = off.Cast(rays[r], hOff.data(), &sOff);
    const RayResult b = on.Cast(rays[r], hOn.data(), &sOn);
    EXPECT_EQ(a.Alpha, b.Alpha) << "ray " << r;
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(a.Color[c], b.Color[c]) << "ray " << r;
    }
    for (int m = 0; m < 2; ++m)
    {
      for (int bin = 0; bin < 16; ++bin)
      {
        EXPECT_EQ(hOff[m].GetFixedPoint(bin), hOn[m].GetFixedPoint(bin)) << "ray " << r;
      }
    }
    EXPECT_EQ(sOff.SkippedSteps, 0u);
    EXPECT_EQ(sOff.SkippedSamples, 0u);
    EXPECT_EQ(sOn.TakenSteps + sOn.SkippedSteps, sOff.TakenSteps) << "ray " << r;
    total.Merge(sOn);
  }
  return total;
}
} // namespace

TEST(EmptySpace, RayThroughEmptyAndFullBlocksEqualsTheUnskippedRay)
{
  // One ray down the z axis of a column: air (0) for z < 20 and z > 27, value 100 between;
  // with sample distance 0.5 it marches 70 positions, the ones in air far from z 20..27 are
  // skipped, and the result is the unskipped ray's bit for bit.
  const int dims[3] = { 3, 3, 48 };
  const double origin[3] = { 0, 0, 0 };
  Volume column = MakeVolume(
    dims, 1.0, 0.0, origin, [](int, int, int k) { return k >= 20 && k <= 27 ? 100.0 : 0.0; });
  BlockMinMaxTable blocks;
  blocks.Build(column.Values.data(), dims);
  const double range[2] = { 0, 100 };
  RayCastVolume volume;
  volume.Sampler = RayCastVolume::SamplerType(column.Values.data(), column.Grid);
  volume.TransferFunction = MakeTable(range, 0.5, [](double s) { return s > 50 ? 0.1 : 0.0; });
  volume.Binning = HistogramBinning(0, 100, 4);
  BlockOccupancy occupancy;
  occupancy.Update(blocks, volume.TransferFunction);
  // Blocks along z hold positions [8b - 0.5, 8b + 7.5): 2 and 3 see the values 100.
  ASSERT_EQ(blocks.GetBlockDimensions()[2], 6);
  for (int b = 0; b < 6; ++b)
  {
    EXPECT_EQ(occupancy.IsVisible(blocks.BlockIndex(0, 0, b)), b == 2 || b == 3) << b;
  }
  volume.EmptySpace = &occupancy;
  Ray ray;
  ray.Origin[0] = ray.Origin[1] = 1;
  ray.Origin[2] = 60;
  ray.Length = 100;
  for (bool early : { false, true })
  {
    VisibilityRayCaster off, on;
    for (VisibilityRayCaster* caster : { &off, &on })
    {
      caster->AddVolume(volume);
      caster->SetSampleDistance(0.5);
      caster->SetEarlyRayTermination(early);
    }
    off.SetEmptySpaceSkipping(false);
    const RayStatistics s = ExpectSameRays(off, on, { ray });
    // From z = 47 down: positions in blocks 5 and 4 (z >= 31.5) and 1 and 0 (z < 15.5)
    // are skipped; 32 positions of z 31.5 down to 15.5 are sampled.
    EXPECT_EQ(s.TakenSteps, 32u);
    EXPECT_EQ(s.SkippedSteps, 62u);
  }
}

TEST(EmptySpace, ManyRaysOnTwoGridsAreBitIdentical)
{
  SkippingScene scene;
  const std::vector<Ray> rays = RandomRays(1500, 3);
  for (double sd : { 0.5, 0.83, 2.0 })
  {
    for (double ctLow : { -1.0, 20.0, 90.0, 100.0 }) // air visible, the ball, its core, nothing
    {
      VisibilityRayCaster off = scene.Caster(sd, ctLow, false);
      VisibilityRayCaster on = scene.Caster(sd, ctLow, true);
      for (bool early : { true, false })
      {
        off.SetEarlyRayTermination(early);
        on.SetEarlyRayTermination(early);
        const RayStatistics s = ExpectSameRays(off, on, rays);
        if (ctLow >= 0.0)
        {
          EXPECT_GT(s.SkippedSteps, s.TakenSteps / 4) << sd << " " << ctLow;
          EXPECT_GT(s.SkippedSamples, 0u) << sd << " " << ctLow;
        }
        else
        {
          EXPECT_GT(s.SkippedSteps, 0u); // outside both volumes still
        }
      }
    }
  }
}

TEST(EmptySpace, ClipPlanesROIAndNoOccupancyAreBitIdentical)
{
  SkippingScene scene;
  const std::vector<Ray> rays = RandomRays(1000, 5);
  ROICuboid roi;
  roi.Enabled = true;
  const double bounds[6] = { -10, 12, -30, 5, -4, 40 };
  std::copy_n(bounds, 6, roi.Bounds);
  for (bool withOccupancy : { true, false })
  {
    VisibilityRayCaster off = scene.Caster(0.7, 20.0, false, withOccupancy);
    VisibilityRayCaster on = scene.Caster(0.7, 20.0, true, withOccupancy);
    const double origin[3] = { 2, 1, 0 }, normal[3] = { 0.3, -1, 0.2 };
    const double origin2[3] = { 0, 0, -5 }, normal2[3] = { 0, 0.1, 1 };
    for (VisibilityRayCaster* caster : { &off, &on })
    {
      caster->AddClipPlane(origin, normal);
      caster->AddClipPlane(origin2, normal2);
      caster->SetROI(roi);
    }
    const RayStatistics s = ExpectSameRays(off, on, rays);
    EXPECT_GT(s.SkippedSteps, 0u);
    EXPECT_EQ(s.SkippedSamples > 0u, withOccupancy);
  }
}
