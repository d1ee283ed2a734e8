// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to DualVisibility::IO: a byte-level walk of a DICOM Part 10 file, in plain C++ (no
// GDCM, no VTK). Debian's GDCM is built with assertions on and aborts the process on a
// truncated or damaged stream, so every file is walked here before GDCM parses it.
#ifndef dualvisDICOMStructureCheck_h
#define dualvisDICOMStructureCheck_h

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dualvis
{
namespace dicom
{

/// What the walk of one file found.
struct FileStructure
{
  /// "" when the file holds everything it announces; else what is wrong ("no DICOM preamble
  /// ('DICM' at byte 128)", "truncated: ...", "damaged: ..."), without the file's name.
  std::string Error;
  std::string TransferSyntaxUID;       ///< (0002,0010), "" where the walk did not get that far
  std::string MediaStorageSOPClassUID; ///< (0002,0002), "" where absent or not reached
  /// Pixel Data (7FE0,0010) at the top level (where the walk got that far: not when deflated).
  bool HasPixelData = false;
  /// Encapsulated pixel data: file offset and length of each fragment of the first frame
  /// onwards (the basic offset table left out); empty for native pixel data.
  std::vector<std::pair<uint64_t, uint32_t>> Fragments;
};

/// Walks @a path's elements (lengths, items, sequences, encapsulated fragments) without
/// reading their values, to make sure that everything the file announces is in it. Deflated
/// datasets are not walked (their bytes are a zlib stream).
FileStructure CheckFileStructure(const std::string& path);

} // namespace dicom
} // namespace dualvis

#endif
