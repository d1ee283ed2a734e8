// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Empty-space skipping checks shared by the synthetic and the real-data tests (issue 9): one
// render's image bytes and table cells, and the bit-identity of skipping on against off.
#ifndef dualvisSkippingCheck_h
#define dualvisSkippingCheck_h

#include <vtkType.h>

#include <string>
#include <vector>

namespace dualvis
{
namespace test
{
class GPUScene;

/// What one render produced: the window's RGBA bytes and every cell of the histogram table.
struct Frame
{
  std::vector<unsigned char> Pixels;
  std::vector<double> Table;
  double Totals[2] = { 0, 0 };
  vtkTypeUInt64 Skipped = 0, Taken = 0, EmptyRays = 0;
  std::string OffReason;
  double Seconds = 0; // the render's wall-clock time
};

/// Renders @a scene with skipping on or off and reads back everything it produced.
Frame RenderFrame(GPUScene& scene, bool skipping);

/// Renders with skipping off, then on, then off again (with @a skippingFirst: on, off, on, so
/// that the first render after a transfer-function edit is the skipping one; without
/// @a repeat, the third render is left out), expects them bit-identical (image bytes, every
/// table cell, both totals) and, with @a mustSkip, that skipping ran and skipped something;
/// prints the totals, counts and render times under @a what. Returns the (first) frame with
/// skipping on.
Frame ExpectBitIdentical(GPUScene& scene, const std::string& what, bool mustSkip = true,
  bool skippingFirst = false, bool repeat = true);

} // namespace test
} // namespace dualvis

#endif
