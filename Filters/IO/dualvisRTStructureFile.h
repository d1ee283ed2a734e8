// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to DualVisibility::IO: one DICOM RT Structure Set file read with GDCM into the core's
// structures (dualvis/StructureContours.h). GDCM stays inside dualvisRTStructureFile.cxx.
#ifndef dualvisRTStructureFile_h
#define dualvisRTStructureFile_h

#include "dualvis/StructureContours.h"

#include <string>
#include <vector>

namespace dualvis
{
namespace dicom
{

/// What an RT Structure Set file holds.
struct StructureSetFile
{
  /// "" when the file was read; else why not, naming the file: missing, not DICOM, truncated
  /// or damaged, or not an RT Structure Set (its Modality and SOP class named).
  std::string Error;
  /// Things the user should know, each naming the ROI: contours skipped because their
  /// ContourData is unusable, ROI contours that name no ROI ...
  std::vector<std::string> Warnings;
  std::string StructureSetLabel; ///< (3006,0002)
  std::string SeriesInstanceUID; ///< (0020,000E)
  std::string StudyInstanceUID;  ///< (0020,000D)
  /// Every FrameOfReferenceUID of the ReferencedFrameOfReferenceSequence (3006,0010).
  std::vector<std::string> ReferencedFramesOfReference;
  /// In StructureSetROISequence order.
  std::vector<Structure> Structures;
};

/// Reads @a path. The file is walked byte by byte first (dualvisDICOMStructureCheck.h: GDCM
/// aborts on truncated files), and must be an RT Structure Set: SOP class
/// 1.2.840.10008.5.1.4.1.1.481.3 or, where that is absent, Modality RTSTRUCT.
StructureSetFile ReadStructureSetFile(const std::string& path);

/// Whether @a path looks like an RT Structure Set: DICOM, with that SOP class in its file meta
/// information or dataset, or Modality RTSTRUCT. Reads the header only.
bool IsStructureSetFile(const std::string& path);

/// ContourGeometricType text to the enum; false for an unknown type.
bool ParseContourType(const std::string& text, ContourType& type);

} // namespace dicom
} // namespace dualvis

#endif
