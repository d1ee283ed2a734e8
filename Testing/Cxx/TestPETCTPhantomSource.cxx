// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The built-in PET-CT phantom: grids as set, plausible HU and SUV in the organs, lesions in
// shared uptake ranges, one world frame for both outputs, deterministic output.
#include "vtkPETCTPhantomSource.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{

// The value of @a image at the grid point nearest to world point @a p.
double ValueAt(vtkImageData* image, double x, double y, double z)
{
  const double p[3] = { x, y, z };
  const vtkIdType id = image->FindPoint(const_cast<double*>(p));
  EXPECT_GE(id, 0) << "point outside the grid";
  return id < 0 ? NAN : image->GetPointData()->GetScalars()->GetComponent(id, 0);
}

struct Phantom : public ::testing::Test
{
  vtkNew<vtkPETCTPhantomSource> Source;
  vtkImageData* CT = nullptr;
  vtkImageData* PET = nullptr;

  void SetUp() override
  {
    this->Source->NoiseOff();
    this->Source->Update();
    this->CT = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(0));
    this->PET = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(1));
  }
};

} // namespace

TEST_F(Phantom, GridsAreAsSet)
{
  int dims[3];
  this->CT->GetDimensions(dims);
  EXPECT_EQ(dims[0], 128);
  EXPECT_EQ(dims[1], 80);
  EXPECT_EQ(dims[2], 232);
  this->PET->GetDimensions(dims);
  EXPECT_EQ(dims[0], 64);
  EXPECT_EQ(dims[2], 116);
  EXPECT_DOUBLE_EQ(this->PET->GetSpacing()[0], 8.0);
  EXPECT_STREQ(this->CT->GetPointData()->GetScalars()->GetName(), "HU");
  EXPECT_STREQ(this->PET->GetPointData()->GetScalars()->GetName(), "SUV");

  this->Source->SetCTDimensions(30, 20, 40);
  this->Source->SetCTSpacing(2, 3, 4);
  this->Source->Update();
  auto* ct = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(0));
  ct->GetDimensions(dims);
  EXPECT_EQ(dims[0] * dims[1] * dims[2], 30 * 20 * 40);
  EXPECT_DOUBLE_EQ(ct->GetSpacing()[1], 3.0);
}

TEST_F(Phantom, BothGridsShareOneWorldFrame)
{
  double ct[6], pet[6];
  this->CT->GetBounds(ct);
  this->PET->GetBounds(pet);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(0.5 * (ct[2 * a] + ct[2 * a + 1]), 0.5 * (pet[2 * a] + pet[2 * a + 1]), 1e-9);
  }
  double body[6];
  vtkPETCTPhantomSource::GetBodyBounds(body);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_LE(ct[2 * a], body[2 * a] + 4);
    EXPECT_GE(ct[2 * a + 1], body[2 * a + 1] - 4);
  }
}

TEST_F(Phantom, CTInHounsfieldUnits)
{
  double range[2];
  this->CT->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_NEAR(range[0], -1000, 1);
  EXPECT_GT(range[1], 1200);
  EXPECT_LT(range[1], 1600);
  EXPECT_NEAR(ValueAt(this->CT, 250, 0, 900), -1000, 1); // air beside the head
  EXPECT_NEAR(ValueAt(this->CT, 80, 10, 600), -820, 30); // right lung
  EXPECT_NEAR(ValueAt(this->CT, -80, 0, 440), 60, 15);   // liver
  EXPECT_GT(ValueAt(this->CT, 95, 5 + 12, 170), 1000);   // femoral cortex
  EXPECT_NEAR(ValueAt(this->CT, 40, 5, 800), 35, 15);    // brain
}

TEST_F(Phantom, PETInSUV)
{
  double range[2];
  this->PET->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_GE(range[0], 0.0);
  const double bladder = ValueAt(this->PET, 0, -35, 355);
  EXPECT_NEAR(range[1], bladder, 0.15 * bladder) << "the bladder is the hottest structure";
  EXPECT_GT(bladder, 15);
  EXPECT_NEAR(ValueAt(this->PET, -40, 20, 470), 2.5, 0.3); // liver
  EXPECT_GT(ValueAt(this->PET, 0, 5, 800), 5.0);           // brain
  EXPECT_GT(ValueAt(this->PET, -100, -25, 195), 5.0);      // thigh sarcoma, viable rim
  EXPECT_NEAR(ValueAt(this->PET, 240, 0, 170), 0.0, 0.01); // air beside the thigh
  EXPECT_LT(ValueAt(this->PET, 80, 30, 560), 1.0);         // lung
}

TEST_F(Phantom, LesionsShareUptakeRangesWithNormalOrgans)
{
  // The lung nodule (SUV 8) and the myocardium (7), the neck node and the kidney cortex
  // (4.5): a whole-body histogram cannot tell them apart, an ROI can.
  this->Source->SetPETSpacing(4, 4, 4);
  this->Source->SetPETDimensions(128, 80, 232);
  this->Source->Update();
  auto* pet = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(1));
  const double nodule = ValueAt(pet, 85, -15, 615);
  const double node = ValueAt(pet, 35, 0, 710);
  const double kidney = ValueAt(pet, 72 + 20, 55, 410);
  EXPECT_GT(nodule, 4.0);
  EXPECT_GT(node, 2.5);
  EXPECT_NEAR(kidney, 4.5, 1.0);
  EXPECT_GT(ValueAt(pet, -15, -25, 540 + 45), 4.0); // myocardium
}

TEST_F(Phantom, Deterministic)
{
  vtkNew<vtkPETCTPhantomSource> a, b;
  a->SetCTDimensions(40, 30, 60);
  b->SetCTDimensions(40, 30, 60);
  a->FitSpacingToBody();
  b->FitSpacingToBody();
  a->Update();
  b->Update();
  for (int port = 0; port < 2; ++port)
  {
    auto* va = vtkFloatArray::SafeDownCast(
      vtkImageData::SafeDownCast(a->GetOutputDataObject(port))->GetPointData()->GetScalars());
    auto* vb = vtkFloatArray::SafeDownCast(
      vtkImageData::SafeDownCast(b->GetOutputDataObject(port))->GetPointData()->GetScalars());
    ASSERT_EQ(va->GetNumberOfValues(), vb->GetNumberOfValues());
    for (vtkIdType i = 0; i < va->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(va->GetValue(i), vb->GetValue(i)) << "port " << port << " value " << i;
    }
  }
}

TEST_F(Phantom, NoiseIsSmall)
{
  vtkNew<vtkPETCTPhantomSource> noisy;
  noisy->Update();
  auto* ct = vtkImageData::SafeDownCast(noisy->GetOutputDataObject(0));
  double sum = 0, sum2 = 0;
  int n = 0;
  for (double y = -10; y <= 10; y += 4)
  {
    const double v = ValueAt(ct, -80, y, 440); // liver
    sum += v;
    sum2 += v * v;
    ++n;
  }
  const double mean = sum / n, sd = std::sqrt(std::max(sum2 / n - mean * mean, 0.0));
  EXPECT_NEAR(mean, 60, 15);
  EXPECT_GT(sd, 0.5);
  EXPECT_LT(sd, 20);
}

TEST(PhantomBadInput, NonPositiveSpacingIsAnError)
{
  vtkNew<vtkPETCTPhantomSource> source;
  source->SetCTSpacing(0, 1, 1);
  source->Update(); // prints the error; must not crash
  auto* ct = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  EXPECT_EQ(ct->GetNumberOfPoints(), 0);
}
