// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// What the GPU benchmarks share: medians, timed renders, and one mapper drawing the CT-PET
// pair through its own vtkMultiVolume (so that configurations alternate in one window).
#ifndef dualvisBenchmark_h
#define dualvisBenchmark_h

#include <vtkMultiVolume.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace dualvis
{
namespace benchmark
{

inline double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Wall seconds of one window->Render() (our mapper ends its draw with a read-back).
inline double SecondsToRender(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// One configuration: a mapper (inputs set by the caller) drawing the pair.
struct Config
{
  vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkMultiVolume> Volumes;
  vtkNew<vtkVolume> CT, PET;

  /// Fixed SampleDistance (no auto-adjust), the two properties, hidden or shown in @a renderer.
  void AddTo(vtkRenderer* renderer, vtkVolumeProperty* ctProperty, vtkVolumeProperty* petProperty,
    float sampleDistance, bool visible)
  {
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(sampleDistance);
    this->CT->SetProperty(ctProperty);
    this->PET->SetProperty(petProperty);
    this->Volumes->SetVolume(this->CT, 0);
    this->Volumes->SetVolume(this->PET, 1);
    this->Volumes->SetMapper(this->Mapper);
    this->Volumes->SetVisibility(visible);
    renderer->AddVolume(this->Volumes);
  }
};

/// Shows only configuration @a shown of @a count.
inline void ShowOnly(Config* configs, int count, int shown)
{
  for (int c = 0; c < count; ++c)
  {
    configs[c].Volumes->SetVisibility(c == shown);
  }
}

} // namespace benchmark
} // namespace dualvis

#endif
