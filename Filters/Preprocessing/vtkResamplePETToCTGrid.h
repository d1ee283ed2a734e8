// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkResamplePETToCTGrid
 * @brief   resamples a PET (or any image) onto a CT's grid in world coordinates
 *
 * Input port 0: the PET (or any vtkImageData whose first scalar component is resampled).
 * Input port 1: the CT whose grid (extent, origin, spacing, direction matrix) the output
 * takes; only its geometry is used. Each output point is the PET's trilinear interpolation at
 * that point's world position, both images' direction matrices included. Points within half
 * a PET voxel outside its outermost samples (still inside its voxels, as a renderer draws
 * them) take the nearest edge value; points further out get OutsideValue (default 0 SUV).
 * (STS_001's CT crop starts 0.02 mm below the PET's last slice: without the half voxel its
 * whole first slice would read 0.) The output is float, named as the PET's
 * scalars, and carries the PET's field data (SUVFactor, FrameOfReferenceUID, ...).
 *
 * "The PET was resampled to the CT's dimensions" (the paper): this filter does that. The
 * renderer does not need it (both grids can be sampled in one world frame), but
 * voxel-by-voxel work (masks, statistics, fusion) does.
 *
 * A warning is given when the two inputs' field data name different FrameOfReferenceUIDs:
 * their world coordinates are then not the same frame.
 *
 * @sa vtkPETCTDICOMReader vtkCTBedRemoval
 */
#ifndef vtkResamplePETToCTGrid_h
#define vtkResamplePETToCTGrid_h

#include "DualVisibilityPreprocessingModule.h"
#include "vtkImageAlgorithm.h"

class DUALVISIBILITYPREPROCESSING_EXPORT vtkResamplePETToCTGrid : public vtkImageAlgorithm
{
public:
  static vtkResamplePETToCTGrid* New();
  vtkTypeMacro(vtkResamplePETToCTGrid, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Connections: the PET (port 0) and the CT that gives the grid (port 1).
   */
  void SetPETConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetCTConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPETData(vtkDataObject* data) { this->SetInputDataObject(0, data); }
  void SetCTData(vtkDataObject* data) { this->SetInputDataObject(1, data); }
  ///@}

  ///@{
  /**
   * Value of output points outside the PET's grid. Default 0.
   */
  vtkSetMacro(OutsideValue, double);
  vtkGetMacro(OutsideValue, double);
  ///@}

protected:
  vtkResamplePETToCTGrid();
  ~vtkResamplePETToCTGrid() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double OutsideValue = 0.0;

private:
  vtkResamplePETToCTGrid(const vtkResamplePETToCTGrid&) = delete;
  void operator=(const vtkResamplePETToCTGrid&) = delete;
};

#endif
