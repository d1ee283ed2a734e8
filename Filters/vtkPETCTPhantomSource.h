// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPETCTPhantomSource
 * @brief   synthetic whole-body PET-CT study: a CT in Hounsfield units and a PET in SUV
 *
 * Two outputs on one world frame (millimetres, z from mid-thigh up to the top of the head,
 * y from anterior to posterior): port 0 is a CT ("HU": air -1000, lungs about -800, fat
 * -100, soft tissue and organs 10 to 60, bone up to +1400), port 1 a PET on its own,
 * coarser grid ("SUV": background about 1, liver 2.5, brain, heart, kidneys and bladder hot,
 * and lesions of SUV 4.5 to 12 in the lung, liver, spine, neck and a thigh sarcoma, several
 * of them in uptake ranges shared with normal organs, as in the paper's data).
 *
 * Both grids are centred on the body; each has its own dimensions and spacing. The output is
 * deterministic: the optional noise is a hash of the voxel index, not a random generator.
 * Edges are antialiased over half a CT voxel; PET edges are blurred over about one PET voxel
 * (at least 6 mm) as a scanner's point spread would.
 *
 * @sa vtkDualVisibilityHistogramFilter
 */
#ifndef vtkPETCTPhantomSource_h
#define vtkPETCTPhantomSource_h

#include "DualVisibilityFiltersModule.h"
#include "vtkImageAlgorithm.h"

class DUALVISIBILITYFILTERS_EXPORT vtkPETCTPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkPETCTPhantomSource* New();
  vtkTypeMacro(vtkPETCTPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * CT grid: number of voxels and spacing (mm). Default 128 x 80 x 232 at 4 mm, which
   * covers the body (510 x 316 x 924 mm).
   */
  vtkSetVector3Macro(CTDimensions, int);
  vtkGetVector3Macro(CTDimensions, int);
  vtkSetVector3Macro(CTSpacing, double);
  vtkGetVector3Macro(CTSpacing, double);
  ///@}

  ///@{
  /**
   * PET grid: number of voxels and spacing (mm). Default 64 x 40 x 116 at 8 mm.
   */
  vtkSetVector3Macro(PETDimensions, int);
  vtkGetVector3Macro(PETDimensions, int);
  vtkSetVector3Macro(PETSpacing, double);
  vtkGetVector3Macro(PETSpacing, double);
  ///@}

  ///@{
  /**
   * Deterministic noise: about 15 HU on the CT and 10% of the uptake on the PET. Default on.
   */
  vtkSetMacro(Noise, bool);
  vtkGetMacro(Noise, bool);
  vtkBooleanMacro(Noise, bool);
  ///@}

  /**
   * Sets both grids' spacing so that they cover the body with their current dimensions.
   */
  void FitSpacingToBody();

  /**
   * The body's bounds in world coordinates (mm), arms and head included.
   */
  static void GetBodyBounds(double bounds[6]);

protected:
  vtkPETCTPhantomSource();
  ~vtkPETCTPhantomSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int CTDimensions[3];
  double CTSpacing[3];
  int PETDimensions[3];
  double PETSpacing[3];
  bool Noise = true;

private:
  vtkPETCTPhantomSource(const vtkPETCTPhantomSource&) = delete;
  void operator=(const vtkPETCTPhantomSource&) = delete;
};

#endif
