// Private to DualVisibility::IO: one DICOM file read with GDCM, its header (SliceHeader,
// ReadSliceHeader) and its pixels (ReadSlicePixels). The header uses only the C++ library;
// GDCM stays inside dualvisDICOMSlice.cxx.
#ifndef dualvisDICOMSlice_h
#define dualvisDICOMSlice_h

#include "dualvisSUV.h"

#include <string>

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

} // namespace dicom
} // namespace dualvis

#endif
