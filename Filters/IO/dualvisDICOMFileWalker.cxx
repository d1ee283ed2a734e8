#include "dualvisDICOMFileWalker.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace dualvis
{
namespace dicom
{

namespace fs = std::filesystem;

std::vector<std::string> ListFiles(const std::string& folder, std::string& error)
{
  std::vector<std::string> files;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
  {
    std::error_code fileError;
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] != '.' && it->is_regular_file(fileError))
    {
      files.push_back(it->path().string());
    }
  }
  if (ec)
  {
    error = "cannot list the folder '" + folder + "': " + ec.message();
  }
  std::sort(files.begin(), files.end());
  return files;
}

FileSurvey SurveyFiles(
  const std::vector<std::string>& files, const std::function<void(std::size_t)>& progress)
{
  FileSurvey survey;
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    SliceHeader h;
    const std::string why = ReadSliceHeader(files[i], h);
    if (why.empty())
    {
      survey.Images.push_back(std::move(h));
    }
    else if (LooksLikeDICOM(files[i]))
    {
      // It says it is DICOM and cannot be read: a slice of the series may be lost.
      survey.Error = "'" + files[i] +
        "' starts like a DICOM file but its header cannot be read: " + why +
        "; the file is truncated or damaged (remove it to read the others)";
      return survey;
    }
    else
    {
      survey.Skipped.push_back("'" + files[i] + "': " + why);
    }
    if (progress && i % 16 == 0)
    {
      progress(i + 1);
    }
  }
  return survey;
}

std::string SkippedFilesWarning(const FileSurvey& survey, const std::string& where)
{
  if (survey.Skipped.empty())
  {
    return std::string();
  }
  std::ostringstream w;
  w << "skipped " << survey.Skipped.size() << " file(s) in " << where
    << " that are not DICOM images; the first: " << survey.Skipped.front();
  return w.str();
}

} // namespace dicom
} // namespace dualvis
