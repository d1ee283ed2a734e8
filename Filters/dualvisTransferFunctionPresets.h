// Transfer function presets for PET-CT: what the demo, the examples and the image tests
// draw with, and a starting point for users.
#ifndef dualvisTransferFunctionPresets_h
#define dualvisTransferFunctionPresets_h

#include "DualVisibilityFiltersModule.h"

#include <vtkSmartPointer.h>

class vtkVolumeProperty;

namespace dualvis
{

/// CT in HU: air and lungs transparent, soft tissue faint and skin-coloured, bone bright.
DUALVISIBILITYFILTERS_EXPORT vtkSmartPointer<vtkVolumeProperty> MakeCTPreset(
  double unitDistance = 4.0);

/// PET in SUV: background transparent, uptake above SUV 2 in a "hot metal" ramp, SUV 10
/// and above nearly opaque.
DUALVISIBILITYFILTERS_EXPORT vtkSmartPointer<vtkVolumeProperty> MakePETPreset(
  double unitDistance = 4.0);

} // namespace dualvis

#endif
