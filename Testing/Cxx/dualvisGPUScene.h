// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// A render window with vtkDualVisibilityVolumeMapper drawing one or two volumes, and the CPU
// reference set up for exactly the same view, so tests can compare the two.
#ifndef dualvisGPUScene_h
#define dualvisGPUScene_h

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithmOutput;
class vtkCamera;
class vtkDualVisibilityHistogramFilter;
class vtkDualVisibilityVolumeMapper;
class vtkImageData;
class vtkMultiVolume;
class vtkRenderWindow;
class vtkRenderer;
class vtkTable;
class vtkVolume;
class vtkVolumeProperty;

namespace dualvis
{
namespace test
{

class GPUScene
{
public:
  /// Two volumes through a vtkMultiVolume (second may be null: one volume, plain vtkVolume).
  GPUScene(vtkImageData* first, vtkImageData* second, vtkVolumeProperty* firstProperty,
    vtkVolumeProperty* secondProperty, int width, int height, double sampleDistance);
  ~GPUScene();

  void Render();
  /// The CPU reference for the current camera, properties and ROI; updated on return.
  vtkDualVisibilityHistogramFilter* Reference();
  /// Sum of the rendered image's alpha, read back from the render window.
  double WindowAlphaSum();

  vtkDualVisibilityVolumeMapper* Mapper;
  vtkRenderer* Renderer;
  vtkRenderWindow* Window;
  vtkCamera* Camera;
  vtkSmartPointer<vtkDualVisibilityHistogramFilter> CPU;

private:
  vtkSmartPointer<vtkImageData> Inputs[2];
  vtkSmartPointer<vtkVolumeProperty> Properties[2];
  vtkSmartPointer<vtkMultiVolume> Multi;
  vtkSmartPointer<vtkVolume> Volumes[2];
  double SampleDistance;
};

/// L1 distance between the "<N> visibility fraction" columns of two tables.
double FractionL1(vtkTable* a, vtkTable* b, const std::string& modality);

/// Compares the window with a PNG baseline (VTK's image difference); writes the test image
/// and the difference to @a outputDir. Returns the difference, or -1 if there is no baseline.
double CompareWithBaseline(vtkRenderWindow* window, const std::string& baseline,
  const std::string& outputDir, const std::string& name);

} // namespace test
} // namespace dualvis

#endif
