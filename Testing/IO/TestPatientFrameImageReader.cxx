// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPatientFrameImageReader: NIfTI (RAS, qform/sform) and MetaImage (LPS, TransformMatrix)
// placed in DICOM's LPS patient frame; the real abdominal CT against its own header's sform;
// bad files refused.
#include "dualvisTestDICOM.h"
#include "dualvisTestScenes.h"
#include "vtkPatientFrameImageReader.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>

using dualvis::test::MessageRecorder;
using dualvis::test::ScratchFolder;

namespace
{
namespace fs = std::filesystem;

std::string FieldString(vtkImageData* image, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string("(absent)");
}

// A 5 x 4 x 3 short image, value = 100 k + 10 j + i, spacing 2, 3, 4.
vtkNew<vtkImageData> SmallImage()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(5, 4, 3);
  image->SetSpacing(2, 3, 4);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* values = vtkShortArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        values->SetValue(i + 5 * (j + 4 * k), static_cast<short>(100 * k + 10 * j + i));
      }
    }
  }
  return image;
}
} // namespace

TEST(PatientFrameImageReader, NIfTIQFormGoesFromRASToLPS)
{
  const std::string folder = ScratchFolder("nifti");
  const std::string file = (fs::path(folder) / "pet.nii.gz").string();
  // qform: a 90 degree turn about z (x -> y) and an offset, in RAS.
  vtkNew<vtkMatrix4x4> qform;
  const double m[16] = { 0, -1, 0, 10, 1, 0, 0, -20, 0, 0, 1, 30, 0, 0, 0, 1 };
  qform->DeepCopy(m);
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(SmallImage());
  writer->SetQFormMatrix(qform);
  writer->SetFileName(file.c_str());
  writer->Write();

  vtkNew<vtkPatientFrameImageReader> reader;
  vtkNew<MessageRecorder> messages;
  messages->Observe(reader);
  reader->SetFileName(file.c_str());
  reader->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->Summary();
  vtkImageData* image = reader->GetOutput();
  EXPECT_EQ(image->GetNumberOfPoints(), 60);
  EXPECT_EQ(FieldString(image, "PatientFrame"), "LPS");
  EXPECT_EQ(FieldString(image, "SourceFormat"), "NIfTI");
  EXPECT_NE(FieldString(image, "SourceMatrix").find("qform"), std::string::npos);
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        // RAS = R (2i, 3j, 4k) + t = (10 - 3j, -20 + 2i, 30 + 4k); LPS negates x and y.
        const double lps[3] = { -(10.0 - 3.0 * j), -(-20.0 + 2.0 * i), 30.0 + 4.0 * k };
        double world[3];
        image->TransformIndexToPhysicalPoint(i, j, k, world);
        for (int a = 0; a < 3; ++a)
        {
          ASSERT_NEAR(world[a], lps[a], 1e-4) << i << " " << j << " " << k << " axis " << a;
        }
        ASSERT_EQ(image->GetScalarComponentAsDouble(i, j, k, 0), 100 * k + 10 * j + i);
      }
    }
  }
  fs::remove_all(folder);
}

TEST(PatientFrameImageReader, RealNIfTICTMatchesItsHeader)
{
  const fs::path file = fs::path(DUALVISIBILITY_DATA_DIR) / "CT_abdomen" / "example_ct.nii.gz";
  if (!fs::exists(file))
  {
    GTEST_SKIP() << "the real data is absent (" << file.string() << "): skipped";
  }
  vtkNew<vtkPatientFrameImageReader> reader;
  vtkNew<MessageRecorder> messages;
  messages->Observe(reader);
  reader->SetFileName(file.string().c_str());
  reader->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->Summary();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 122);
  EXPECT_EQ(dims[1], 101);
  EXPECT_EQ(dims[2], 112);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(image->GetSpacing()[a], 3.0, 1e-4);
  }

  // Independently: the header's own sform rows map NIfTI voxel (i, j, k) to RAS.
  vtkNew<vtkNIFTIImageReader> raw;
  raw->SetFileName(file.string().c_str());
  raw->UpdateInformation();
  vtkNIFTIImageHeader* header = raw->GetNIFTIHeader();
  ASSERT_GT(header->GetSFormCode(), 0) << "this file has an sform";
  double rows[3][4];
  header->GetSRowX(rows[0]);
  header->GetSRowY(rows[1]);
  header->GetSRowZ(rows[2]);
  const bool flipped = raw->GetQFac() < 0; // VTK's slice K is NIfTI's nk - 1 - k
  const int corners[4][3] = { { 0, 0, 0 }, { 121, 0, 0 }, { 0, 100, 111 }, { 60, 50, 30 } };
  for (const auto& c : corners)
  {
    const int kNIfTI = flipped ? dims[2] - 1 - c[2] : c[2];
    double ras[3];
    for (int r = 0; r < 3; ++r)
    {
      ras[r] = rows[r][0] * c[0] + rows[r][1] * c[1] + rows[r][2] * kNIfTI + rows[r][3];
    }
    double world[3];
    image->TransformIndexToPhysicalPoint(c[0], c[1], c[2], world);
    EXPECT_NEAR(world[0], -ras[0], 0.01);
    EXPECT_NEAR(world[1], -ras[1], 0.01);
    EXPECT_NEAR(world[2], ras[2], 0.01);
  }
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_LT(range[0], -900.0); // HU
  EXPECT_GT(range[1], 500.0);
  double origin[3];
  image->GetOrigin(origin);
  std::cout << "CT_abdomen NIfTI in LPS: origin (" << origin[0] << ", " << origin[1] << ", "
            << origin[2] << "), direction diagonal ("
            << image->GetDirectionMatrix()->GetElement(0, 0) << ", "
            << image->GetDirectionMatrix()->GetElement(1, 1) << ", "
            << image->GetDirectionMatrix()->GetElement(2, 2) << "), qform code "
            << header->GetQFormCode() << ", sform code " << header->GetSFormCode() << ", qfac "
            << raw->GetQFac() << ", HU " << range[0] << " to " << range[1] << "\n";
}

TEST(PatientFrameImageReader, MetaImageTransformMatrixIsApplied)
{
  const std::string folder = ScratchFolder("metaimage");
  const fs::path header = fs::path(folder) / "ct.mhd";
  {
    std::ofstream out(header);
    out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
           "CompressedData = False\n"
           "TransformMatrix = 0 1 0 -1 0 0 0 0 1\n" // axis 0 along +y, axis 1 along -x
           "Offset = 5 6 7\nCenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\n"
           "ElementSpacing = 1 2 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
           "ElementDataFile = ct.raw\n";
    std::ofstream raw(fs::path(folder) / "ct.raw", std::ios::binary);
    for (int16_t v = 0; v < 24; ++v)
    {
      raw.write(reinterpret_cast<const char*>(&v), sizeof(v));
    }
  }
  vtkNew<vtkPatientFrameImageReader> reader;
  vtkNew<MessageRecorder> messages;
  messages->Observe(reader);
  reader->SetFileName(header.string().c_str());
  EXPECT_EQ(reader->CanReadFile(header.string().c_str()), 1);
  reader->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->Summary();
  vtkImageData* image = reader->GetOutput();
  EXPECT_EQ(FieldString(image, "SourceFormat"), "MetaImage");
  EXPECT_EQ(FieldString(image, "AnatomicalOrientation"), "RAI");
  const int i = 3, j = 2, k = 1;
  double world[3];
  image->TransformIndexToPhysicalPoint(i, j, k, world);
  // Offset + i * 1 * (0, 1, 0) + j * 2 * (-1, 0, 0) + k * 3 * (0, 0, 1).
  EXPECT_NEAR(world[0], 5.0 - 2.0 * j, 1e-9);
  EXPECT_NEAR(world[1], 6.0 + 1.0 * i, 1e-9);
  EXPECT_NEAR(world[2], 7.0 + 3.0 * k, 1e-9);
  EXPECT_EQ(image->GetScalarComponentAsDouble(i, j, k, 0), i + 4 * (j + 3 * k));
  fs::remove_all(folder);
}

TEST(PatientFrameImageReader, BadFilesAreRefused)
{
  const std::string folder = ScratchFolder("badnifti");
  const std::string garbage = (fs::path(folder) / "broken.nii").string();
  std::ofstream(garbage) << "not a NIfTI header at all";
  const std::string other = (fs::path(folder) / "image.png").string();
  std::ofstream(other) << "png?";
  struct Case
  {
    std::string File;
    const char* Says;
  };
  const Case cases[] = { { (fs::path(folder) / "absent.nii").string(), "cannot open" },
    { other, "neither NIfTI" }, { garbage, "cannot read" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkPatientFrameImageReader> reader;
    vtkNew<MessageRecorder> messages;
    messages->Observe(reader);
    reader->SetFileName(c.File.c_str());
    reader->Update();
    EXPECT_TRUE(messages->HasError(c.Says)) << c.File << ": " << messages->Summary();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  }
  vtkNew<vtkPatientFrameImageReader> reader;
  EXPECT_EQ(reader->CanReadFile(garbage.c_str()), 0);
  fs::remove_all(folder);
}
