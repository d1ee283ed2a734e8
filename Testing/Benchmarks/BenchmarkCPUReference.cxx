// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): time of the CPU reference, vtkDualVisibilityHistogramFilter, on the
// PET-CT phantom pair, frontal whole-body view. Prints the median of N runs for volume sizes
// 128^3 and 256^3 and image sizes 128^2 to 512^2, and the growth ratios.
//
//   BenchmarkCPUReference [runs=5]
#include "vtkDualVisibilityHistogramFilter.h"
#include "vtkPETCTPhantomSource.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSMPTools.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace
{

vtkNew<vtkVolumeProperty> Property(double low, double high, double opacity)
{
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(low, 0.0);
  otf->AddPoint(high, opacity);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(low, 1, 1, 1);
  property->SetScalarOpacity(otf);
  property->SetColor(ctf);
  property->SetScalarOpacityUnitDistance(4.0);
  return property;
}

struct Timing
{
  double Median, Min, Max;
};

Timing TimeIt(vtkDualVisibilityHistogramFilter* filter, int runs)
{
  std::vector<double> seconds;
  for (int r = 0; r < runs; ++r)
  {
    filter->Modified();
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return { seconds[seconds.size() / 2], seconds.front(), seconds.back() };
}

// The filter runs on STDThread where VTK's default backend is Sequential (dualvisParallel.h).
int StdThreadCount()
{
  int n = 0;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(std::string("STDThread")),
    [&]() { n = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  return n;
}

} // namespace

int main(int argc, char* argv[])
{
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  vtkNew<vtkVolumeProperty> ct = Property(-300, 1500, 0.3);
  vtkNew<vtkVolumeProperty> pet = Property(1.5, 20, 0.8);
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(0, 0, 458);
  camera->SetPosition(0, -2000, 458);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(1500, 2500);

  std::printf("CPU reference (vtkDualVisibilityHistogramFilter), PET-CT phantom pair, frontal "
              "view,\n%d runs each, early ray termination on, 256 bins; threads: %d\n",
    runs, StdThreadCount());
  std::printf("%-10s %-10s %-12s %-10s %-10s %-10s\n", "volume", "rays", "sample (mm)", "median s",
    "min s", "max s");

  std::map<std::pair<int, int>, double> median;
  for (int n : { 128, 256 })
  {
    vtkNew<vtkPETCTPhantomSource> phantom;
    phantom->SetCTDimensions(n, n, n);
    phantom->SetPETDimensions(n, n, n);
    phantom->FitSpacingToBody();
    phantom->Update();
    const double* s = phantom->GetCTSpacing();
    const double sampleDistance = 0.5 * (s[0] + s[1] + s[2]) / 3.0;

    vtkNew<vtkDualVisibilityHistogramFilter> filter;
    filter->SetFirstVolumeConnection(phantom->GetOutputPort(0));
    filter->SetSecondVolumeConnection(phantom->GetOutputPort(1));
    filter->SetVolumeProperty(0, ct);
    filter->SetVolumeProperty(1, pet);
    filter->SetCamera(camera);
    filter->SetSampleDistance(sampleDistance);
    for (int rays : { 128, 256, 512 })
    {
      if (n == 128 && rays != 256)
      {
        continue;
      }
      filter->SetImageSize(rays, rays);
      filter->Update(); // warm-up: reads the inputs once
      const Timing t = TimeIt(filter, runs);
      median[{ n, rays }] = t.Median;
      std::printf("%4d^3     %4d^2     %-12.2f %-10.3f %-10.3f %-10.3f\n", n, rays, sampleDistance,
        t.Median, t.Min, t.Max);
    }
  }
  std::printf("\ngrowth 128^3 -> 256^3 at 256^2 rays: x%.2f (samples per ray double)\n",
    median[{ 256, 256 }] / median[{ 128, 256 }]);
  std::printf("growth 128^2 -> 512^2 rays at 256^3:  x%.2f (16x the rays)\n",
    median[{ 256, 512 }] / median[{ 256, 128 }]);
  std::printf("aim: 256^3 at 256^2 under 1 s: %s (%.3f s)\n",
    median[{ 256, 256 }] < 1.0 ? "met" : "NOT met", median[{ 256, 256 }]);
  return 0;
}
