// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The DICOM reader answers piece requests (MPI ranks) with sub-extents: pieces 0..N-1 of N,
// asked for through the pipeline, are z slabs that cover the whole series, hold values
// bit-equal to a whole read with the same geometry, and decode only their own slices.
// VTK's extent translator splits cells, not points: neighbouring pieces share the one layer
// of points on their boundary (their cells are disjoint), so that layer is read by both. On a
// synthetic CT series and on STS_001's PET (skipped, saying so, where the real data is absent).
#include "dualvisTestDICOM.h"
#include "dualvisTestScenes.h"
#include "vtkPETCTDICOMReader.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using dualvis::test::CTSlice;
using dualvis::test::MessageRecorder;
using dualvis::test::ScratchFolder;
using dualvis::test::SliceSpec;
using dualvis::test::WriteSlice;

namespace
{
namespace fs = std::filesystem;

const fs::path PETFolder = fs::path(DUALVISIBILITY_DATA_DIR) / "STS_001" / "PET_wholebody";

double FieldDouble(vtkImageData* image, const char* name)
{
  vtkDataArray* a = image->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : -1.0;
}

// The whole series, read once, as the reference.
vtkSmartPointer<vtkImageData> ReadWhole(vtkPETCTDICOMReader* reader)
{
  reader->Update();
  auto whole = vtkSmartPointer<vtkImageData>::New();
  whole->DeepCopy(reader->GetOutput());
  return whole;
}

// Asks @a reader for pieces 0..n-1 of n and checks them against @a whole.
void CheckPieces(vtkPETCTDICOMReader* reader, vtkImageData* whole, int n)
{
  int wholeExtent[6];
  whole->GetExtent(wholeExtent);
  int dims[3];
  whole->GetDimensions(dims);
  std::vector<int> covered(static_cast<std::size_t>(whole->GetNumberOfPoints()), 0);
  int previousLast = wholeExtent[4];
  for (int p = 0; p < n; ++p)
  {
    reader->UpdatePiece(p, n, 0);
    vtkImageData* piece = reader->GetOutput();
    int e[6];
    piece->GetExtent(e);
    std::cout << "piece " << p << " of " << n << ": extent " << e[0] << " " << e[1] << " " << e[2]
              << " " << e[3] << " " << e[4] << " " << e[5] << ", "
              << reader->GetNumberOfDecodedSlices() << " slices decoded\n";
    ASSERT_LE(e[4], e[5]) << "piece " << p << " is empty";
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_GE(e[2 * a], wholeExtent[2 * a]) << "piece " << p << " axis " << a;
      EXPECT_LE(e[2 * a + 1], wholeExtent[2 * a + 1]) << "piece " << p << " axis " << a;
    }
    // A z slab (the translator splits the longest axis: z for these series), starting on
    // the layer where the previous piece ends.
    EXPECT_EQ(e[0], wholeExtent[0]) << "piece " << p;
    EXPECT_EQ(e[1], wholeExtent[1]) << "piece " << p;
    EXPECT_EQ(e[2], wholeExtent[2]) << "piece " << p;
    EXPECT_EQ(e[3], wholeExtent[3]) << "piece " << p;
    EXPECT_EQ(e[4], previousLast) << "piece " << p;
    previousLast = e[5];
    // Only the piece's own slices were decoded.
    EXPECT_EQ(reader->GetNumberOfDecodedSlices(), e[5] - e[4] + 1) << "piece " << p;
    EXPECT_EQ(FieldDouble(piece, "DecodedSlices"), e[5] - e[4] + 1) << "piece " << p;
    EXPECT_LT(reader->GetNumberOfDecodedSlices(), dims[2]) << "piece " << p;
    // The geometry of the whole read.
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(piece->GetOrigin()[a], whole->GetOrigin()[a]) << "piece " << p;
      EXPECT_EQ(piece->GetSpacing()[a], whole->GetSpacing()[a]) << "piece " << p;
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(piece->GetDirectionMatrix()->GetElement(r, c),
          whole->GetDirectionMatrix()->GetElement(r, c));
      }
    }
    EXPECT_STREQ(piece->GetPointData()->GetScalars()->GetName(),
      whole->GetPointData()->GetScalars()->GetName());
    // Values bit-equal to the whole read (SUV scaling included), voxel by voxel.
    int mismatches = 0;
    for (int k = e[4]; k <= e[5]; ++k)
    {
      for (int j = e[2]; j <= e[3]; ++j)
      {
        for (int i = e[0]; i <= e[1]; ++i)
        {
          const float* a = static_cast<const float*>(piece->GetScalarPointer(i, j, k));
          const float* b = static_cast<const float*>(whole->GetScalarPointer(i, j, k));
          mismatches += std::memcmp(a, b, sizeof(float)) != 0;
          ++covered[static_cast<std::size_t>(
            i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k))];
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "piece " << p << " of " << n;
  }
  EXPECT_EQ(previousLast, wholeExtent[5]) << "the last piece ends on the last slice";
  // The union is the series; only the n - 1 boundary layers are in two pieces, none in more.
  int missing = 0;
  int shared = 0;
  int inMore = 0;
  for (int c : covered)
  {
    missing += c == 0;
    shared += c == 2;
    inMore += c > 2;
  }
  EXPECT_EQ(missing, 0) << n << " pieces";
  EXPECT_EQ(shared, (n - 1) * dims[0] * dims[1]) << n << " pieces";
  EXPECT_EQ(inMore, 0) << n << " pieces";
}
} // namespace

TEST(DICOMReaderPieces, SyntheticSeriesSplitsIntoZSlabs)
{
  const std::string folder = ScratchFolder("pieces");
  const int slices = 12;
  for (int k = 0; k < slices; ++k)
  {
    const std::string error =
      WriteSlice((fs::path(folder) / ("IM" + std::to_string(k))).string(), CTSlice(k));
    ASSERT_TRUE(error.empty()) << error;
  }
  vtkNew<vtkPETCTDICOMReader> reader;
  vtkNew<MessageRecorder> messages;
  messages->Observe(reader);
  reader->SetDirectoryName(folder.c_str());
  vtkSmartPointer<vtkImageData> whole = ReadWhole(reader);
  ASSERT_TRUE(messages->Errors.empty()) << messages->Summary();
  EXPECT_EQ(reader->GetNumberOfDecodedSlices(), slices);
  EXPECT_EQ(FieldDouble(whole, "DecodedSlices"), slices);
  for (int n : { 2, 3 })
  {
    CheckPieces(reader, whole, n);
  }
  // A whole read after pieces is a whole read again.
  reader->UpdatePiece(0, 1, 0);
  EXPECT_EQ(reader->GetNumberOfDecodedSlices(), slices);
  int e[6];
  reader->GetOutput()->GetExtent(e);
  EXPECT_EQ(e[5] - e[4] + 1, slices);
  EXPECT_TRUE(messages->Errors.empty()) << messages->Summary();
  fs::remove_all(folder);
}

TEST(DICOMReaderPieces, ExtentCroppedInXAndYHoldsTheWholeReadsValues)
{
  const std::string folder = ScratchFolder("crop");
  for (int k = 0; k < 5; ++k)
  {
    const std::string error =
      WriteSlice((fs::path(folder) / ("IM" + std::to_string(k))).string(), CTSlice(k));
    ASSERT_TRUE(error.empty()) << error;
  }
  vtkNew<vtkPETCTDICOMReader> reader;
  reader->SetDirectoryName(folder.c_str());
  int extent[6] = { 1, 4, 2, 3, 1, 3 };
  reader->UpdateExtent(extent);
  vtkImageData* image = reader->GetOutput();
  int e[6];
  image->GetExtent(e);
  for (int a = 0; a < 6; ++a)
  {
    EXPECT_EQ(e[a], extent[a]) << "extent[" << a << "]";
  }
  EXPECT_EQ(reader->GetNumberOfDecodedSlices(), 3);
  for (int k = 1; k <= 3; ++k)
  {
    for (int j = 2; j <= 3; ++j)
    {
      for (int i = 1; i <= 4; ++i)
      {
        // Stored 100 k + 10 j + i, intercept -1024: computed here, not read back.
        EXPECT_EQ(*static_cast<float*>(image->GetScalarPointer(i, j, k)),
          static_cast<float>(100 * k + 10 * j + i - 1024))
          << i << " " << j << " " << k;
      }
    }
  }
  fs::remove_all(folder);
}

TEST(DICOMReaderPieces, STS001PETSplitsIntoPiecesOfTheWholeRead)
{
  if (!fs::is_directory(PETFolder))
  {
    GTEST_SKIP() << "the real data is absent (" << PETFolder.string() << "): skipped";
  }
  vtkNew<vtkPETCTDICOMReader> reader;
  vtkNew<MessageRecorder> messages;
  messages->Observe(reader);
  reader->SetDirectoryName(PETFolder.string().c_str());
  vtkSmartPointer<vtkImageData> whole = ReadWhole(reader);
  ASSERT_TRUE(messages->Errors.empty()) << messages->Summary();
  ASSERT_STREQ(whole->GetPointData()->GetScalars()->GetName(), "SUV");
  EXPECT_EQ(reader->GetNumberOfDecodedSlices(), whole->GetDimensions()[2]);
  for (int n : { 2, 3 })
  {
    CheckPieces(reader, whole, n);
  }
  EXPECT_TRUE(messages->Errors.empty()) << messages->Summary();
}

// Many pieces of a small series: the translator then splits x and y too (block mode), and
// pieces cropped in x or y must still hold the whole read's values and decode only their
// own slices.
TEST(DICOMReaderPieces, ManyPiecesSplitInEveryAxisCoverTheSeries)
{
  const std::string folder = ScratchFolder("manypieces");
  for (int k = 0; k < 5; ++k)
  {
    const std::string error =
      WriteSlice((fs::path(folder) / ("IM" + std::to_string(k))).string(), CTSlice(k));
    ASSERT_TRUE(error.empty()) << error;
  }
  vtkNew<vtkPETCTDICOMReader> reader;
  reader->SetDirectoryName(folder.c_str());
  vtkSmartPointer<vtkImageData> whole = ReadWhole(reader);
  int dims[3];
  whole->GetDimensions(dims);
  const int n = 8;
  std::vector<int> covered(static_cast<std::size_t>(whole->GetNumberOfPoints()), 0);
  bool croppedInXOrY = false;
  for (int p = 0; p < n; ++p)
  {
    reader->UpdatePiece(p, n, 0);
    vtkImageData* piece = reader->GetOutput();
    int e[6];
    piece->GetExtent(e);
    if (e[0] > e[1] || e[2] > e[3] || e[4] > e[5])
    {
      EXPECT_EQ(reader->GetNumberOfDecodedSlices(), 0) << "empty piece " << p;
      continue;
    }
    croppedInXOrY = croppedInXOrY || e[1] - e[0] + 1 < dims[0] || e[3] - e[2] + 1 < dims[1];
    EXPECT_EQ(reader->GetNumberOfDecodedSlices(), e[5] - e[4] + 1) << "piece " << p;
    int mismatches = 0;
    for (int k = e[4]; k <= e[5]; ++k)
    {
      for (int j = e[2]; j <= e[3]; ++j)
      {
        for (int i = e[0]; i <= e[1]; ++i)
        {
          mismatches += *static_cast<float*>(piece->GetScalarPointer(i, j, k)) !=
            *static_cast<float*>(whole->GetScalarPointer(i, j, k));
          ++covered[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))];
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "piece " << p;
  }
  EXPECT_TRUE(croppedInXOrY) << "no piece was cropped in x or y: the test tests less";
  EXPECT_EQ(std::count(covered.begin(), covered.end(), 0), 0) << "voxels in no piece";
  fs::remove_all(folder);
}
