// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisSkippingCheck.h"

#include "dualvisGPUScene.h"
#include "vtkDualVisibilityVolumeMapper.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

namespace dualvis
{
namespace test
{

Frame RenderFrame(GPUScene& scene, bool skipping)
{
  scene.Mapper->SetEmptySpaceSkipping(skipping);
  const auto start = std::chrono::steady_clock::now();
  scene.Render();
  Frame frame;
  frame.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int* size = scene.Window->GetSize();
  vtkNew<vtkUnsignedCharArray> rgba;
  scene.Window->GetRGBACharPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgba);
  frame.Pixels.assign(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
  vtkTable* table = scene.Mapper->GetHistogramTable();
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      frame.Table.push_back(table->GetValue(r, c).ToDouble());
    }
  }
  frame.Totals[0] = scene.Mapper->GetTotalVisibility(0);
  frame.Totals[1] = scene.Mapper->GetTotalVisibility(1);
  frame.Skipped = scene.Mapper->GetLastSkippedSteps();
  frame.Taken = scene.Mapper->GetLastTakenSteps();
  frame.EmptyRays = scene.Mapper->GetLastEmptyRays();
  frame.OffReason = scene.Mapper->GetEmptySpaceSkippingOffReason();
  return frame;
}

Frame ExpectBitIdentical(
  GPUScene& scene, const std::string& what, bool mustSkip, bool skippingFirst, bool repeat)
{
  const Frame first = RenderFrame(scene, skippingFirst);
  EXPECT_TRUE(scene.Mapper->GetHistogramsValid())
    << what << ": " << scene.Mapper->GetInvalidReason();
  const Frame second = RenderFrame(scene, !skippingFirst);
  EXPECT_TRUE(scene.Mapper->GetHistogramsValid())
    << what << ": " << scene.Mapper->GetInvalidReason();
  const Frame& on = skippingFirst ? first : second;
  const Frame& off = skippingFirst ? second : first;
  std::cout << what << ": totals " << on.Totals[0] << " / " << on.Totals[1] << ", skipped steps "
            << on.Skipped << " of " << on.Skipped + on.Taken << ", empty rays " << on.EmptyRays
            << (on.OffReason.empty() ? "" : ", off: " + on.OffReason) << "; render " << on.Seconds
            << " s on, " << off.Seconds << " s off\n";
  EXPECT_GT(off.Totals[0] + off.Totals[1], 0.0) << what << ": the scene must show something";
  if (repeat)
  {
    const Frame third = RenderFrame(scene, skippingFirst);
    EXPECT_TRUE(first.Pixels == third.Pixels && first.Table == third.Table)
      << what << ": the same setting twice differs, the comparison means nothing";
  }
  std::size_t differentPixels = 0;
  for (std::size_t i = 0; i < on.Pixels.size() && i < off.Pixels.size(); ++i)
  {
    differentPixels += on.Pixels[i] != off.Pixels[i] ? 1 : 0;
  }
  EXPECT_EQ(on.Pixels.size(), off.Pixels.size()) << what;
  EXPECT_EQ(differentPixels, 0u) << what << ": image bytes differ with skipping on";
  EXPECT_TRUE(on.Table == off.Table) << what << ": histogram table differs with skipping on";
  EXPECT_EQ(on.Totals[0], off.Totals[0]) << what;
  EXPECT_EQ(on.Totals[1], off.Totals[1]) << what;
  if (mustSkip)
  {
    EXPECT_TRUE(on.OffReason.empty()) << what << ": " << on.OffReason;
    EXPECT_GT(on.Skipped + on.EmptyRays, 0u) << what << ": skipping did not engage";
  }
  EXPECT_EQ(off.Skipped + off.EmptyRays, 0u) << what << ": skipping off skipped";
  return on;
}

} // namespace test
} // namespace dualvis
