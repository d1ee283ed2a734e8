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

/// What the files given to a reader turned out to be.
struct FileSurvey
{
  std::vector<SliceHeader> Images;  ///< DICOM images, in the order of the files
  std::vector<std::string> Skipped; ///< "'path': why" for each file that is not a DICOM image
  std::string Error; ///< "" or why the read must stop (a file that is DICOM but damaged)
};

/// Reads the header of each of @a files. @a progress (may be empty) is called now and then with
/// the number of files done.
FileSurvey SurveyFiles(
  const std::vector<std::string>& files, const std::function<void(std::size_t)>& progress);

/// One warning line for the files a survey skipped ("" if none), @a where naming the files'
/// origin ("the folder '...'").
std::string SkippedFilesWarning(const FileSurvey& survey, const std::string& where);

} // namespace dicom
} // namespace dualvis

#endif
