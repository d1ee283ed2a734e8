// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkCTBedRemoval on the phantom's CT (air -1000 HU, a body) with a synthetic table added
// under the body's back (+y, posterior): a separate table is dropped by the connected
// components, a touching one by the bed template or by the opening; the body stays intact
// (voxel counts against the table-free CT), lungs are filled, bad input is refused.
#include "dualvisTestScenes.h"
#include "vtkCTBedRemoval.h"
#include "vtkPETCTPhantomSource.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using dualvis::test::MessageRecorder;

namespace
{
// The phantom's CT at 8 mm (64 x 40 x 116): y from -156 to +156 mm; the trunk's back at
// y = +120, thighs +80, head +100.
vtkSmartPointer<vtkImageData> PhantomCT(bool noise)
{
  vtkNew<vtkPETCTPhantomSource> phantom;
  phantom->SetCTDimensions(64, 40, 116);
  phantom->SetCTSpacing(8, 8, 8);
  phantom->SetPETDimensions(2, 2, 2);
  phantom->SetNoise(noise);
  phantom->Update();
  auto ct = vtkSmartPointer<vtkImageData>::New();
  ct->DeepCopy(vtkImageData::SafeDownCast(phantom->GetOutputDataObject(0)));
  return ct;
}

// A table top of @a hu between y0 and y1 (mm), 480 mm wide, along the whole body; returns the
// number of voxels painted.
vtkIdType AddTable(vtkImageData* ct, double y0, double y1, float hu)
{
  auto* values = vtkFloatArray::SafeDownCast(ct->GetPointData()->GetScalars());
  vtkIdType painted = 0;
  for (vtkIdType id = 0; id < ct->GetNumberOfPoints(); ++id)
  {
    double p[3];
    ct->GetPoint(id, p);
    if (p[1] >= y0 && p[1] <= y1 && std::abs(p[0]) <= 240.0)
    {
      values->SetValue(id, hu);
      ++painted;
    }
  }
  return painted;
}

// The same grid holding only air and the table: a CT of the empty table.
vtkSmartPointer<vtkImageData> BedTemplate(vtkImageData* like, double y0, double y1, float hu)
{
  auto bed = vtkSmartPointer<vtkImageData>::New();
  bed->CopyStructure(like);
  bed->AllocateScalars(VTK_FLOAT, 1);
  bed->GetPointData()->GetScalars()->Fill(-1000.0);
  AddTable(bed, y0, y1, hu);
  return bed;
}

struct Removal
{
  vtkNew<vtkCTBedRemoval> Filter;
  vtkImageData* Cleaned = nullptr;
  vtkUnsignedCharArray* Mask = nullptr;

  // With a fixed -500 HU threshold unless @a otsu: Otsu's threshold moves a little when a
  // table enters the histogram, and with it the body's antialiased edge voxels.
  Removal(vtkImageData* ct, vtkImageData* bed = nullptr, double opening = 0.0, bool fill = true,
    bool otsu = false)
  {
    this->Filter->SetCTData(ct);
    this->Filter->SetThresholdMode(otsu ? vtkCTBedRemoval::OTSU : vtkCTBedRemoval::FIXED);
    if (bed)
    {
      this->Filter->SetBedTemplateData(bed);
    }
    this->Filter->SetOpeningRadius(opening);
    this->Filter->SetFillHoles(fill);
    this->Filter->Update();
    this->Cleaned = vtkImageData::SafeDownCast(this->Filter->GetOutputDataObject(0));
    this->Mask = vtkUnsignedCharArray::SafeDownCast(
      vtkImageData::SafeDownCast(this->Filter->GetOutputDataObject(1))
        ->GetPointData()
        ->GetScalars());
  }

  // Mask voxels with y in [y0, y1] (the table's rows).
  vtkIdType InRows(double y0, double y1)
  {
    vtkIdType n = 0;
    for (vtkIdType id = 0; id < this->Cleaned->GetNumberOfPoints(); ++id)
    {
      double p[3];
      this->Cleaned->GetPoint(id, p);
      n += (p[1] >= y0 && p[1] <= y1 && this->Mask->GetValue(id)) ? 1 : 0;
    }
    return n;
  }
};
} // namespace

TEST(CTBedRemoval, SeparateTableIsGoneBodyIntact)
{
  vtkSmartPointer<vtkImageData> plain = PhantomCT(false);
  Removal reference(plain);
  const vtkIdType body = reference.Filter->GetBodyVoxelCount();
  EXPECT_GT(body, 30000);
  EXPECT_EQ(reference.Filter->GetRemovedVoxelCount(), 0) << "nothing but the body in the phantom";
  EXPECT_DOUBLE_EQ(reference.Filter->GetThresholdUsed(), -500.0);

  vtkSmartPointer<vtkImageData> ct = PhantomCT(false);
  const vtkIdType table = AddTable(ct, 136.0, 156.0, 200.0f); // 16 mm of air under the back
  Removal removal(ct);
  EXPECT_EQ(removal.Filter->GetBodyVoxelCount(), body);
  EXPECT_EQ(removal.Filter->GetRemovedVoxelCount(), table);
  EXPECT_EQ(removal.InRows(136.0, 156.0), 0);
  for (vtkIdType id = 0; id < ct->GetNumberOfPoints(); ++id)
  {
    ASSERT_EQ(removal.Mask->GetValue(id), reference.Mask->GetValue(id)) << "voxel " << id;
    const float original =
      static_cast<float>(ct->GetPointData()->GetScalars()->GetComponent(id, 0));
    const float cleaned =
      static_cast<float>(removal.Cleaned->GetPointData()->GetScalars()->GetComponent(id, 0));
    ASSERT_EQ(cleaned, removal.Mask->GetValue(id) ? original : -1000.0f) << "voxel " << id;
  }
  EXPECT_STREQ(removal.Cleaned->GetPointData()->GetScalars()->GetName(), "HU");
  EXPECT_STREQ(removal.Mask->GetName(), "BodyMask");
  EXPECT_EQ(removal.Cleaned->GetFieldData()->GetArray("BodyVoxelCount")->GetComponent(0, 0), body);
  std::cout << "bed removal, phantom 64 x 40 x 116 at 8 mm: threshold "
            << removal.Filter->GetThresholdUsed() << " HU; body " << body
            << " voxels without a table and " << removal.Filter->GetBodyVoxelCount()
            << " with one; table " << table << " voxels, removed "
            << removal.Filter->GetRemovedVoxelCount() << "\n";
}

TEST(CTBedRemoval, AdaptiveThresholdFindsTheSameBody)
{
  vtkSmartPointer<vtkImageData> ct = PhantomCT(false);
  const vtkIdType table = AddTable(ct, 136.0, 156.0, 200.0f);
  Removal fixed(ct);
  Removal otsu(ct, nullptr, 0.0, true, true);
  EXPECT_GE(otsu.Filter->GetThresholdUsed(), -800.0);
  EXPECT_LE(otsu.Filter->GetThresholdUsed(), -250.0);
  EXPECT_EQ(otsu.InRows(136.0, 156.0), 0);
  EXPECT_EQ(otsu.Filter->GetRemovedVoxelCount(), table);
  // The two thresholds differ only on the body's antialiased edge voxels.
  EXPECT_NEAR(static_cast<double>(otsu.Filter->GetBodyVoxelCount()),
    static_cast<double>(fixed.Filter->GetBodyVoxelCount()),
    0.01 * fixed.Filter->GetBodyVoxelCount());
  std::cout << "bed removal, Otsu: threshold " << otsu.Filter->GetThresholdUsed() << " HU, body "
            << otsu.Filter->GetBodyVoxelCount()
            << " voxels (fixed -500 HU: " << fixed.Filter->GetBodyVoxelCount() << ")\n";
}

TEST(CTBedRemoval, TableFusedToTheBackNeedsTheTemplate)
{
  const vtkIdType body = Removal(PhantomCT(false)).Filter->GetBodyVoxelCount();
  vtkSmartPointer<vtkImageData> ct = PhantomCT(false);
  const vtkIdType table = AddTable(ct, 124.0, 156.0, 200.0f); // right under the back

  // Thresholds and components alone keep it: it is one component with the body.
  Removal alone(ct);
  EXPECT_EQ(alone.InRows(124.0, 156.0), table);

  // The template of the empty table subtracts it exactly.
  Removal subtracted(ct, BedTemplate(ct, 124.0, 156.0, 200.0f));
  EXPECT_EQ(subtracted.Filter->GetTemplateVoxelCount(), table);
  EXPECT_EQ(subtracted.InRows(124.0, 156.0), 0);
  EXPECT_EQ(subtracted.Filter->GetBodyVoxelCount(), body);

  // A template on a grid of its own (4 mm, shifted): sampled in world coordinates.
  vtkNew<vtkPETCTPhantomSource> fine;
  fine->SetCTDimensions(128, 81, 232);
  fine->SetCTSpacing(4, 4, 4);
  fine->SetPETDimensions(2, 2, 2);
  fine->Update();
  vtkSmartPointer<vtkImageData> other =
    BedTemplate(vtkImageData::SafeDownCast(fine->GetOutputDataObject(0)), 122.0, 158.0, 200.0f);
  Removal resampled(ct, other);
  EXPECT_EQ(resampled.InRows(124.0, 156.0), 0);
  EXPECT_EQ(resampled.Filter->GetBodyVoxelCount(), body);
  std::cout << "bed removal, table fused to the back (" << table << " voxels): body " << body
            << "; threshold only " << alone.Filter->GetBodyVoxelCount()
            << " (table kept: " << alone.InRows(124.0, 156.0) << "); with the template "
            << subtracted.Filter->GetBodyVoxelCount() << " (removed by it "
            << subtracted.Filter->GetTemplateVoxelCount() << "); template on a 4 mm grid "
            << resampled.Filter->GetBodyVoxelCount() << "\n";
}

TEST(CTBedRemoval, ThinBridgeToTheTableIsCutByTheOpening)
{
  const vtkIdType body = Removal(PhantomCT(false)).Filter->GetBodyVoxelCount();
  vtkSmartPointer<vtkImageData> ct = PhantomCT(false);
  const vtkIdType table = AddTable(ct, 136.0, 156.0, 200.0f);
  // A strap one voxel across (x = 4, z = 500 mm) from the back (y 116) down to the table.
  auto* values = vtkFloatArray::SafeDownCast(ct->GetPointData()->GetScalars());
  vtkIdType strap = 0;
  for (vtkIdType id = 0; id < ct->GetNumberOfPoints(); ++id)
  {
    double p[3];
    ct->GetPoint(id, p);
    if (std::abs(p[0] - 4.0) < 1.0 && std::abs(p[2] - 500.0) < 4.0 && p[1] > 118.0 && p[1] < 136.0)
    {
      values->SetValue(id, 100.0f);
      ++strap;
    }
  }
  ASSERT_GT(strap, 0);

  Removal alone(ct);
  EXPECT_EQ(alone.InRows(136.0, 156.0), table) << "the strap joins the table to the body";

  // The opening rounds the body's corners too: at 8 mm voxels and an 8 mm radius, about 4 %.
  Removal opened(ct, nullptr, 8.0);
  EXPECT_EQ(opened.InRows(120.0, 156.0), 0) << "strap and table are gone";
  EXPECT_LT(opened.Filter->GetBodyVoxelCount(), body);
  EXPECT_GT(static_cast<double>(opened.Filter->GetBodyVoxelCount()), 0.95 * body);
  std::cout << "bed removal, table on a one-voxel strap: body " << body << "; threshold only "
            << alone.Filter->GetBodyVoxelCount() << "; opening 8 mm "
            << opened.Filter->GetBodyVoxelCount()
            << " (table and strap in the mask: " << opened.InRows(120.0, 156.0) << ")\n";
}

TEST(CTBedRemoval, LungsAreFilledNoisyCTWorks)
{
  vtkSmartPointer<vtkImageData> ct = PhantomCT(true);
  const vtkIdType table = AddTable(ct, 136.0, 156.0, 150.0f);
  Removal filled(ct);
  Removal holes(ct, nullptr, 0.0, false);
  const double lung[3] = { 78.0, 5.0, 585.0 };
  const vtkIdType id = ct->FindPoint(const_cast<double*>(lung));
  ASSERT_GE(id, 0);
  EXPECT_LT(ct->GetPointData()->GetScalars()->GetComponent(id, 0), -700.0);
  EXPECT_EQ(filled.Mask->GetValue(id), 1) << "the lung is inside the body";
  EXPECT_EQ(holes.Mask->GetValue(id), 0);
  EXPECT_GT(filled.Filter->GetBodyVoxelCount(), holes.Filter->GetBodyVoxelCount() + 1000);
  EXPECT_EQ(filled.InRows(136.0, 156.0), 0);
  EXPECT_EQ(filled.Filter->GetRemovedVoxelCount(), table);

  // A fixed threshold is used and reported as set.
  vtkNew<vtkCTBedRemoval> fixed;
  fixed->SetCTData(ct);
  fixed->SetThresholdModeToFixed();
  fixed->SetBodyThreshold(-400.0);
  fixed->Update();
  EXPECT_DOUBLE_EQ(fixed->GetThresholdUsed(), -400.0);
  EXPECT_DOUBLE_EQ(vtkImageData::SafeDownCast(fixed->GetOutputDataObject(0))
                     ->GetFieldData()
                     ->GetArray("BodyThresholdHU")
                     ->GetComponent(0, 0),
    -400.0);
}

TEST(CTBedRemoval, BadInputIsAnError)
{
  vtkNew<vtkImageData> empty;
  vtkNew<vtkCTBedRemoval> filter;
  vtkNew<MessageRecorder> messages;
  messages->Observe(filter);
  filter->SetCTData(empty);
  filter->Update();
  EXPECT_TRUE(messages->HasError("no point scalars")) << messages->Summary();

  // An all-air CT: an empty mask, said in a warning.
  vtkNew<vtkImageData> air;
  air->SetDimensions(8, 8, 4);
  air->AllocateScalars(VTK_SHORT, 1);
  air->GetPointData()->GetScalars()->Fill(-1000);
  filter->SetCTData(air);
  filter->Update();
  EXPECT_EQ(filter->GetBodyVoxelCount(), 0);
  EXPECT_TRUE(messages->HasWarning("body mask is empty")) << messages->Summary();
}
