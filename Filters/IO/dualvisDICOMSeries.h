// Private to DualVisibility::IO: the DICOM side of vtkPETCTDICOMReader. The header uses only
// the C++ library; GDCM stays inside dualvisDICOMSeries.cxx.
//
// ReadSliceHeader and ReadSlicePixels talk to GDCM; ComputeSeriesGeometry is plain geometry
// (sort along the slice normal, spacing from positions, tilt, missing and uneven slices).
#ifndef dualvisDICOMSeries_h
#define dualvisDICOMSeries_h

#include "dualvisSUV.h"

#include <cstddef>
#include <string>
#include <vector>

namespace dualvis
{
namespace dicom
{

/// What one file's header says (everything before the pixel data).
struct SliceHeader
{
  std::string FileName;
  std::string TransferSyntaxUID;
  std::string SOPClassUID;
  std::string Modality;
  std::string StudyInstanceUID;
  std::string SeriesInstanceUID;
  std::string FrameOfReferenceUID;
  std::string SeriesDescription;
  std::string PhotometricInterpretation;
  std::string GantryDetectorTilt;
  int InstanceNumber = 0;
  int Rows = 0;
  int Columns = 0;
  int SamplesPerPixel = 1;
  int NumberOfFrames = 1;
  int BitsAllocated = 0;        // 0 where absent
  int BitsStored = 0;           // 0 where absent
  int HighBit = -1;             // -1 where absent
  int PixelRepresentation = -1; // -1 where absent
  bool HasPosition = false;
  bool HasOrientation = false;
  bool HasPixelSpacing = false;
  double Position[3] = { 0.0, 0.0, 0.0 };                   // ImagePositionPatient, mm
  double Orientation[6] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0 }; // row, then column direction
  double PixelSpacing[2] = { 1.0, 1.0 };                    // between rows, between columns
  double SliceThickness = 0.0;                              // 0 where absent
  double RescaleSlope = 1.0;
  double RescaleIntercept = 0.0;
  PETTags PET; // this file's SUV tags (AcquisitionDate/Time are this file's)
};

/// Reads @a path up to its pixel data. Returns "" on success, or why the file is not a DICOM
/// image this reader can use ("not a DICOM file", "no Rows/Columns: not an image", ...).
std::string ReadSliceHeader(const std::string& path, SliceHeader& header);

/// Decodes one slice's pixels (any transfer syntax GDCM decodes) into Columns x Rows floats
/// (x fastest, as stored), applying the slice's own rescale slope and intercept. Returns ""
/// or an error naming the file.
std::string ReadSlicePixels(const SliceHeader& header, float* out);

/// Whether @a path starts like a DICOM file (the "DICM" magic, or a readable dataset).
bool LooksLikeDICOM(const std::string& path);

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
/// duplicate positions and gaps over 1.5 x the median (missing slices). Gaps that differ by
/// more than @a relativeGapTolerance x the mean gap give a Warning; the volume uses the mean.
SeriesGeometry ComputeSeriesGeometry(
  const std::vector<SliceHeader>& slices, double relativeGapTolerance);

} // namespace dicom
} // namespace dualvis

#endif
