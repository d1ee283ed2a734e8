// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The core's headers compile without VTK: this executable links DualVisibility::Core and
// GoogleTest only, and no VTK header may be reachable from its include path.
#include "dualvis/ContourRasterizer.h"
#include "dualvis/ContourStack.h"
#include "dualvis/EmptySpace.h"
#include "dualvis/HistogramSettings.h"
#include "dualvis/ImageGrid.h"
#include "dualvis/TransferFunctionOptimizer.h"
#include "dualvis/TransferFunctionTable.h"
#include "dualvis/TrilinearSampler.h"
#include "dualvis/VisibilityMath.h"
#include "dualvis/VisibilityRayCaster.h"

#include <gtest/gtest.h>

#if __has_include(<vtkVersion.h>) || __has_include(<vtkObject.h>)
#error "a VTK header is on the core tests' include path: the core must not depend on VTK"
#endif

TEST(CoreIsVTKFree, HeadersCompileWithoutVTK)
{
  // Reaching this test is the check: the headers above compiled and linked without VTK.
  EXPECT_EQ(dualvis::TransferFunctionTable::Size, 4096);
}
