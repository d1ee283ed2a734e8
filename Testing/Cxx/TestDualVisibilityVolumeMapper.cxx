// The GPU mapper against the CPU reference and the invariants of DESIGN.md section 1, under
// real OpenGL (Mesa llvmpipe under Xvfb here).
#include "dualvisGPUScene.h"
#include "dualvisTestScenes.h"
#include "vtkDualVisibilityHistogramFilter.h"
#include "vtkDualVisibilityVolumeMapper.h"
#include "vtkPETCTPhantomSource.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkRenderWindow.h>
#include <vtkTable.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace dualvis::test;

namespace
{

struct Phantom
{
  vtkNew<vtkPETCTPhantomSource> Source;
  vtkSmartPointer<vtkImageData> CT, PET;
  vtkSmartPointer<vtkVolumeProperty> CTProperty, PETProperty;

  Phantom()
  {
    this->Source->SetCTDimensions(64, 40, 116);
    this->Source->SetCTSpacing(8, 8, 8);
    this->Source->SetPETDimensions(32, 20, 58);
    this->Source->SetPETSpacing(16, 16, 16);
    this->Source->Update();
    this->CT = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(0));
    this->PET = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(1));
    this->CTProperty = MakeRampProperty(-300, 300, 0.15, 8.0);
    this->PETProperty = MakeRampProperty(1.5, 20, 0.6, 8.0);
  }
};

void FrontView(vtkCamera* camera, double distance = 1500)
{
  camera->SetFocalPoint(0, 0, 458);
  camera->SetPosition(0, -distance, 458);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(40);
  camera->SetClippingRange(distance - 500, distance + 500);
}

void ExpectMatchesReference(GPUScene& scene, const char* what)
{
  vtkDualVisibilityVolumeMapper* gpu = scene.Mapper;
  ASSERT_TRUE(gpu->GetHistogramsValid()) << what << ": " << gpu->GetInvalidReason();
  vtkDualVisibilityHistogramFilter* cpu = scene.Reference();
  vtkTable* gpuTable = gpu->GetHistogramTable();
  vtkTable* cpuTable = cpu->GetHistogramTable();
  const int modalities = (gpuTable->GetNumberOfColumns() - 1) / 3;
  ASSERT_EQ(gpuTable->GetNumberOfColumns(), cpuTable->GetNumberOfColumns()) << what;
  for (int m = 0; m < modalities; ++m)
  {
    const std::string name = gpu->GetModalityName(m);
    const double g = gpu->GetTotalVisibility(m), c = cpu->GetTotalVisibility(m);
    std::cout << what << ": " << name << " total GPU " << g << " CPU " << c << " ("
              << 100.0 * (g - c) / std::max(c, 1e-12) << " %), L1 of fractions "
              << FractionL1(gpuTable, cpuTable, name) << "\n";
    EXPECT_NEAR(g, c, 0.01 * c + 1e-3) << what << ", " << name << " total";
    EXPECT_LT(FractionL1(gpuTable, cpuTable, name), 0.03) << what << ", " << name;
  }
}

} // namespace

TEST(VolumeMapper, PhantomMatchesTheCPUReference)
{
  Phantom phantom;
  GPUScene scene(phantom.CT, phantom.PET, phantom.CTProperty, phantom.PETProperty, 96, 96, 4.0);
  FrontView(scene.Camera);
  scene.Render();
  ExpectMatchesReference(scene, "front");
}
