// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to DualVisibility::IO: which files a DICOM series reader looks at, and what each one
// is. ListFiles lists a folder; SurveyFiles reads every file's header and sorts the files into
// image slices, files to skip (with a reason) and files that make the read fail.
#ifndef dualvisDICOMFileWalker_h
#define dualvisDICOMFileWalker_h

#include "dualvisDICOMSlice.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace dualvis
{
namespace dicom
{

/// Regular files directly in @a folder (symbolic links followed), sorted by name; hidden files
/// (names starting with '.') and subfolders left out. @a error says why the folder could not
/// be listed, "" otherwise.
std::vector<std::string> ListFiles(const std::string& folder, std::string& error);

/// A file that is not a slice of an image series, and why.
struct SkippedFile
{
  std::string Path;
  std::string Why; ///< "RT Structure Set (RTSTRUCT), not an image", "not a DICOM file (...)"
};

/// What the files given to a reader turned out to be.
struct FileSurvey
{
  std::vector<SliceHeader> Images;  ///< DICOM images, in the order of the files
  std::vector<SkippedFile> Skipped; ///< not DICOM, or DICOM objects that are not images
  /// "" or why the read must stop, naming the file: one that is missing or cannot be opened,
  /// or one that is DICOM but truncated or damaged (it may be a lost slice).
  std::string Error;
};

/// Reads the header of each of @a files (ReadSliceHeader) and sorts them: images; files to
/// skip (FileKind NotDICOM and NonImageObject: an RT Structure Set, a segmentation, a report,
/// a presentation state ... beside the slices is the usual export, not an error); the first
/// file that is Unreadable or Damaged ends the survey with Error. @a progress (may be empty)
/// is called now and then with the number of files done.
FileSurvey SurveyFiles(
  const std::vector<std::string>& files, const std::function<void(std::size_t)>& progress);

/// The skipped files on one line, grouped by reason, at most three names a reason ("RT
/// Structure Set (RTSTRUCT), not an image: '/a/RS.dcm'; not a DICOM file (...): '/a/x.txt'
/// and 2 more"). "" if none.
std::string DescribeSkippedFiles(const std::vector<SkippedFile>& skipped);

/// The one warning for all the files a survey skipped ("" if none), @a where naming the
/// files' origin ("the folder '...'").
std::string SkippedFilesWarning(const FileSurvey& survey, const std::string& where);

} // namespace dicom
} // namespace dualvis

#endif
