// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisHistogramTable.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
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

std::string VisibilityColumn(const std::string& modality)
{
  return modality + " visibility";
}

std::string FractionColumn(const std::string& modality)
{
  return modality + " visibility fraction";
}

void FillHistogramTable(const std::vector<ModalityHistogram>& modalities, vtkTable* table)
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
  }
}

} // namespace dualvis
