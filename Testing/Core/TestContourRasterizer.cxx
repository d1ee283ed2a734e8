// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The inside rule of RT structure contours (dualvis/ContourStack.h) and the label map on a
// grid (dualvis/ContourRasterizer.h): each case's expected voxels are worked out in the test
// from the shapes themselves (a square prism, a ring, two squares), not from the code.
#include "dualvis/ContourRasterizer.h"
#include "dualvis/ContourStack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using dualvis::Contour;
using dualvis::ContourStack;
using dualvis::ContourType;
using dualvis::ImageGrid;
using dualvis::RasterizedStructure;
using dualvis::RasterizeStructures;
using dualvis::Structure;

namespace
{
const double Pi = 3.14159265358979323846;

// A closed axial rectangle [x0, x1] x [y0, y1] at height z, counter-clockwise (or not).
Contour Rectangle(double x0, double x1, double y0, double y1, double z, bool clockwise = false)
{
  Contour c;
  c.Points = { x0, y0, z, x1, y0, z, x1, y1, z, x0, y1, z };
  if (clockwise)
  {
    c.Points = { x0, y0, z, x0, y1, z, x1, y1, z, x1, y0, z };
  }
  return c;
}

// An axis-aligned grid of @a dims points from @a origin at @a spacing.
ImageGrid AxialGrid(int nx, int ny, int nz, const double origin[3], const double spacing[3])
{
  const int dims[3] = { nx, ny, nz };
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  ImageGrid grid;
  EXPECT_TRUE(ImageGrid::FromGeometry(dims, origin, spacing, identity, grid));
  return grid;
}

// Voxels with label @a label, and those whose centre satisfies @a inside, compared point by
// point: the number of disagreements (centres within @a margin of @a boundary are not
// counted: ties on an edge may go either way).
struct Comparison
{
  std::size_t Labelled = 0, Expected = 0, Disagreements = 0;
};
Comparison Compare(const std::vector<uint16_t>& labels, const ImageGrid& grid, uint16_t label,
  const std::function<bool(const double*)>& inside,
  const std::function<double(const double*)>& boundaryDistance)
{
  Comparison c;
  const int* d = grid.Dimensions;
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        const double index[3] = { double(i), double(j), double(k) };
        double w[3];
        grid.ToWorld(index, w);
        const bool labelled = labels[(std::size_t(k) * d[1] + j) * d[0] + i] == label;
        const bool expected = inside(w);
        c.Labelled += labelled;
        c.Expected += expected;
        if (labelled != expected && boundaryDistance(w) > 1e-6)
        {
          ++c.Disagreements;
        }
      }
    }
  }
  return c;
}
} // namespace

// A prism of squares 20 mm wide every 2 mm from z = -10 to 10: slabs reach half a gap beyond
// the end planes, so the volume is [-10, 10]^2 x [-11, 11).
TEST(ContourRasterizer, SquarePrismOnAnAxialGrid)
{
  Structure prism;
  prism.Name = "prism";
  for (int k = -5; k <= 5; ++k)
  {
    prism.Contours.push_back(Rectangle(-10, 10, -10, 10, 2.0 * k, k % 2 == 0));
  }
  ContourStack stack(prism, 1.0);
  ASSERT_EQ(stack.GetPlanes().size(), 11u);
  EXPECT_NEAR(stack.GetMedianGap(), 2.0, 1e-12);
  EXPECT_NEAR(stack.Volume(), 400.0 * 22.0, 1e-9) << "sum of areas x gap";
  EXPECT_NEAR(stack.GetNormal()[2], 1.0, 1e-12) << "normal along +z whatever the winding";

  const double origin[3] = { -15.25, -15.25, -15.5 }, spacing[3] = { 0.5, 0.5, 1.0 };
  const ImageGrid grid = AxialGrid(62, 62, 32, origin, spacing);
  std::vector<uint16_t> labels;
  const std::vector<RasterizedStructure> result = RasterizeStructures({ prism }, grid, labels);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].Label, 1);
  EXPECT_TRUE(result[0].Warning.empty()) << result[0].Warning;
  const Comparison c = Compare(
    labels, grid, 1,
    [](const double* p)
    { return std::abs(p[0]) < 10 && std::abs(p[1]) < 10 && p[2] >= -11 && p[2] < 11; },
    [](const double* p) { return 1.0; });
  // x, y centres at +-15.25 + 0.5 n: 40 of them inside (-10, 10); z: -11 to 10 (22 slices).
  EXPECT_EQ(c.Expected, 40u * 40u * 22u);
  EXPECT_EQ(c.Labelled, c.Expected);
  EXPECT_EQ(c.Disagreements, 0u);
  EXPECT_EQ(result[0].Voxels, c.Expected);
}

// Even-odd: a square with a square hole, and two squares side by side on one slice.
TEST(ContourRasterizer, HolesAndTwoContoursOnOneSlice)
{
  Structure ring, pair;
  for (int k = 0; k < 3; ++k)
  {
    ring.Contours.push_back(Rectangle(-10, 10, -10, 10, 2.0 * k));
    ring.Contours.push_back(Rectangle(-4, 4, -4, 4, 2.0 * k, true)); // the hole
    pair.Contours.push_back(Rectangle(-10, -2, -3, 3, 2.0 * k));
    pair.Contours.push_back(Rectangle(2, 10, -3, 3, 2.0 * k));
  }
  const ContourStack ringStack(ring, 1.0);
  ASSERT_EQ(ringStack.GetPlanes().size(), 3u);
  EXPECT_NEAR(ringStack.GetPlanes()[1].Area, 400.0 - 64.0, 1e-9) << "the hole is subtracted";
  const ContourStack pairStack(pair, 1.0);
  EXPECT_NEAR(pairStack.GetPlanes()[1].Area, 2.0 * 48.0, 1e-9) << "both are kept";

  const double origin[3] = { -12.5, -12.5, 0.0 }, spacing[3] = { 1.0, 1.0, 2.0 };
  const ImageGrid grid = AxialGrid(26, 26, 3, origin, spacing);
  std::vector<uint16_t> ringLabels, pairLabels;
  RasterizeStructures({ ring }, grid, ringLabels);
  RasterizeStructures({ pair }, grid, pairLabels);
  const auto none = [](const double*) { return 1.0; };
  const Comparison r = Compare(
    ringLabels, grid, 1,
    [](const double* p)
    {
      const bool outer = std::abs(p[0]) < 10 && std::abs(p[1]) < 10;
      const bool hole = std::abs(p[0]) < 4 && std::abs(p[1]) < 4;
      return outer && !hole;
    },
    none);
  EXPECT_EQ(r.Expected, 3u * (20u * 20u - 8u * 8u));
  EXPECT_EQ(r.Disagreements, 0u);
  const Comparison p = Compare(
    pairLabels, grid, 1,
    [](const double* q)
    { return std::abs(q[1]) < 3 && ((q[0] > -10 && q[0] < -2) || (q[0] > 2 && q[0] < 10)); },
    none);
  EXPECT_EQ(p.Expected, 3u * 2u * 8u * 6u);
  EXPECT_EQ(p.Disagreements, 0u);
}

// Contour planes between the grid's slices: each slice takes the nearest plane's contours.
TEST(ContourRasterizer, ContoursBetweenSlicesGoToTheNearestSlice)
{
  // Planes at z = 0.5 (wide square) and 2.5 (narrow square), grid slices at 0, 1, 2, 3:
  // slabs [-0.5, 1.5) and [1.5, 3.5), so slices 0 and 1 are wide, 2 and 3 narrow.
  Structure s;
  s.Contours.push_back(Rectangle(-5, 5, -5, 5, 0.5));
  s.Contours.push_back(Rectangle(-2, 2, -2, 2, 2.5));
  const double origin[3] = { -6.5, -6.5, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
  const ImageGrid grid = AxialGrid(14, 14, 6, origin, spacing);
  std::vector<uint16_t> labels;
  const auto result = RasterizeStructures({ s }, grid, labels);
  std::vector<std::size_t> perSlice(6, 0);
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    perSlice[i / (14 * 14)] += labels[i] == 1;
  }
  EXPECT_EQ(perSlice[0], 100u); // centres -4.5 ... 4.5: 10 x 10
  EXPECT_EQ(perSlice[1], 100u);
  EXPECT_EQ(perSlice[2], 16u); // -1.5 ... 1.5: 4 x 4
  EXPECT_EQ(perSlice[3], 16u);
  EXPECT_EQ(perSlice[4], 0u) << "beyond half a gap past the last plane";
  EXPECT_EQ(perSlice[5], 0u);
  EXPECT_EQ(result[0].PlanesOutsideGrid, 0u);

  // One plane alone, at z = 1.4: its slab is the grid's slice spacing, so it lands on the
  // nearest slice (z = 1) only.
  Structure single;
  single.Contours.push_back(Rectangle(-5, 5, -5, 5, 1.4));
  RasterizeStructures({ single }, grid, labels);
  std::fill(perSlice.begin(), perSlice.end(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    perSlice[i / (14 * 14)] += labels[i] == 1;
  }
  EXPECT_EQ(perSlice[0], 0u);
  EXPECT_EQ(perSlice[1], 100u);
  EXPECT_EQ(perSlice[2], 0u);
}

// A break in the ROI (a gap over 1.5 x the median): the planes either side reach half the
// median gap, not half-way across the break.
TEST(ContourRasterizer, ABreakBetweenPlanesIsNotFilled)
{
  Structure s;
  for (double z : { 0.0, 2.0, 4.0, 20.0, 22.0 })
  {
    s.Contours.push_back(Rectangle(-3, 3, -3, 3, z));
  }
  const ContourStack stack(s, 1.0);
  ASSERT_EQ(stack.GetPlanes().size(), 5u);
  EXPECT_NEAR(stack.GetPlanes()[2].Above, 1.0, 1e-12);
  EXPECT_NEAR(stack.GetPlanes()[3].Below, 1.0, 1e-12);
  EXPECT_NEAR(stack.Volume(), 5 * 36.0 * 2.0, 1e-9);
  const double inBreak[3] = { 0.0, 0.0, 12.0 }, inSlab[3] = { 0.0, 0.0, 4.9 };
  EXPECT_FALSE(stack.Inside(inBreak));
  EXPECT_TRUE(stack.Inside(inSlab));
}

// An oblique grid (rotated about two axes, anisotropic spacing) against the same prism: every
// voxel centre is labelled exactly where it lies in the prism's volume.
TEST(ContourRasterizer, ObliqueGrid)
{
  Structure prism;
  for (int k = -5; k <= 5; ++k)
  {
    prism.Contours.push_back(Rectangle(-10, 10, -8, 8, 2.0 * k));
  }
  const double a = 30.0 * Pi / 180.0, b = 20.0 * Pi / 180.0;
  // R = Rz(a) * Rx(b), row-major; its columns are the grid's axes.
  const double rz[9] = { std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1 };
  const double rx[9] = { 1, 0, 0, 0, std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b) };
  double direction[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = 0.0;
      for (int m = 0; m < 3; ++m)
      {
        direction[3 * r + c] += rz[3 * r + m] * rx[3 * m + c];
      }
    }
  }
  const int dims[3] = { 50, 50, 40 };
  const double spacing[3] = { 0.7, 0.9, 1.1 };
  // Centre the grid on the origin.
  double origin[3];
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      origin[r] -= direction[3 * r + c] * spacing[c] * 0.5 * (dims[c] - 1);
    }
  }
  ImageGrid grid;
  ASSERT_TRUE(ImageGrid::FromGeometry(dims, origin, spacing, direction, grid));
  std::vector<uint16_t> labels;
  const auto result = RasterizeStructures({ prism }, grid, labels);
  const Comparison c = Compare(
    labels, grid, 1,
    [](const double* p)
    { return std::abs(p[0]) < 10 && std::abs(p[1]) < 8 && p[2] >= -11 && p[2] < 11; },
    [](const double* p)
    {
      return std::min({ std::abs(std::abs(p[0]) - 10), std::abs(std::abs(p[1]) - 8),
        std::abs(p[2] + 11), std::abs(p[2] - 11) });
    });
  EXPECT_GT(c.Expected, 5000u);
  EXPECT_EQ(c.Disagreements, 0u);
  EXPECT_EQ(result[0].Voxels, c.Labelled);
  // The label's volume against the prism's 20 x 16 x 22 mm: within a few per cent.
  const double voxel = spacing[0] * spacing[1] * spacing[2];
  EXPECT_NEAR(c.Labelled * voxel, 20.0 * 16.0 * 22.0, 0.03 * 20.0 * 16.0 * 22.0);
}

// Contours that are not axial (sagittal planes, normal along x): tested in their own plane.
TEST(ContourRasterizer, SagittalContours)
{
  Structure s;
  for (int k = 0; k < 5; ++k)
  {
    Contour c;
    const double x = 2.0 * k;
    c.Points = { x, -4, -6, x, 4, -6, x, 4, 6, x, -4, 6 };
    s.Contours.push_back(c);
  }
  const double origin[3] = { -3.5, -7.5, -9.5 }, spacing[3] = { 1.0, 1.0, 1.0 };
  const ImageGrid grid = AxialGrid(16, 16, 20, origin, spacing);
  std::vector<uint16_t> labels;
  RasterizeStructures({ s }, grid, labels);
  const Comparison c = Compare(
    labels, grid, 1,
    [](const double* p)
    { return p[0] >= -1 && p[0] < 9 && std::abs(p[1]) < 4 && std::abs(p[2]) < 6; },
    [](const double*) { return 1.0; });
  EXPECT_EQ(c.Expected, 10u * 8u * 12u);
  EXPECT_EQ(c.Disagreements, 0u);
}

// Two structures sharing voxels: the later one keeps them, the earlier one's count says so.
TEST(ContourRasterizer, OverlapGoesToTheLaterStructure)
{
  Structure big, small;
  big.Name = "Body";
  small.Name = "GTV";
  for (int k = 0; k < 3; ++k)
  {
    big.Contours.push_back(Rectangle(-10, 10, -10, 10, 2.0 * k));
    small.Contours.push_back(Rectangle(-3, 3, -3, 3, 2.0 * k));
  }
  const double origin[3] = { -12.5, -12.5, 0.0 }, spacing[3] = { 1.0, 1.0, 2.0 };
  const ImageGrid grid = AxialGrid(26, 26, 3, origin, spacing);
  std::vector<uint16_t> labels;
  const auto result = RasterizeStructures({ big, small }, grid, labels);
  ASSERT_EQ(result.size(), 2u);
  EXPECT_EQ(result[1].Label, 2);
  EXPECT_EQ(result[1].Voxels, 3u * 36u);
  EXPECT_EQ(result[0].Voxels, 3u * (400u - 36u));
  EXPECT_EQ(result[0].OverlapVoxels, 3u * 36u);
  EXPECT_NE(result[0].Warning.find("later structure"), std::string::npos) << result[0].Warning;
  EXPECT_TRUE(result[1].Warning.empty()) << result[1].Warning;
}

// What is not an area gets no voxels and a warning that says why.
TEST(ContourRasterizer, NoContoursPointsOpenAndDegenerateContours)
{
  Structure empty, points, mixed;
  empty.Name = "empty";
  Contour point;
  point.Type = ContourType::Point;
  point.Points = { 0, 0, 0 };
  points.Contours = { point, point };
  Contour open = Rectangle(-5, 5, -5, 5, 0);
  open.Type = ContourType::OpenPlanar;
  Contour line;
  line.Points = { 0, 0, 0, 1, 1, 0, 2, 2, 0 }; // collinear: no area
  Contour tilted;
  tilted.Points = { -5, -5, 0, 5, -5, 0, 5, 5, 3, -5, 5, 3 }; // 17 degrees off axial
  mixed.Contours = { Rectangle(-5, 5, -5, 5, 0), open, line, tilted, point };
  const double origin[3] = { -6.5, -6.5, -1.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
  const ImageGrid grid = AxialGrid(14, 14, 3, origin, spacing);
  std::vector<uint16_t> labels;
  const auto result = RasterizeStructures({ empty, points, mixed }, grid, labels);
  EXPECT_EQ(result[0].Voxels, 0u);
  EXPECT_NE(result[0].Warning.find("no contours"), std::string::npos) << result[0].Warning;
  EXPECT_EQ(result[1].Voxels, 0u);
  EXPECT_NE(result[1].Warning.find("2 POINT"), std::string::npos) << result[1].Warning;
  EXPECT_EQ(result[2].Voxels, 100u) << "the one square, on the slice z = 0 only";
  EXPECT_NE(result[2].Warning.find("1 open"), std::string::npos) << result[2].Warning;
  EXPECT_NE(
    result[2].Warning.find("1 closed contours with under 3 points or no area"), std::string::npos)
    << result[2].Warning;
  EXPECT_NE(result[2].Warning.find("1 contours are not parallel"), std::string::npos)
    << result[2].Warning;
  const ContourStack stack(mixed, 1.0);
  EXPECT_EQ(stack.GetCounts().ClosedPlanar, 1u);
  EXPECT_EQ(stack.GetCounts().Points, 1u);
}

// Contour planes beyond the grid's slices: counted and warned about, the rest rasterised.
TEST(ContourRasterizer, PlanesOutsideTheGrid)
{
  Structure s;
  for (int k = 0; k < 10; ++k)
  {
    s.Contours.push_back(Rectangle(-3, 3, -3, 3, 2.0 * k));
  }
  const double origin[3] = { -4.5, -4.5, 0.0 }, spacing[3] = { 1.0, 1.0, 2.0 };
  const ImageGrid grid = AxialGrid(10, 10, 4, origin, spacing); // z = 0, 2, 4, 6
  std::vector<uint16_t> labels;
  const auto result = RasterizeStructures({ s }, grid, labels);
  EXPECT_EQ(result[0].PlanesOutsideGrid, 6u);
  EXPECT_EQ(result[0].Voxels, 4u * 36u);
  EXPECT_NE(result[0].Warning.find("6 of its 10 contour planes lie outside"), std::string::npos)
    << result[0].Warning;
}

// The label map is filled a row at a time (scanlines); it must agree with the point test
// (ContourStack::Inside) at every voxel centre: concave stars with holes, planes turning from
// slice to slice, on an oblique grid whose rows cross several planes.
TEST(ContourRasterizer, ScanlinesAgreeWithThePointTest)
{
  Structure stars;
  for (int k = 0; k < 8; ++k)
  {
    Contour star, hole;
    const double z = 1.5 * k, turn = 0.2 * k;
    for (int p = 0; p < 22; ++p)
    {
      const double r = p % 2 ? 4.0 : 11.0, a = 2.0 * Pi * p / 22.0 + turn;
      star.Points.insert(star.Points.end(), { r * std::cos(a), r * std::sin(a), z });
    }
    hole = Rectangle(-1.7, 1.3, -1.1, 2.1, z);
    stars.Contours.push_back(star);
    stars.Contours.push_back(hole);
  }
  const double a = 0.37, b = 0.61; // radians: Rz(a) Ry(b), so rows (axis i) climb in z
  const double direction[9] = { std::cos(a) * std::cos(b), -std::sin(a), std::cos(a) * std::sin(b),
    std::sin(a) * std::cos(b), std::cos(a), std::sin(a) * std::sin(b), -std::sin(b), 0.0,
    std::cos(b) };
  const int dims[3] = { 45, 41, 37 };
  const double spacing[3] = { 0.61, 0.67, 0.73 }, origin[3] = { -12.3, -8.9, -6.1 };
  ImageGrid grid;
  ASSERT_TRUE(ImageGrid::FromGeometry(dims, origin, spacing, direction, grid));
  std::vector<uint16_t> labels;
  const auto result = RasterizeStructures({ stars }, grid, labels);
  const ContourStack stack(stars, 1.0);
  std::size_t inside = 0, disagreements = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double index[3] = { double(i), double(j), double(k) };
        double w[3];
        grid.ToWorld(index, w);
        const bool expected = stack.Inside(w);
        inside += expected;
        disagreements += expected != (labels[(std::size_t(k) * dims[1] + j) * dims[0] + i] == 1);
      }
    }
  }
  EXPECT_GT(inside, 3000u);
  EXPECT_EQ(disagreements, 0u) << inside << " voxels inside by the point test";
  EXPECT_EQ(result[0].Voxels, inside);
}
