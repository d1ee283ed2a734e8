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
class vtkPETCTPhantomSource;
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
/// The phantom pair on different grids: CT 64 x 40 x 116 points at 8 mm, PET at 16 mm.
struct PhantomPair
{
  enum class Functions
  {
    Ramps,  ///< CT opacity ramp -300..300 HU to 0.15, PET 1.5..20 SUV to 0.6 (unit distance 8)
    Presets ///< vtkPETCTTransferFunctionPresets (unit distance 8)
  };
  explicit PhantomPair(Functions functions = Functions::Ramps);
  ~PhantomPair();

  vtkSmartPointer<vtkPETCTPhantomSource> Source;
  vtkSmartPointer<vtkImageData> CT, PET;
  vtkSmartPointer<vtkVolumeProperty> CTProperty, PETProperty;
};

/// Looks at the phantom's centre (0, 0, 458) from -y, @a distance away, view angle 40.
void FrontView(vtkCamera* camera, double distance = 1500);

double FractionL1(vtkTable* a, vtkTable* b, const std::string& modality);

/// Compares the window with a PNG baseline (VTK's image difference); writes the test image
/// and the difference to @a outputDir. Returns the difference, or -1 if there is no baseline.
double CompareWithBaseline(vtkRenderWindow* window, const std::string& baseline,
  const std::string& outputDir, const std::string& name);

} // namespace test
} // namespace dualvis

#endif
