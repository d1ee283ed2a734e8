// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The ranks' visibility order (dualvis/PieceOrder.h) against brute force: for kd-tree splits of
// a box and many eyes, every ray from the eye meets the pieces in the order given (the entry
// distances along the ray grow); overlapping pieces are refused; T_front is the product of
// (1 - alpha) of the pieces in front, 1 for the first.
#include "dualvis/PieceOrder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace dualvis;

namespace
{
// Splits @a box recursively along its longest axis into @a n pieces (as VTK's extent
// translator does), the cut at a fraction @a cut of the length.
void Split(const PieceBox& box, int n, std::mt19937& random, std::vector<PieceBox>& out)
{
  if (n == 1)
  {
    out.push_back(box);
    return;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (box[2 * a + 1] - box[2 * a] > box[2 * axis + 1] - box[2 * axis])
    {
      axis = a;
    }
  }
  const double cut = std::uniform_real_distribution<double>(0.3, 0.7)(random);
  const double v = box[2 * axis] + cut * (box[2 * axis + 1] - box[2 * axis]);
  PieceBox low = box, high = box;
  low[2 * axis + 1] = v;
  high[2 * axis] = v;
  Split(low, n / 2, random, out);
  Split(high, n - n / 2, random, out);
}

// Where the ray from @a eye along @a dir enters @a b (slab method); infinity if it misses.
double Entry(const PieceBox& b, const double eye[3], const double dir[3])
{
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(dir[a]) < 1e-15)
    {
      if (eye[a] < b[2 * a] || eye[a] > b[2 * a + 1])
      {
        return std::numeric_limits<double>::infinity();
      }
      continue;
    }
    double ta = (b[2 * a] - eye[a]) / dir[a], tb = (b[2 * a + 1] - eye[a]) / dir[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 < t1 ? t0 : std::numeric_limits<double>::infinity();
}
} // namespace

TEST(PieceOrder, EveryRayMeetsThePiecesInOrder)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> far(-3000.0, 3000.0), near(-0.5, 0.5);
  for (int pieces : { 2, 3, 4, 5, 8 })
  {
    std::vector<PieceBox> boxes;
    Split({ -250, 250, -150, 150, 0, 900 }, pieces, random, boxes);
    for (int trial = 0; trial < 200; ++trial)
    {
      const double eye[3] = { far(random), far(random), far(random) };
      const double none[3] = { 0, 0, 0 };
      const PieceOrderResult order = OrderPieces(boxes, eye, none, false);
      ASSERT_EQ(order.Problem, "");
      ASSERT_EQ(order.FrontToBack.size(), boxes.size());
      for (int ray = 0; ray < 50; ++ray)
      {
        // A ray towards a random point of the whole box.
        const double target[3] = { 250 * 2 * near(random), 150 * 2 * near(random),
          450 + 900 * near(random) };
        const double dir[3] = { target[0] - eye[0], target[1] - eye[1], target[2] - eye[2] };
        double last = -1.0;
        for (int i : order.FrontToBack)
        {
          const double t = Entry(boxes[i], eye, dir);
          if (std::isinf(t))
          {
            continue;
          }
          EXPECT_GE(t, last - 1e-9) << pieces << " pieces, piece " << i << " out of order";
          last = t;
        }
      }
    }
  }
}

TEST(PieceOrder, ParallelProjectionFollowsTheDirection)
{
  const std::vector<PieceBox> boxes = { { 0, 1, 0, 1, 1, 2 }, { 0, 1, 0, 1, 0, 1 } };
  const double eye[3] = { 0, 0, 0 };
  const double down[3] = { 0, 0, -1 }, up[3] = { 0, 0, 1 };
  EXPECT_EQ(OrderPieces(boxes, eye, down, true).FrontToBack, (std::vector<int>{ 0, 1 }));
  EXPECT_EQ(OrderPieces(boxes, eye, up, true).FrontToBack, (std::vector<int>{ 1, 0 }));
}

TEST(PieceOrder, EmptyPiecesAreLeftOutAndOverlapsRefused)
{
  const double eye[3] = { 0, 0, -10 }, none[3] = { 0, 0, 0 };
  const std::vector<PieceBox> withEmpty = { { 1, 0, 1, 0, 1, 0 }, { 0, 1, 0, 1, 0, 1 } };
  EXPECT_EQ(OrderPieces(withEmpty, eye, none, false).FrontToBack, (std::vector<int>{ 1 }));
  const std::vector<PieceBox> overlapping = { { 0, 2, 0, 1, 0, 1 }, { 1, 3, 0, 1, 0.5, 2 } };
  const PieceOrderResult refused = OrderPieces(overlapping, eye, none, false);
  EXPECT_TRUE(refused.FrontToBack.empty());
  EXPECT_NE(refused.Problem.find("overlap"), std::string::npos);
}

TEST(PieceOrder, FrontTransparencyIsTheProductInFront)
{
  const std::vector<std::vector<float>> alphas = { { 0.5f, 0.0f }, { 0.25f, 1.0f },
    { 0.9f, 0.3f } };
  const std::vector<int> order = { 2, 0, 1 };
  EXPECT_EQ(FrontTransparency(alphas, order, 2, 2), (std::vector<float>{ 1.0f, 1.0f }));
  const std::vector<float> behindTwo = FrontTransparency(alphas, order, 1, 2);
  EXPECT_FLOAT_EQ(behindTwo[0], 0.1f * 0.5f);
  EXPECT_FLOAT_EQ(behindTwo[1], 0.7f * 1.0f);
}
