// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The contours of the structures (ROIs) of a DICOM RT Structure Set, in plain C++ (no GDCM, no
// VTK): points in patient coordinates (LPS, mm), as the file's ContourData holds them.
#ifndef dualvis_StructureContours_h
#define dualvis_StructureContours_h

#include <cstddef>
#include <string>
#include <vector>

namespace dualvis
{

/// ContourGeometricType (3006,0042).
enum class ContourType
{
  ClosedPlanar,  ///< CLOSED_PLANAR: a polygon in one plane, last point joined to the first
  OpenPlanar,    ///< OPEN_PLANAR: a polyline in one plane
  OpenNonplanar, ///< OPEN_NONPLANAR: a polyline
  Point          ///< POINT: one point (a marker, not an area)
};

/// One item of a ContourSequence (3006,0040).
struct Contour
{
  ContourType Type = ContourType::ClosedPlanar;
  std::vector<double> Points; ///< x, y, z of each point (LPS, mm)
  std::size_t NumberOfPoints() const { return this->Points.size() / 3; }
};

/// One ROI: StructureSetROISequence (3006,0020) joined with its ROIContourSequence (3006,0039)
/// item by ROI number, and its RTROIObservationsSequence (3006,0080) type.
struct Structure
{
  int Number = 0;                            ///< ROINumber (3006,0022)
  std::string Name;                          ///< ROIName (3006,0026)
  std::string InterpretedType;               ///< RTROIInterpretedType (3006,00A4): GTV, ORGAN ...
  std::string ReferencedFrameOfReferenceUID; ///< (3006,0024)
  double Color[3] = { 1.0, 0.0, 0.0 }; ///< ROIDisplayColor (3006,002A) / 255; red where absent
  bool HasColor = false;
  std::vector<Contour> Contours;
};

} // namespace dualvis

#endif
