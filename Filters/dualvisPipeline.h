// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Pipeline helpers for our filters.
#ifndef dualvisPipeline_h
#define dualvisPipeline_h

#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationIntegerVectorKey.h>
#include <vtkInformationVector.h>
#include <vtkStreamingDemandDrivenPipeline.h>

namespace dualvis
{

/// Asks for the whole extent of every connected image on input ports [0, ports): rays and
/// world-space resampling may reach any voxel.
inline void RequestWholeExtents(vtkInformationVector** inputVector, int ports)
{
  for (int port = 0; port < ports; ++port)
  {
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      vtkInformation* info = inputVector[port]->GetInformationObject(c);
      if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
    }
  }
}

/// Gives an output the grid of an input image: whole extent, spacing, origin, direction.
inline void CopyGridInformation(vtkInformation* from, vtkInformation* to)
{
  to->CopyEntry(from, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  for (vtkInformationKey* key : { static_cast<vtkInformationKey*>(vtkDataObject::SPACING()),
         static_cast<vtkInformationKey*>(vtkDataObject::ORIGIN()),
         static_cast<vtkInformationKey*>(vtkDataObject::DIRECTION()) })
  {
    if (from->Has(key))
    {
      to->CopyEntry(from, key);
    }
  }
}

} // namespace dualvis

#endif
