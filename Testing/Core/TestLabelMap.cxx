// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The label map's nearest-voxel rule (dualvis/LabelMap.h) and the ray caster's per-label and
// whole-view slots, against values worked out by hand. The ray of TestVisibilityRayCaster:
// down the z axis at (1, 1) through 3 x 3 x 11 points (spacing 1, z 0 to 10), sampling
// z = 9, 8, ..., 0; CT opacity 0.2 before PET 0.1, so position k sees 0.72^k in front.
#include "dualvis/HistogramSettings.h"
#include "dualvis/LabelMap.h"
#include "dualvis/VisibilityRayCaster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace dualvis;

namespace
{
constexpr double Tolerance = 1e-6;

ImageGrid Grid(const int dims[3], const double origin[3], const double direction[9])
{
  const double spacing[3] = { 1, 1, 1 };
  ImageGrid grid;
  EXPECT_TRUE(ImageGrid::FromGeometry(dims, origin, spacing, direction, grid));
  return grid;
}

const double Identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

double Geometric(double x, int n)
{
  return (1 - std::pow(x, n)) / (1 - x);
}

// The slab scene, with a label map whose voxels are centred half a step off the samples:
// 3 x 3 x 10 voxels from z = 0.5, label 7 (slot 1) in voxels 0 to 4 (z 0.5 to 4.5), 0 above.
struct LabelledSlab
{
  std::vector<float> CT = std::vector<float>(99, 1.0f), PET = std::vector<float>(99, 2.0f);
  std::vector<std::uint8_t> Slots = std::vector<std::uint8_t>(90, 0);
  LabelMap Labels;
  VisibilityRayCaster Caster;

  LabelledSlab()
  {
    const int dims[3] = { 3, 3, 11 }, labelDims[3] = { 3, 3, 10 };
    const double origin[3] = { 0, 0, 0 }, labelOrigin[3] = { 0, 0, 0.5 };
    const ImageGrid grid = Grid(dims, origin, Identity);
    for (int k = 0; k <= 4; ++k)
    {
      std::fill_n(this->Slots.begin() + 9 * k, 9, 1);
    }
    this->Labels.Grid = Grid(labelDims, labelOrigin, Identity);
    this->Labels.Slots = this->Slots.data();
    const double range[2] = { 0, 4 };
    for (int m = 0; m < 2; ++m)
    {
      RayCastVolume v;
      v.Sampler = RayCastVolume::SamplerType(m == 0 ? this->CT.data() : this->PET.data(), grid);
      v.TransferFunction.SetRange(range);
      const std::vector<double> a(TransferFunctionTable::Size, m == 0 ? 0.2 : 0.1);
      v.TransferFunction.SetOpacity(a.data(), 1, 1);
      v.Binning = HistogramBinning(range[0], range[1], 4);
      this->Caster.AddVolume(v);
    }
    this->Caster.SetEarlyRayTermination(false);
  }

  // Histograms [m * slots + s] of one cast.
  std::vector<VisibilityHistogram> Cast()
  {
    std::vector<VisibilityHistogram> h(2 * this->Caster.GetNumberOfSlots(), VisibilityHistogram(4));
    Ray ray;
    ray.Origin[0] = ray.Origin[1] = 1;
    ray.Origin[2] = 20;
    ray.Length = 30;
    this->Caster.Cast(ray, h.data());
    return h;
  }
};

void ExpectSameBins(const VisibilityHistogram& a, const VisibilityHistogram& b)
{
  ASSERT_EQ(a.GetNumberOfBins(), b.GetNumberOfBins());
  for (int i = 0; i < a.GetNumberOfBins(); ++i)
  {
    EXPECT_EQ(a.GetFixedPoint(i), b.GetFixedPoint(i)) << "bin " << i;
  }
}
} // namespace

TEST(LabelMap, NearestVoxelRoundsHalfUpAndStopsAtTheGrid)
{
  const int dims[3] = { 4, 4, 4 };
  long long v[3];
  const double q[3] = { 0.5, 1.49, -0.5 };
  ASSERT_TRUE(NearestVoxel(dims, q, v));
  EXPECT_EQ(v[0], 1); // half rounds up
  EXPECT_EQ(v[1], 1);
  EXPECT_EQ(v[2], 0); // -0.5 is still voxel 0's
  const double justOutside[3] = { 1, 1, -0.5000001 };
  EXPECT_FALSE(NearestVoxel(dims, justOutside, v));
  const double top[3] = { 3.4999, 1, 1 }, beyond[3] = { 3.5, 1, 1 };
  EXPECT_TRUE(NearestVoxel(dims, top, v));
  EXPECT_EQ(v[0], 3);
  EXPECT_FALSE(NearestVoxel(dims, beyond, v)); // voxel 4 is outside a grid of 4
  const double nan[3] = { std::numeric_limits<double>::quiet_NaN(), 1, 1 };
  EXPECT_FALSE(NearestVoxel(dims, nan, v));
}

TEST(LabelMap, NearestPointIsTheNearestVoxelXFastest)
{
  const int dims[3] = { 5, 3, 2 }; // not a cube: each axis's stride tells
  long long point = -7;
  const double q[3] = { 3.6, 1.5, 0.7 }; // voxel (4, 2, 1)
  ASSERT_TRUE(NearestPoint(dims, q, point));
  EXPECT_EQ(point, 4 + 5 * (2 + 3 * 1));
  const double beyond[3] = { 1, 2.5, 0 }; // y voxel 3 is outside a grid of 3
  EXPECT_FALSE(NearestPoint(dims, beyond, point));
  const double nan[3] = { 1, 1, std::numeric_limits<double>::quiet_NaN() };
  EXPECT_FALSE(NearestPoint(dims, nan, point));
}

TEST(LabelMap, SlotAtWorldFollowsTheGridsDirection)
{
  // 3 x 2 x 1 voxels, i along world +y, j along world -x, from (10, 0, 0).
  const int dims[3] = { 3, 2, 1 };
  const double origin[3] = { 10, 0, 0 }, rotated[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  const std::vector<std::uint8_t> slots = { 0, 1, 2, 3, 4, 5 }; // slot = i + 3 j
  LabelMap map;
  map.Grid = Grid(dims, origin, rotated);
  map.Slots = slots.data();
  const double p[3] = { 9.2, 1.6, 0.3 }; // i = 1.6 -> 2, j = 0.8 -> 1
  EXPECT_EQ(map.SlotAtWorld(p), 5);
  const double q[3] = { 10.4, 0.4, 0 }; // j = -0.4 -> 0, i = 0.4 -> 0
  EXPECT_EQ(map.SlotAtWorld(q), 0);
  const double outside[3] = { 10, 3, 0 }; // i = 3: outside, so no structure
  EXPECT_EQ(map.SlotAtWorld(outside), 0);
}

TEST(LabelMap, RayAcrossTwoLabelsSplitsItsVisibility)
{
  // Positions k = 0..4 (z = 9..5) are in slot 0: z = 5 is index 4.5, voxel 5. k = 5..9
  // (z = 4..0) are in slot 1.
  LabelledSlab slab;
  const std::vector<VisibilityHistogram> without = slab.Cast();
  slab.Caster.SetLabelMap(&slab.Labels, 2);
  ASSERT_EQ(slab.Caster.GetNumberOfSlots(), 2);
  const std::vector<VisibilityHistogram> h = slab.Cast();
  EXPECT_NEAR(h[0].GetTotal(), 0.2 * Geometric(0.72, 5), Tolerance);
  EXPECT_NEAR(h[1].GetTotal(), 0.2 * std::pow(0.72, 5) * Geometric(0.72, 5), Tolerance);
  EXPECT_NEAR(h[3].GetTotal(), 0.08 * std::pow(0.72, 5) * Geometric(0.72, 5), Tolerance);
  // The slots add up to the histogram without labels, exactly.
  for (int m = 0; m < 2; ++m)
  {
    VisibilityHistogram sum(4);
    sum.Merge(h[2 * m]);
    sum.Merge(h[2 * m + 1]);
    ExpectSameBins(sum, without[m]);
  }
}

TEST(LabelMap, WholeViewSlotIgnoresTheCuboidAndTheLabels)
{
  LabelledSlab slab;
  const std::vector<VisibilityHistogram> without = slab.Cast();
  ROICuboid roi;
  roi.Enabled = true;
  const double bounds[6] = { -5, 5, -5, 5, 6, 10 }; // z = 9, 8, 7, 6: positions 0 to 3
  std::copy_n(bounds, 6, roi.Bounds);
  slab.Caster.SetROI(roi);
  slab.Caster.SetLabelMap(&slab.Labels, 2);
  slab.Caster.SetWholeView(true);
  ASSERT_EQ(slab.Caster.GetNumberOfSlots(), 3);
  const std::vector<VisibilityHistogram> h = slab.Cast();
  EXPECT_NEAR(h[0].GetTotal(), 0.2 * Geometric(0.72, 4), Tolerance);
  EXPECT_EQ(h[1].GetTotal(), 0.0); // label 7 lies below the box
  ExpectSameBins(h[2], without[0]);
  ExpectSameBins(h[5], without[1]);
}

TEST(LabelMap, CountedLabelsAreASortedSetAndNoneCountsAll)
{
  HistogramSettings settings;
  EXPECT_TRUE(settings.CountsLabel(0));
  EXPECT_TRUE(settings.CountsLabel(12345)); // none set: every label counts
  EXPECT_TRUE(settings.SetCountedLabels({ 4, 1, 4 }));
  EXPECT_EQ(settings.GetCountedLabels(), (std::vector<long long>{ 1, 4 }));
  EXPECT_FALSE(settings.SetCountedLabels({ 1, 4 })); // unchanged
  EXPECT_TRUE(settings.CountsLabel(4));
  EXPECT_FALSE(settings.CountsLabel(0));
  EXPECT_FALSE(settings.SetCountedLabels({ 2, -1 })); // refused, kept
  EXPECT_EQ(settings.GetCountedLabels(), (std::vector<long long>{ 1, 4 }));
  EXPECT_EQ(settings.GetNumberOfCountedLabels(), 2);
  EXPECT_EQ(settings.GetCountedLabel(1), 4);
  EXPECT_EQ(settings.GetCountedLabel(2), -1); // out of range
  EXPECT_EQ(settings.GetCountedLabel(-1), -1);
  EXPECT_EQ(HistogramSettings::CheckCountedLabels({ 0, 7 }), "");
  EXPECT_EQ(HistogramSettings::CheckCountedLabels({ 2, -1 }),
    "Counted labels refused: labels are 0 or more");
  EXPECT_TRUE(settings.SetCountedLabels({}));
  EXPECT_TRUE(settings.CountsLabel(7));
}
