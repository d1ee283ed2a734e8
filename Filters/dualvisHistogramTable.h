// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The histogram table contract shared by the CPU reference and the GPU mapper: one row per
// bin; column "bin", then for each modality N: "N value" (bin centre, data units),
// "N visibility" (sum of opacity x transparency) and "N visibility fraction" (share of N's
// total). With a label map, per structure S: "N visibility [S]" and "N visibility fraction [S]"
// (share of S's own total); where the ROI box or counted labels restrict the whole
// histograms, "N visibility (whole view)" and "N visibility fraction (whole view)" (every
// sample the clip planes keep). Scripts and chart views read these names: keep them stable.
#ifndef dualvisHistogramTable_h
#define dualvisHistogramTable_h

#include "DualVisibilityFiltersModule.h"
#include "dualvis/HistogramSettings.h"
#include "dualvis/LabelMap.h"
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

/// The per-label and whole-view histograms beside the whole ones (issue 11).
struct RegionHistograms
{
  bool HasLabels = false; ///< a label map was used: per-label columns
  LabelSet Labels;
  std::vector<bool> Counted; ///< per slot: whether the whole histograms count it
  /// [modality][slot] per label; [modality] the whole view (empty: no whole-view columns).
  std::vector<std::vector<VisibilityHistogram>> PerLabel;
  std::vector<VisibilityHistogram> WholeView;
};

/// From the histograms a ray caster filled, [m * slots + s] (label slots, then the whole
/// view's where @a wholeView), the whole histogram of each of @a modalities (the sum of the
/// counted label slots, exact in fixed point) and @a regions (PerLabel and WholeView; its
/// HasLabels, Labels and Counted set by the caller).
DUALVISIBILITYFILTERS_EXPORT void ComposeHistograms(const std::vector<VisibilityHistogram>& slots,
  int labelSlots, bool wholeView, std::vector<ModalityHistogram>& modalities,
  RegionHistograms& regions);

/// An empty histogram of modality @a index over @a range, named and binned as @a settings say.
DUALVISIBILITYFILTERS_EXPORT ModalityHistogram MakeModalityHistogram(
  const HistogramSettings& settings, int index, const ResolvedRange& range);

DUALVISIBILITYFILTERS_EXPORT std::string ValueColumn(const std::string& modality);
DUALVISIBILITYFILTERS_EXPORT std::string VisibilityColumn(const std::string& modality);
DUALVISIBILITYFILTERS_EXPORT std::string FractionColumn(const std::string& modality);
/// Field data "<N> histogram range": the low and high edge of N's bins.
DUALVISIBILITYFILTERS_EXPORT std::string HistogramRangeField(const std::string& modality);
/// "<N> voxels": N's data histogram (finite voxels per bin), where asked for.
DUALVISIBILITYFILTERS_EXPORT std::string DataHistogramColumn(const std::string& modality);
/// The modality names of a histogram table, in its order: the N of each "<N> value" column.
DUALVISIBILITYFILTERS_EXPORT std::vector<std::string> ModalityNames(vtkTable* table);
/// "<N> visibility [S]" etc. for structure S, "<N> visibility (whole view)" etc.
DUALVISIBILITYFILTERS_EXPORT std::string LabelSuffix(const std::string& structure);
DUALVISIBILITYFILTERS_EXPORT extern const char* const WholeViewSuffix;

/// Fills @a table (cleared first) with the contract's columns; all modalities share the
/// number of bins. Field data "<N> total visibility" holds each modality's total and
/// "<N> histogram range" the low and high edge of its bins. With
/// @a regions: the per-label and whole-view columns and their totals ("<N> total visibility
/// [S]", "<N> total visibility (whole view)"), "LabelValues", "LabelNames", "LabelCounted"
/// (per slot) and "LabelNotes" (a sentence per structure that counted nothing).
DUALVISIBILITYFILTERS_EXPORT void FillHistogramTable(
  const std::vector<ModalityHistogram>& modalities, vtkTable* table,
  const RegionHistograms* regions = nullptr);

} // namespace dualvis

#endif
