// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/PieceOrder.h"

#include <algorithm>
#include <cmath>

namespace dualvis
{
namespace
{
bool IsEmpty(const PieceBox& b)
{
  return b[0] > b[1] || b[2] > b[3] || b[4] > b[5];
}

// Appends @a set (indices into @a boxes) in front-to-back order; false if some subset has no
// separating plane.
bool Order(const std::vector<PieceBox>& boxes, std::vector<int> set, const double eye[3],
  const double direction[3], bool parallel, std::vector<int>& out)
{
  if (set.size() <= 1)
  {
    out.insert(out.end(), set.begin(), set.end());
    return true;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int candidate : set)
    {
      // A plane through one box's upper face: every box must end at it or begin at it.
      const double v = boxes[candidate][2 * axis + 1];
      const double tolerance = 1e-9 * std::max(1.0, std::abs(v));
      std::vector<int> below, above;
      bool separates = true;
      for (int i : set)
      {
        if (boxes[i][2 * axis + 1] <= v + tolerance)
        {
          below.push_back(i);
        }
        else if (boxes[i][2 * axis] >= v - tolerance)
        {
          above.push_back(i);
        }
        else
        {
          separates = false;
          break;
        }
      }
      if (!separates || below.empty() || above.empty())
      {
        continue;
      }
      const bool belowFirst = parallel ? direction[axis] >= 0.0 : eye[axis] <= v;
      return Order(boxes, belowFirst ? below : above, eye, direction, parallel, out) &&
        Order(boxes, belowFirst ? above : below, eye, direction, parallel, out);
    }
  }
  return false;
}
} // namespace

PieceOrderResult OrderPieces(
  const std::vector<PieceBox>& boxes, const double eye[3], const double direction[3], bool parallel)
{
  PieceOrderResult result;
  std::vector<int> set;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
  {
    if (!IsEmpty(boxes[i]))
    {
      set.push_back(i);
    }
  }
  if (!Order(boxes, set, eye, direction, parallel, result.FrontToBack))
  {
    result.FrontToBack.clear();
    result.Problem = "the ranks' pieces overlap: no plane separates them, so no visibility "
                     "order exists";
  }
  return result;
}

std::vector<float> FrontTransparency(const std::vector<std::vector<float>>& alphas,
  const std::vector<int>& order, int piece, std::size_t pixels)
{
  std::vector<float> front(pixels, 1.0f);
  for (int i : order)
  {
    if (i == piece)
    {
      break;
    }
    const std::vector<float>& alpha = alphas[i];
    for (std::size_t p = 0; p < pixels && p < alpha.size(); ++p)
    {
      front[p] *= 1.0f - alpha[p];
    }
  }
  return front;
}

} // namespace dualvis
