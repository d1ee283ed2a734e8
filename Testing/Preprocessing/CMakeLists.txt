# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests of DualVisibility::Preprocessing (Preprocessing.*); the proxies are in pvpython.io_proxies.
add_executable(DualVisibilityPreprocessingTests
  TestResamplePETToCTGrid.cxx
  TestCTBedRemoval.cxx)
target_link_libraries(DualVisibilityPreprocessingTests PRIVATE
  DualVisibilityTestHelpers DualVisibility::Preprocessing DualVisibility::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  GTest::gtest_main)
target_compile_options(DualVisibilityPreprocessingTests PRIVATE ${DUALVISIBILITY_WARNINGS})
gtest_discover_tests(DualVisibilityPreprocessingTests
  DISCOVERY_MODE PRE_TEST
  TEST_PREFIX "Preprocessing.")
