// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Transfer functions that neither the CPU reference nor VTK's GPU tables can sample.
#ifndef dualvisTransferFunctionCheck_h
#define dualvisTransferFunctionCheck_h

#include "DualVisibilityFiltersModule.h"

#include <string>

class vtkVolumeProperty;

namespace dualvis
{

/// Names the first transfer function of component 0 (scalar opacity, colour or gray, gradient
/// opacity) with a point whose scalar or value is not finite, e.g. "the CT scalar opacity
/// transfer function has a point at scalar inf". Empty when every point is finite.
///
/// Such a function usually comes from a range that includes an infinite voxel
/// (vtkDataArray::GetRange does): every finite scalar then maps to the first point's opacity,
/// and VTK's lookup tables span an infinite range, so both images and histograms are wrong.
DUALVISIBILITYFILTERS_EXPORT std::string FindNonFiniteTransferFunctionPoint(
  vtkVolumeProperty* property, const std::string& modality);

} // namespace dualvis

#endif
