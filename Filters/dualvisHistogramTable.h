// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The histogram table contract shared by the CPU reference and the GPU mapper: one row per
// bin; column "bin", then for each modality N: "N value" (bin centre, data units),
// "N visibility" (sum of opacity x transparency) and "N visibility fraction" (share of N's
// total). Scripts and chart views read these names: keep them stable.
#ifndef dualvisHistogramTable_h
#define dualvisHistogramTable_h

#include "DualVisibilityFiltersModule.h"
#include "dualvis/HistogramSettings.h"
#include "dualvis/VisibilityMath.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkTable;

namespace dualvis
{

struct ModalityHistogram
{
  std::string Name;
  HistogramBinning Binning;
  VisibilityHistogram Histogram;
};

/// An empty histogram of modality @a index over @a range, named and binned as @a settings say.
DUALVISIBILITYFILTERS_EXPORT ModalityHistogram MakeModalityHistogram(
  const HistogramSettings& settings, int index, const ResolvedRange& range);

DUALVISIBILITYFILTERS_EXPORT std::string ValueColumn(const std::string& modality);
DUALVISIBILITYFILTERS_EXPORT std::string VisibilityColumn(const std::string& modality);
DUALVISIBILITYFILTERS_EXPORT std::string FractionColumn(const std::string& modality);

/// Fills @a table (cleared first) with the contract's columns; all modalities share the
/// number of bins. Field data "<N> total visibility" holds each modality's total.
DUALVISIBILITYFILTERS_EXPORT void FillHistogramTable(
  const std::vector<ModalityHistogram>& modalities, vtkTable* table);

} // namespace dualvis

#endif
