// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkResamplePETToCTGrid: trilinear in world coordinates with both direction matrices (exact
// for a linear function), 0 outside the PET, the PET's field data kept, bad input refused.
#include "dualvisTestScenes.h"
#include "vtkResamplePETToCTGrid.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>

using dualvis::test::MessageRecorder;

namespace
{
constexpr double Pi = 3.14159265358979323846;

double Linear(const double p[3])
{
  return 2.0 * p[0] - 3.0 * p[1] + 0.5 * p[2] + 7.0;
}

// An image whose direction is a rotation by @a degrees about @a axis (0 x, 2 z).
vtkSmartPointer<vtkImageData> Grid(
  const int dims[3], const double spacing[3], const double origin[3], int axis, double degrees)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  const double c = std::cos(degrees * Pi / 180.0), s = std::sin(degrees * Pi / 180.0);
  if (axis == 2)
  {
    image->SetDirectionMatrix(c, -s, 0, s, c, 0, 0, 0, 1);
  }
  else
  {
    image->SetDirectionMatrix(1, 0, 0, 0, c, -s, 0, s, c);
  }
  return image;
}

// A PET holding Linear(world position) at its points.
vtkSmartPointer<vtkImageData> LinearPET()
{
  const int dims[3] = { 10, 12, 8 };
  const double spacing[3] = { 4, 5, 6 };
  const double origin[3] = { -20, -30, -25 };
  vtkSmartPointer<vtkImageData> pet = Grid(dims, spacing, origin, 2, 30.0);
  pet->AllocateScalars(VTK_DOUBLE, 1);
  auto* values = vtkDoubleArray::SafeDownCast(pet->GetPointData()->GetScalars());
  values->SetName("SUV");
  for (vtkIdType id = 0; id < pet->GetNumberOfPoints(); ++id)
  {
    double p[3];
    pet->GetPoint(id, p);
    values->SetValue(id, Linear(p));
  }
  vtkNew<vtkDoubleArray> factor;
  factor->SetName("SUVFactor");
  factor->InsertNextValue(2.5e-4);
  pet->GetFieldData()->AddArray(factor);
  return pet;
}
} // namespace

TEST(ResamplePETToCTGrid, TrilinearInWorldCoordinatesOutsideIsZero)
{
  vtkSmartPointer<vtkImageData> pet = LinearPET();
  const int dims[3] = { 20, 20, 20 };
  const double spacing[3] = { 2.5, 2.5, 2.5 };
  const double origin[3] = { -15, -15, -15 };
  vtkSmartPointer<vtkImageData> ct = Grid(dims, spacing, origin, 0, 20.0);
  ct->AllocateScalars(VTK_SHORT, 1);

  vtkNew<vtkResamplePETToCTGrid> resample;
  resample->SetPETData(pet);
  resample->SetCTData(ct);
  resample->Update();
  vtkImageData* out = resample->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), ct->GetNumberOfPoints());
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_DOUBLE_EQ(out->GetSpacing()[a], spacing[a]);
    EXPECT_DOUBLE_EQ(out->GetOrigin()[a], origin[a]);
  }
  EXPECT_DOUBLE_EQ(
    out->GetDirectionMatrix()->GetElement(1, 2), ct->GetDirectionMatrix()->GetElement(1, 2));
  auto* values = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  ASSERT_NE(values, nullptr);
  EXPECT_STREQ(values->GetName(), "SUV");

  // Inside the PET's samples: exact (trilinear reproduces a linear function). Within half a
  // voxel beyond them: the edge value, so between the function's extremes. Further: 0.
  int inside = 0, margin = 0, outside = 0;
  int petDims[3];
  pet->GetDimensions(petDims);
  double range[2];
  pet->GetPointData()->GetScalars()->GetRange(range);
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double p[3], q[3];
    out->GetPoint(id, p);
    pet->TransformPhysicalPointToContinuousIndex(p, q); // VTK's own inverse, independent
    bool in = true, nearby = true;
    for (int a = 0; a < 3; ++a)
    {
      in = in && q[a] >= -1e-9 && q[a] <= petDims[a] - 1 + 1e-9;
      nearby = nearby && q[a] >= -0.5 + 1e-6 && q[a] <= petDims[a] - 0.5 - 1e-6;
    }
    if (in)
    {
      ++inside;
      ASSERT_NEAR(values->GetValue(id), Linear(p), 1e-3) << "point " << id;
    }
    else if (nearby)
    {
      ++margin;
      ASSERT_GE(values->GetValue(id), range[0] - 1e-3) << "point " << id;
      ASSERT_LE(values->GetValue(id), range[1] + 1e-3) << "point " << id;
    }
    else if (q[0] < -0.5 - 1e-6 || q[1] < -0.5 - 1e-6 || q[2] < -0.5 - 1e-6 ||
      q[0] > petDims[0] - 0.5 + 1e-6 || q[1] > petDims[1] - 0.5 + 1e-6 ||
      q[2] > petDims[2] - 0.5 + 1e-6)
    {
      ++outside;
      ASSERT_EQ(values->GetValue(id), 0.0f) << "point " << id;
    }
  }
  EXPECT_GT(margin, 100);
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
  EXPECT_DOUBLE_EQ(out->GetFieldData()->GetArray("SUVFactor")->GetComponent(0, 0), 2.5e-4);

  resample->SetOutsideValue(-1.0);
  resample->Update();
  values = vtkFloatArray::SafeDownCast(resample->GetOutput()->GetPointData()->GetScalars());
  int minusOne = 0;
  for (vtkIdType id = 0; id < values->GetNumberOfValues(); ++id)
  {
    minusOne += values->GetValue(id) == -1.0f ? 1 : 0;
  }
  EXPECT_GE(minusOne, outside);
  EXPECT_LE(minusOne, out->GetNumberOfPoints() - inside - margin);
}

TEST(ResamplePETToCTGrid, SameGridIsIdentity)
{
  vtkSmartPointer<vtkImageData> pet = LinearPET();
  vtkNew<vtkResamplePETToCTGrid> resample;
  resample->SetPETData(pet);
  resample->SetCTData(pet);
  resample->Update();
  auto* in = vtkDoubleArray::SafeDownCast(pet->GetPointData()->GetScalars());
  auto* out = vtkFloatArray::SafeDownCast(resample->GetOutput()->GetPointData()->GetScalars());
  ASSERT_EQ(in->GetNumberOfValues(), out->GetNumberOfValues());
  for (vtkIdType i = 0; i < in->GetNumberOfValues(); ++i)
  {
    ASSERT_NEAR(out->GetValue(i), in->GetValue(i), 1e-4);
  }
}

TEST(ResamplePETToCTGrid, DifferentFramesAreWarnedAboutEmptyPETRefused)
{
  vtkSmartPointer<vtkImageData> pet = LinearPET();
  vtkSmartPointer<vtkImageData> ct = LinearPET();
  for (auto& pair : { std::make_pair(pet, "1.2.3"), std::make_pair(ct, "1.2.4") })
  {
    vtkNew<vtkStringArray> frame;
    frame->SetName("FrameOfReferenceUID");
    frame->InsertNextValue(pair.second);
    pair.first->GetFieldData()->AddArray(frame);
  }
  vtkNew<vtkResamplePETToCTGrid> resample;
  vtkNew<MessageRecorder> messages;
  messages->Observe(resample);
  resample->SetPETData(pet);
  resample->SetCTData(ct);
  resample->Update();
  EXPECT_TRUE(messages->HasWarning("FrameOfReferenceUID 1.2.3 is not the CT's 1.2.4"))
    << messages->Summary();

  vtkNew<vtkImageData> empty;
  resample->SetPETData(empty);
  resample->Update(); // an error, no crash
  EXPECT_TRUE(messages->HasError("no point scalars")) << messages->Summary();
}
