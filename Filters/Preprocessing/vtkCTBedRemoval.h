// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCTBedRemoval
 * @brief   removes the scanner table, linen and air from a CT: keeps the body
 *
 * Input port 0: a CT in Hounsfield units. Input port 1 (optional): a bed template, a CT of
 * the empty table in the same world frame (any grid: it is sampled trilinearly at the CT's
 * points, air outside it).
 *
 * Steps (the paper's "adaptive thresholding and image subtraction from a bed template"):
 * 1. threshold: voxels above the body threshold are candidates. ThresholdMode OTSU (default):
 *    Otsu's threshold of the HU histogram clipped to [-1024, 400], kept within [-800, -250]
 *    so that a crop with little air still separates air from fat; FIXED: BodyThreshold
 *    (default -500 HU);
 * 2. template subtraction (with a template): voxels where the template is above the
 *    threshold (the table) stop being candidates;
 * 3. optional opening (OpeningRadius > 0 mm): the candidates are eroded by a box of that
 *    half-size before step 4 and dilated back after it (within the candidates), which cuts
 *    attachments thinner than about twice the radius (a strap or fold of linen between the
 *    body and the table); it also rounds the body's corners (the phantom at 8 mm voxels with
 *    an 8 mm radius loses about 4 % of its voxels). It does not separate a table pressed flat
 *    against the back: that needs the template;
 * 4. the largest 6-connected component is the body;
 * 5. holes are filled slice by slice (k planes, the acquisition's slices): lungs, bowel gas
 *    and anything the body surrounds in a slice belong to it.
 *
 * Output port 0: the cleaned CT (float, named as the input's scalars): the input inside the
 * body, BackgroundValue (default -1000 HU) outside. Output port 1: the body mask, unsigned
 * char "BodyMask", 1 inside. Both carry field data BodyThresholdHU, BodyVoxelCount,
 * RemovedVoxelCount (candidates not in the body: table, linen, other objects) and
 * TemplateVoxelCount (candidates removed by the template).
 *
 * What it does not do: tell a limb that touches nothing from the table when both are
 * separate components (the smaller is dropped: a crop that cuts the body in two keeps only
 * the larger part), or remove a table fused to the body without a template or an opening.
 *
 * @sa vtkPETCTDICOMReader vtkResamplePETToCTGrid
 */
#ifndef vtkCTBedRemoval_h
#define vtkCTBedRemoval_h

#include "DualVisibilityPreprocessingModule.h"
#include "vtkImageAlgorithm.h"

class DUALVISIBILITYPREPROCESSING_EXPORT vtkCTBedRemoval : public vtkImageAlgorithm
{
public:
  static vtkCTBedRemoval* New();
  vtkTypeMacro(vtkCTBedRemoval, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of ThresholdMode.
  enum ThresholdModes
  {
    OTSU = 0,
    FIXED = 1
  };

  ///@{
  /**
   * Connections: the CT (port 0) and the optional bed template (port 1).
   */
  void SetCTConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetBedTemplateConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetCTData(vtkDataObject* data) { this->SetInputDataObject(0, data); }
  void SetBedTemplateData(vtkDataObject* data) { this->SetInputDataObject(1, data); }
  ///@}

  ///@{
  /**
   * How the body threshold is found: OTSU (default) or FIXED (BodyThreshold).
   */
  vtkSetClampMacro(ThresholdMode, int, OTSU, FIXED);
  vtkGetMacro(ThresholdMode, int);
  void SetThresholdModeToOtsu() { this->SetThresholdMode(OTSU); }
  void SetThresholdModeToFixed() { this->SetThresholdMode(FIXED); }
  ///@}

  ///@{
  /**
   * The body threshold in HU for ThresholdMode FIXED. Default -500.
   */
  vtkSetMacro(BodyThreshold, double);
  vtkGetMacro(BodyThreshold, double);
  ///@}

  ///@{
  /**
   * Half-size (mm) of the box of the opening that detaches thin structures from the body.
   * Default 0 (no opening).
   */
  vtkSetClampMacro(OpeningRadius, double, 0.0, 100.0);
  vtkGetMacro(OpeningRadius, double);
  ///@}

  ///@{
  /**
   * Fill holes slice by slice. Default on.
   */
  vtkSetMacro(FillHoles, bool);
  vtkGetMacro(FillHoles, bool);
  vtkBooleanMacro(FillHoles, bool);
  ///@}

  ///@{
  /**
   * The value outside the body in the cleaned CT. Default -1000 (air).
   */
  vtkSetMacro(BackgroundValue, double);
  vtkGetMacro(BackgroundValue, double);
  ///@}

  ///@{
  /**
   * Results of the last update: the threshold used (HU) and the voxel counts.
   */
  vtkGetMacro(ThresholdUsed, double);
  vtkGetMacro(BodyVoxelCount, vtkIdType);
  vtkGetMacro(RemovedVoxelCount, vtkIdType);
  vtkGetMacro(TemplateVoxelCount, vtkIdType);
  ///@}

protected:
  vtkCTBedRemoval();
  ~vtkCTBedRemoval() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ThresholdMode = OTSU;
  double BodyThreshold = -500.0;
  double OpeningRadius = 0.0;
  bool FillHoles = true;
  double BackgroundValue = -1000.0;
  double ThresholdUsed = 0.0;
  vtkIdType BodyVoxelCount = 0;
  vtkIdType RemovedVoxelCount = 0;
  vtkIdType TemplateVoxelCount = 0;

private:
  vtkCTBedRemoval(const vtkCTBedRemoval&) = delete;
  void operator=(const vtkCTBedRemoval&) = delete;
};

#endif
