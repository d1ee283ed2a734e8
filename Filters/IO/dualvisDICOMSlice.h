// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to DualVisibility::IO: one DICOM file read with GDCM, its header (ReadSliceHeader
// fills a dualvis::dicom::SliceHeader, dualvis/DICOMSliceHeader.h) and its pixels
// (ReadSlicePixels). GDCM stays inside dualvisDICOMSlice.cxx.
#ifndef dualvisDICOMSlice_h
#define dualvisDICOMSlice_h

#include "dualvis/DICOMSliceHeader.h"

#include <string>

namespace dualvis
{
namespace dicom
{

/// What a file turned out to be.
enum class FileKind
{
  Image,          ///< a DICOM image: a slice of some series
  NotDICOM,       ///< no "DICM" at byte 128: not a DICOM Part 10 file (skipped)
  NonImageObject, ///< DICOM, but not a slice: RT Structure Set, SEG, SR, presentation state ...
  Unreadable,     ///< missing, a folder, or cannot be opened
  Damaged         ///< DICOM that cannot be used: truncated, damaged, an image without pixels
};

/// The outcome of ReadSliceHeader.
struct HeaderStatus
{
  FileKind Kind = FileKind::Image;
  /// "" for an image; else what the file is ("an RT Structure Set (RTSTRUCT), not an image")
  /// or what is wrong with it ("the file does not exist", "the DICOM file is truncated: ..."),
  /// without the file's name.
  std::string Why;
  bool IsImage() const { return this->Kind == FileKind::Image; }
};

/// Reads @a path up to its pixel data into @a header, and says what the file is. Non-image
/// objects are told by their SOP class (SOPClassUID, else the file meta information's
/// MediaStorageSOPClassUID) or Modality, or by having no pixel data where the SOP class is not
/// an image's; an image SOP class (CT, PET, MR, NM, secondary capture) without pixel data is
/// Damaged, not skipped, since it would be a lost slice.
HeaderStatus ReadSliceHeader(const std::string& path, SliceHeader& header);

/// "" where @a sopClassUID and @a modality may be an image's; else what the object is, e.g.
/// "RT Structure Set (RTSTRUCT)". Plain table look-up, no file access.
std::string NonImageObjectName(const std::string& sopClassUID, const std::string& modality);

/// Decodes one slice's pixels (any transfer syntax GDCM decodes) into Columns x Rows floats
/// (x fastest, as stored), applying the slice's own rescale slope and intercept. Returns ""
/// or an error naming the file (a slope of 0 or a non-finite slope or intercept included).
std::string ReadSlicePixels(const SliceHeader& header, float* out);

/// Whether @a path has the DICOM Part 10 magic, "DICM" at byte 128 (the 128-byte preamble
/// before it is not looked at). Nothing else is checked: a file without the magic (old
/// ACR-NEMA files, a bare dataset) counts as not DICOM, and one with it may still be damaged.
bool LooksLikeDICOM(const std::string& path);

} // namespace dicom
} // namespace dualvis

#endif
