// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// What the display's data histograms cost (DataHistograms): dualvis::CountVoxels over a CT
// of short HU values and a PET of float SUVs, against one pass of VTK's GetFiniteRange over
// the same array (which every automatic histogram range needs), and the cache's answer when
// nothing changed (every render after the first). Medians of the runs given.
//
//   BenchmarkDataHistogram [runs = 5] [n = 256]   (an n x n x n CT and an n/2 PET)
#include "dualvisDataHistogram.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <typename F>
double Seconds(F f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <typename ArrayT, typename V>
vtkSmartPointer<vtkImageData> Image(int n, V value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<ArrayT> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        values->SetValue(id++, value(i, j, k, n));
  image->GetPointData()->SetScalars(values);
  return image;
}

void Measure(
  const char* what, vtkImageData* image, const dualvis::HistogramBinning& binning, int runs)
{
  vtkDataArray* values = image->GetPointData()->GetScalars();
  std::vector<double> count, range, cached;
  dualvis::DataHistogramCache cache;
  long long checksum = 0;
  for (int r = 0; r < runs; ++r)
  {
    count.push_back(Seconds([&]()
      { checksum += dualvis::CountVoxels(image, values, image->GetExtent(), binning).Counts[0]; }));
    range.push_back(Seconds(
      [&]()
      {
        double finite[2];
        values->Modified(); // VTK caches the range by the array's MTime
        values->GetFiniteRange(finite, 0);
        checksum += static_cast<long long>(finite[0]);
      }));
    cache.Count(image, values, image->GetExtent(), binning);
    cached.push_back(Seconds(
      [&]() { checksum += cache.Count(image, values, image->GetExtent(), binning).Counts[0]; }));
  }
  const double c = Median(count), g = Median(range), h = Median(cached);
  std::printf("%-28s %10lld voxels  count %8.4f s  GetFiniteRange %8.4f s  ratio %5.2f  "
              "cached %.2e s  (checksum %lld)\n",
    what, static_cast<long long>(values->GetNumberOfTuples()), c, g, c / g, h, checksum);
}
} // namespace

int main(int argc, char* argv[])
{
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int n = argc > 2 ? std::max(8, std::atoi(argv[2])) : 256;
  // A body: air outside a cylinder, soft tissue inside, a bone core; 256 bins as the default.
  auto ct = Image<vtkShortArray>(n,
    [](int i, int j, int, int m)
    {
      const double x = (i - 0.5 * m) / m, y = (j - 0.5 * m) / m, r = std::sqrt(x * x + y * y);
      return static_cast<short>(r > 0.4 ? -1000 : (r < 0.05 ? 1200 : 40 + 30 * std::sin(40 * x)));
    });
  auto pet = Image<vtkFloatArray>(n / 2,
    [](int i, int j, int k, int m)
    {
      const double x = (i - 0.5 * m) / m, y = (j - 0.5 * m) / m, z = (k - 0.5 * m) / m;
      return static_cast<float>(0.2 + 8.0 * std::exp(-40 * (x * x + y * y + z * z)));
    });
  std::printf("BenchmarkDataHistogram: %d runs, medians\n", runs);
  Measure("CT (short HU), 256 bins", ct, dualvis::HistogramBinning(-1024, 3071, 256), runs);
  Measure("PET (float SUV), 256 bins", pet, dualvis::HistogramBinning(0, 8.2, 256), runs);
  return 0;
}
