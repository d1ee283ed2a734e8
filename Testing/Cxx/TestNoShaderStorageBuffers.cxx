// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The mapper in an OpenGL context without shader storage buffers (no OpenGL 4.3): it still
// draws, and says the histograms are invalid. A program of its own, run by one ctest entry
// with Mesa's overrides (see Testing/CMakeLists.txt).
#include "dualvisGPUScene.h"
#include "dualvisTestScenes.h"
#include "vtkDualVisibilityVolumeMapper.h"
#include "vtkPETCTPhantomSource.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <cstdlib>

using namespace dualvis::test;

TEST(VolumeMapper, WithoutShaderStorageBuffersItRendersAndSaysSo)
{
  // The ctest "Rendering.VolumeMapper.NoShaderStorageBuffers" runs this in a context that
  // hides OpenGL 4.3 and GL_ARB_shader_storage_buffer_object (Mesa's
  // MESA_GL_VERSION_OVERRIDE and MESA_EXTENSION_OVERRIDE).
  if (!std::getenv("DUALVISIBILITY_EXPECT_NO_SSBO"))
  {
    GTEST_SKIP() << "needs a context without SSBOs: see the ctest NoShaderStorageBuffers";
  }
  vtkNew<vtkPETCTPhantomSource> source;
  source->SetCTDimensions(64, 40, 116);
  source->SetPETDimensions(32, 20, 58);
  source->FitSpacingToBody();
  source->Update();
  auto ct = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  auto pet = vtkImageData::SafeDownCast(source->GetOutputDataObject(1));
  auto ctProperty = MakeRampProperty(-300, 300, 0.15, 8.0);
  auto petProperty = MakeRampProperty(1.5, 20, 0.6, 8.0);
  GPUScene scene(ct, pet, ctProperty, petProperty, 64, 64, 4.0);
  scene.Camera->SetFocalPoint(0, 0, 458);
  scene.Camera->SetPosition(0, -1500, 458);
  scene.Camera->SetViewUp(0, 0, 1);
  scene.Camera->SetViewAngle(40);
  scene.Camera->SetClippingRange(1000, 2000);
  vtkNew<MessageRecorder> messages;
  messages->Observe(scene.Mapper);
  scene.Render();
  EXPECT_FALSE(scene.Mapper->GetHistogramsValid());
  EXPECT_TRUE(messages->HasWarning("OpenGL 4.3")) << messages->Summary();
  EXPECT_GT(scene.WindowAlphaSum(), 100.0) << "the volumes are still drawn";
}
