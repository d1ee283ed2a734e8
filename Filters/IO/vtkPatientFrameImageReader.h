// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPatientFrameImageReader
 * @brief   reads a NIfTI or MetaImage volume into DICOM's patient frame (LPS, mm)
 *
 * NIfTI and DICOM point their world axes in opposite directions in x and y:
 *
 * - DICOM (and ITK, so MetaImage as ITK writes it) is LPS+: +x towards the patient's Left,
 *   +y Posterior, +z Superior.
 * - NIfTI's qform and sform give RAS+ coordinates: +x towards the patient's Right,
 *   +y Anterior, +z Superior.
 *
 * The same point has LPS (-x, -y, z) if its RAS is (x, y, z). VTK's vtkNIFTIImageReader
 * returns the image on its voxel grid (origin 0, no direction) and the qform/sform matrix
 * beside it; vtkMetaImageReader reads Offset and ElementSpacing but ignores TransformMatrix.
 * This reader applies them, so that a NIfTI or MetaImage volume lands where a DICOM series
 * of the same FrameOfReference lands (vtkPETCTDICOMReader):
 *
 * - NIfTI (.nii, .nii.gz, .hdr/.img): world_LPS = diag(-1,-1,1) * M * (origin + spacing *
 *   ijk), M the qform (MatrixSource QFORM) or the sform (SFORM); AUTOMATIC (default) takes
 *   the qform where its code is set, else the sform, else refuses (a NIfTI without either
 *   has no patient frame; say QFORM or SFORM to take the reader's identity). A sform with
 *   shear is refused; its scaling goes into the spacing. scl_slope/scl_inter are applied
 *   (float output) when they are not 1 and 0.
 * - MetaImage (.mha, .mhd): world_LPS = Offset + TransformMatrix * (spacing * ijk), with
 *   TransformMatrix read column by column as ITK writes it (each triple one axis' direction)
 *   and LPS as ITK's world frame. A MetaImage from another tool that is not LPS cannot be
 *   told apart: AnatomicalOrientation is copied to the field data for the user to check.
 *
 * A NIfTI volume and a DICOM series align only when the NIfTI's qform/sform kept the scanner
 * frame (qform_code 1, "scanner anatomical", as dcm2niix writes); a NIfTI resampled to a
 * template space (MNI, sform_code 4) does not share the DICOM frame, and nothing in the file
 * can bring it back. Field data: PatientFrame ("LPS"), SourceFormat, SourceMatrix,
 * AnatomicalOrientation (MetaImage).
 *
 * @sa vtkPETCTDICOMReader vtkNIFTIImageReader vtkMetaImageReader
 */
#ifndef vtkPatientFrameImageReader_h
#define vtkPatientFrameImageReader_h

#include "DualVisibilityIOModule.h"
#include "vtkImageAlgorithm.h"

class DUALVISIBILITYIO_EXPORT vtkPatientFrameImageReader : public vtkImageAlgorithm
{
public:
  static vtkPatientFrameImageReader* New();
  vtkTypeMacro(vtkPatientFrameImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of MatrixSource (NIfTI).
  enum MatrixSources
  {
    AUTOMATIC = 0,
    QFORM = 1,
    SFORM = 2
  };

  ///@{
  /**
   * The file: .nii, .nii.gz, .hdr, .img (NIfTI) or .mha, .mhd (MetaImage). Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * NIfTI: which matrix places the voxels. AUTOMATIC (default), QFORM or SFORM.
   */
  vtkSetClampMacro(MatrixSource, int, AUTOMATIC, SFORM);
  vtkGetMacro(MatrixSource, int);
  ///@}

  /**
   * 1 if @a name has one of the extensions above and the format's reader accepts it.
   */
  int CanReadFile(const char* name);

protected:
  vtkPatientFrameImageReader();
  ~vtkPatientFrameImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int MatrixSource = AUTOMATIC;

private:
  vtkPatientFrameImageReader(const vtkPatientFrameImageReader&) = delete;
  void operator=(const vtkPatientFrameImageReader&) = delete;

  struct Frame;
  bool ReadFrame(Frame& frame);
};

#endif
