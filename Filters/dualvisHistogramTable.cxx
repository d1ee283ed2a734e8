// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisHistogramTable.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

namespace dualvis
{

ModalityHistogram MakeModalityHistogram(
  const HistogramSettings& settings, int index, const ResolvedRange& range)
{
  const char* name = settings.GetModalityName(index);
  return { name ? name : "", settings.Binning(range),
    VisibilityHistogram(settings.GetNumberOfBins()) };
}

std::string ValueColumn(const std::string& modality)
{
  return modality + " value";
}

std::vector<std::string> ModalityNames(vtkTable* table)
{
  std::vector<std::string> names;
  const std::string suffix = ValueColumn("");
  for (vtkIdType c = 0; table && c < table->GetNumberOfColumns(); ++c)
  {
    const std::string column = table->GetColumnName(c) ? table->GetColumnName(c) : "";
    if (column.size() > suffix.size() &&
      column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0)
    {
      names.push_back(column.substr(0, column.size() - suffix.size()));
    }
  }
  return names;
}

std::string VisibilityColumn(const std::string& modality)
{
  return modality + " visibility";
}

std::string HistogramRangeField(const std::string& modality)
{
  return modality + " histogram range";
}

std::string DataHistogramColumn(const std::string& modality)
{
  return modality + " voxels";
}

std::string FractionColumn(const std::string& modality)
{
  return modality + " visibility fraction";
}

const char* const WholeViewSuffix = " (whole view)";

std::string LabelSuffix(const std::string& structure)
{
  return " [" + structure + "]";
}

void ComposeHistograms(const std::vector<VisibilityHistogram>& slots, int labelSlots,
  bool wholeView, std::vector<ModalityHistogram>& modalities, RegionHistograms& regions)
{
  const std::size_t perModality = static_cast<std::size_t>(labelSlots) + (wholeView ? 1 : 0);
  regions.PerLabel.assign(modalities.size(), {});
  regions.WholeView.clear();
  for (std::size_t m = 0; m < modalities.size(); ++m)
  {
    const int bins = modalities[m].Histogram.GetNumberOfBins();
    VisibilityHistogram whole(bins);
    for (int s = 0; s < labelSlots; ++s)
    {
      const VisibilityHistogram& label = slots[m * perModality + s];
      const bool counted = !regions.HasLabels ||
        (static_cast<std::size_t>(s) < regions.Counted.size() && regions.Counted[s]);
      if (counted)
      {
        whole.Merge(label);
      }
      if (regions.HasLabels)
      {
        regions.PerLabel[m].push_back(label);
      }
    }
    modalities[m].Histogram = whole;
    if (wholeView)
    {
      regions.WholeView.push_back(slots[m * perModality + labelSlots]);
    }
  }
}

namespace
{
// "<prefix> visibility<suffix>" and its fraction column, and "<prefix> total visibility<suffix>".
void AddHistogramColumns(vtkTable* table, const std::string& modality, const std::string& suffix,
  const VisibilityHistogram& histogram)
{
  const int numberOfBins = histogram.GetNumberOfBins();
  vtkNew<vtkDoubleArray> visibility;
  visibility->SetName((VisibilityColumn(modality) + suffix).c_str());
  vtkNew<vtkDoubleArray> fraction;
  fraction->SetName((FractionColumn(modality) + suffix).c_str());
  visibility->SetNumberOfTuples(numberOfBins);
  fraction->SetNumberOfTuples(numberOfBins);
  const double total = histogram.GetTotal();
  for (int b = 0; b < numberOfBins; ++b)
  {
    const double v = histogram.GetVisibility(b);
    visibility->SetValue(b, v);
    fraction->SetValue(b, total > 0.0 ? v / total : 0.0);
  }
  table->AddColumn(visibility);
  table->AddColumn(fraction);
  vtkNew<vtkDoubleArray> totalArray;
  totalArray->SetName((modality + " total visibility" + suffix).c_str());
  totalArray->InsertNextValue(total);
  table->GetFieldData()->AddArray(totalArray);
}

void AddRegionColumns(const std::vector<ModalityHistogram>& modalities,
  const RegionHistograms& regions, vtkTable* table)
{
  for (std::size_t m = 0; m < modalities.size(); ++m)
  {
    if (regions.HasLabels && m < regions.PerLabel.size())
    {
      for (std::size_t s = 0; s < regions.PerLabel[m].size(); ++s)
      {
        AddHistogramColumns(
          table, modalities[m].Name, LabelSuffix(regions.Labels.Names[s]), regions.PerLabel[m][s]);
      }
    }
    if (m < regions.WholeView.size())
    {
      AddHistogramColumns(table, modalities[m].Name, WholeViewSuffix, regions.WholeView[m]);
    }
  }
  if (!regions.HasLabels)
  {
    return;
  }
  vtkNew<vtkIntArray> values;
  values->SetName("LabelValues");
  vtkNew<vtkStringArray> names;
  names->SetName("LabelNames");
  vtkNew<vtkIntArray> counted;
  counted->SetName("LabelCounted");
  vtkNew<vtkStringArray> notes;
  notes->SetName("LabelNotes");
  for (int s = 0; s < regions.Labels.GetNumberOfSlots(); ++s)
  {
    values->InsertNextValue(static_cast<int>(regions.Labels.Values[s]));
    names->InsertNextValue(regions.Labels.Names[s]);
    const bool isCounted =
      static_cast<std::size_t>(s) < regions.Counted.size() && regions.Counted[s];
    counted->InsertNextValue(isCounted ? 1 : 0);
    bool any = false;
    for (const auto& perLabel : regions.PerLabel)
    {
      any = any || (static_cast<std::size_t>(s) < perLabel.size() && perLabel[s].GetTotal() > 0.0);
    }
    if (!any && s > 0)
    {
      notes->InsertNextValue(regions.Labels.Names[s] + " (label " +
        std::to_string(regions.Labels.Values[s]) +
        ") counts 0: it is outside the view, clipped, outside the ROI box, hidden behind "
        "opaque material, transparent, or has no voxels");
    }
  }
  table->GetFieldData()->AddArray(values);
  table->GetFieldData()->AddArray(names);
  table->GetFieldData()->AddArray(counted);
  table->GetFieldData()->AddArray(notes);
}
} // namespace

void FillHistogramTable(const std::vector<ModalityHistogram>& modalities, vtkTable* table,
  const RegionHistograms* regions)
{
  table->Initialize();
  const int numberOfBins = modalities.empty() ? 0 : modalities.front().Histogram.GetNumberOfBins();

  vtkNew<vtkIntArray> bins;
  bins->SetName("bin");
  bins->SetNumberOfTuples(numberOfBins);
  for (int b = 0; b < numberOfBins; ++b)
  {
    bins->SetValue(b, b);
  }
  table->AddColumn(bins);

  for (const ModalityHistogram& m : modalities)
  {
    vtkNew<vtkDoubleArray> value;
    value->SetName(ValueColumn(m.Name).c_str());
    vtkNew<vtkDoubleArray> visibility;
    visibility->SetName(VisibilityColumn(m.Name).c_str());
    vtkNew<vtkDoubleArray> fraction;
    fraction->SetName(FractionColumn(m.Name).c_str());
    for (vtkDoubleArray* a : { value.Get(), visibility.Get(), fraction.Get() })
    {
      a->SetNumberOfTuples(numberOfBins);
    }

    const double total = m.Histogram.GetTotal();
    for (int b = 0; b < numberOfBins; ++b)
    {
      const double v = m.Histogram.GetVisibility(b);
      value->SetValue(b, m.Binning.Center(b));
      visibility->SetValue(b, v);
      fraction->SetValue(b, total > 0.0 ? v / total : 0.0);
    }
    table->AddColumn(value);
    table->AddColumn(visibility);
    table->AddColumn(fraction);

    vtkNew<vtkDoubleArray> totalArray;
    totalArray->SetName((m.Name + " total visibility").c_str());
    totalArray->InsertNextValue(total);
    table->GetFieldData()->AddArray(totalArray);

    // The bins' extent: the bin centres alone do not give it for a single bin, and editors
    // and data histograms need the edges.
    vtkNew<vtkDoubleArray> rangeArray;
    rangeArray->SetName(HistogramRangeField(m.Name).c_str());
    rangeArray->InsertNextValue(m.Binning.GetLow());
    rangeArray->InsertNextValue(m.Binning.GetHigh());
    table->GetFieldData()->AddArray(rangeArray);
  }
  if (regions)
  {
    AddRegionColumns(modalities, *regions, table);
  }
}

} // namespace dualvis
