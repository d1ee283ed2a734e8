// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The volume that a set of slices of one DICOM series makes, in plain C++ (no GDCM, no VTK):
// sort along the slice normal, spacing from the positions, and the checks for tilt, missing,
// duplicated and uneven slices.
#ifndef dualvis_SeriesGeometry_h
#define dualvis_SeriesGeometry_h

#include "DualVisibilityCoreModule.h"
#include "dualvis/DICOMSliceHeader.h"

#include <cstddef>
#include <string>
#include <vector>

namespace dualvis
{
namespace dicom
{

/// The volume that a set of slices of one series makes.
struct SeriesGeometry
{
  std::string Error;              ///< "" when the slices make a volume
  std::string Warning;            ///< uneven spacing and other things worth saying
  std::vector<std::size_t> Order; ///< slice indices, sorted along the normal
  std::vector<double> Positions;  ///< position of each sorted slice along the normal (mm)
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; ///< row-major, columns = i, j, k axes
  int Dimensions[3] = { 0, 0, 0 };
  double GapMin = 0.0, GapMax = 0.0, GapMean = 0.0, GapMedian = 0.0;
  double MaxPositionDeviation = 0.0; ///< largest |position - uniform grid position| (mm)
};

/// Sorts @a slices along the slice normal (row x column direction) and works out the volume.
/// Refuses (Error) differing sizes or orientations, slices off the normal (gantry tilt),
/// duplicate positions and gaps over 1.5 x the median (missing slices). The volume uses the
/// mean gap; where that places a slice more than @a positionTolerance x the mean gap from its
/// recorded position (MaxPositionDeviation), Warning says so. Gap figures are filled either way.
DUALVISIBILITYCORE_EXPORT SeriesGeometry ComputeSeriesGeometry(
  const std::vector<SliceHeader>& slices, double positionTolerance);

} // namespace dicom
} // namespace dualvis

#endif
