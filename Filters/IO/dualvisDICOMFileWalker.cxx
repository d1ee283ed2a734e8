// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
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
    const HeaderStatus status = ReadSliceHeader(files[i], h);
    switch (status.Kind)
    {
      case FileKind::Image:
        survey.Images.push_back(std::move(h));
        break;
      case FileKind::NotDICOM:
      case FileKind::NonImageObject:
        survey.Skipped.push_back({ files[i], status.Why });
        break;
      case FileKind::Unreadable:
        survey.Error = "'" + files[i] + "': " + status.Why;
        return survey;
      case FileKind::Damaged:
        // It is DICOM and cannot be read: a slice of the series may be lost.
        survey.Error = "'" + files[i] + "' cannot be used: " + status.Why +
          "; it is truncated or damaged (remove it to read the others)";
        return survey;
    }
    if (progress && i % 16 == 0)
    {
      progress(i + 1);
    }
  }
  return survey;
}

std::string DescribeSkippedFiles(const std::vector<SkippedFile>& skipped)
{
  // Reasons in the order they first came.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const SkippedFile& file : skipped)
  {
    auto it = std::find_if(groups.begin(), groups.end(),
      [&file](const std::pair<std::string, std::vector<std::string>>& g)
      { return g.first == file.Why; });
    if (it == groups.end())
    {
      groups.emplace_back(file.Why, std::vector<std::string>());
      it = groups.end() - 1;
    }
    it->second.push_back(file.Path);
  }
  constexpr std::size_t shown = 3;
  std::ostringstream text;
  for (std::size_t g = 0; g < groups.size(); ++g)
  {
    const std::vector<std::string>& paths = groups[g].second;
    text << (g ? "; " : "") << groups[g].first << ":";
    for (std::size_t k = 0; k < std::min(paths.size(), shown); ++k)
    {
      text << (k ? ", '" : " '") << paths[k] << "'";
    }
    if (paths.size() > shown)
    {
      text << " and " << paths.size() - shown << " more";
    }
  }
  return text.str();
}

std::string SkippedFilesWarning(const FileSurvey& survey, const std::string& where)
{
  if (survey.Skipped.empty())
  {
    return std::string();
  }
  std::ostringstream w;
  w << "skipped " << survey.Skipped.size() << " file(s) in " << where
    << " that are not slices of an image series: " << DescribeSkippedFiles(survey.Skipped);
  return w.str();
}

} // namespace dicom
} // namespace dualvis
