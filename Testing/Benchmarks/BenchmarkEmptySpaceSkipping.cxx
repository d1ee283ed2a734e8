// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test) of empty-space skipping and tight ray bounds (issue 9): frame times
// in one process and one window, frames alternating, medians after a warm-up:
//   (a) VTK's stock vtkOpenGLGPUVolumeRayCastMapper with vtkMultiVolume
//   (c) vtkDualVisibilityVolumeMapper, both histograms and a ROI cuboid, skipping off
//   (d) the same, skipping on
// and the ratios (d)/(a), (d)/(c), (c)/(a) of the same run. Scenes: the PET-CT phantom pair
// (n^3, two grids) at 512 x 512 under the presets; STS_001 (../shared/data, read with our DICOM
// reader: CT thigh crop in HU, whole-body PET in SUV, each on its own grid) at 600 x 800 where
// present. Also: the block tables' memory and build time, the occupancy update per TF edit, the
// share of steps skipped, and whether (c) and (d) gave the same totals.
//
//   BenchmarkEmptySpaceSkipping [frames=5] [phantom-size=256] [sts-sample-distance=1.0]
#include "vtkDualVisibilityVolumeMapper.h"
#include "vtkPETCTPhantomSource.h"
#include "vtkPETCTTransferFunctionPresets.h"
#ifdef DUALVISIBILITY_HAVE_IO
#include "vtkPETCTDICOMReader.h"
#endif

#include <vtkAlgorithm.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMultiVolume.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace
{

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Config
{
  vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkMultiVolume> Volumes;
  vtkNew<vtkVolume> CT, PET;
};

void Run(const char* scene, vtkAlgorithm* ct, vtkAlgorithm* pet, int width, int height,
  float sampleDistance, int frames, const double roi[6])
{
  vtkNew<vtkVolumeProperty> ctProperty, petProperty;
  vtkPETCTTransferFunctionPresets::ApplyCT(ctProperty);
  vtkPETCTTransferFunctionPresets::ApplyPET(petProperty);

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  Config configs[3];
  for (int c = 0; c < 3; ++c)
  {
    Config& config = configs[c];
    if (c == 0)
    {
      config.Mapper = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
    }
    else
    {
      auto ours = vtkSmartPointer<vtkDualVisibilityVolumeMapper>::New();
      ours->ROIEnabledOn();
      ours->SetROIBounds(roi[0], roi[1], roi[2], roi[3], roi[4], roi[5]);
      ours->SetEmptySpaceSkipping(c == 2);
      config.Mapper = ours;
    }
    config.Mapper->SetInputConnection(0, ct->GetOutputPort(0));
    config.Mapper->SetInputConnection(1, pet->GetOutputPort(pet == ct ? 1 : 0));
    config.Mapper->SetAutoAdjustSampleDistances(0);
    config.Mapper->SetSampleDistance(sampleDistance);
    config.CT->SetProperty(ctProperty);
    config.PET->SetProperty(petProperty);
    config.Volumes->SetVolume(config.CT, 0);
    config.Volumes->SetVolume(config.PET, 1);
    config.Volumes->SetMapper(config.Mapper);
    config.Volumes->SetVisibility(c == 0);
    renderer->AddVolume(config.Volumes);
  }

  // Orbit the union box (the first config's bounds: all three draw the same pair).
  window->Render();
  double bounds[6];
  std::copy_n(configs[0].Volumes->GetBounds(), 6, bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double size = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] - 2.2 * size, centre[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(1.2 * size, 3.2 * size);

  auto* off = vtkDualVisibilityVolumeMapper::SafeDownCast(configs[1].Mapper);
  auto* on = vtkDualVisibilityVolumeMapper::SafeDownCast(configs[2].Mapper);
  std::vector<double> times[3];
  double skipped = 0, taken = 0;
  bool same = true;
  const int warmUp = 1;
  for (int frame = 0; frame < warmUp + frames; ++frame)
  {
    camera->Azimuth(360.0 / (warmUp + frames));
    for (int c = 0; c < 3; ++c)
    {
      for (int other = 0; other < 3; ++other)
      {
        configs[other].Volumes->SetVisibility(other == c);
      }
      const auto start = std::chrono::steady_clock::now();
      window->Render();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (frame >= warmUp)
      {
        times[c].push_back(seconds);
      }
    }
    same = same && off->GetTotalVisibility(0) == on->GetTotalVisibility(0) &&
      off->GetTotalVisibility(1) == on->GetTotalVisibility(1);
    skipped += static_cast<double>(on->GetLastSkippedSteps());
    taken += static_cast<double>(on->GetLastTakenSteps());
  }
  const double a = Median(times[0]), c = Median(times[1]), d = Median(times[2]);
  std::printf("%s, %d x %d, sample distance %.3g, %d frames (median s): (a) stock %.3f  "
              "(c) ours, skipping off %.3f  (d) ours, skipping on %.3f\n",
    scene, width, height, sampleDistance, frames, a, c, d);
  std::printf("  ratios: (d)/(a) %.3f  (d)/(c) %.3f  (c)/(a) %.3f\n", d / a, d / c, c / a);
  std::printf("  steps skipped %.1f %% of the marched ones (plus those cut by the tight end); "
              "rays empty at start (last frame) %llu; totals (c) == (d) every frame: %s\n",
    100.0 * skipped / std::max(1.0, skipped + taken),
    static_cast<unsigned long long>(on->GetLastEmptyRays()), same ? "yes" : "NO");
  if (!on->GetHistogramsValid() || *on->GetEmptySpaceSkippingOffReason())
  {
    std::printf("  warning: %s / skipping off: %s\n", on->GetInvalidReason(),
      on->GetEmptySpaceSkippingOffReason());
  }

  // A transfer-function edit: the occupancy update alone (the block tables stay).
  for (int other = 0; other < 3; ++other)
  {
    configs[other].Volumes->SetVisibility(other == 2);
  }
  std::vector<double> updates;
  for (int edit = 0; edit < 3; ++edit)
  {
    petProperty->GetScalarOpacity()->AddPoint(30.0 + edit, 0.5);
    window->Render();
    updates.push_back(on->GetLastOccupancySeconds());
  }
  std::printf("  block tables %.2f MB, built in %.3f s; occupancy update per TF edit %.4f s "
              "(median of 3)\n",
    on->GetBlockTableBytes() / 1048576.0, on->GetLastBlockTableSeconds(), Median(updates));
}

} // namespace

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int n = argc > 2 ? std::max(16, std::atoi(argv[2])) : 256;
  const float stsDistance = argc > 3 ? static_cast<float>(std::atof(argv[3])) : 1.0f;

  {
    vtkNew<vtkPETCTPhantomSource> phantom;
    phantom->SetCTDimensions(n, n, n);
    phantom->SetPETDimensions(n / 2, n / 2, n / 2);
    phantom->FitSpacingToBody();
    phantom->Update();
    const double* s = phantom->GetCTSpacing();
    const float sampleDistance = static_cast<float>(0.5 * (s[0] + s[1] + s[2]) / 3.0);
    const double roi[6] = { -160, 160, -130, 130, 300, 650 }; // the trunk
    const std::string name = "phantom " + std::to_string(n) + "^3 CT, " + std::to_string(n / 2) +
      "^3 PET";
    Run(name.c_str(), phantom, phantom, 512, 512, sampleDistance, frames, roi);
  }

#ifdef DUALVISIBILITY_HAVE_IO
  namespace fs = std::filesystem;
  const fs::path study = fs::path(DUALVISIBILITY_DATA_DIR) / "STS_001";
  if (fs::is_directory(study / "CT_thigh") && fs::is_directory(study / "PET_wholebody"))
  {
    vtkNew<vtkPETCTDICOMReader> ct, pet;
    ct->SetDirectoryName((study / "CT_thigh").string().c_str());
    pet->SetDirectoryName((study / "PET_wholebody").string().c_str());
    ct->Update();
    pet->Update();
    double b[6];
    vtkImageData::SafeDownCast(ct->GetOutputDataObject(0))->GetBounds(b);
    Run("STS_001 (CT thigh, whole-body PET)", ct, pet, 600, 800, stsDistance, frames, b);
  }
  else
  {
    std::printf("STS_001 not found under %s: skipped\n", DUALVISIBILITY_DATA_DIR);
  }
#else
  std::printf("STS_001: DualVisibility::IO not built: skipped\n");
#endif
  return 0;
}
