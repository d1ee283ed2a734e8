// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// A synthetic PET (SUV) for a real CT that has none (../shared/data/CT_abdomen): smooth hot
// spots on a low background, sampled on the PET's own coarser grid over the CT's world box,
// that grid shifted by a fraction of a PET voxel so that no PET point sits on a CT point.
// Header-only: the Rendering tests and BenchmarkEmptySpaceSkipping both use it.
#ifndef dualvisSyntheticPET_h
#define dualvisSyntheticPET_h

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>

namespace dualvis
{
namespace test
{

/// A float "SUV" image on an axis-aligned grid of @a spacing mm covering @a ct's world bounds
/// (direction matrix included), its origin moved by @a shift (in PET voxels, each in [0, 1))
/// below the CT's lowest corner. Inside a body cylinder (85 % of the box in x and y, soft
/// edge) the background is SUV 0.9 (transparent under vtkPETCTTransferFunctionPresets, which
/// start at SUV 2); on it sit Gaussian hot spots placed at fractions of the box: a liver
/// (SUV 2.4 above background), two kidneys (6), a bladder (12), an aortic blood pool (2) and a
/// small lesion (9).
inline vtkSmartPointer<vtkImageData> MakeSyntheticPET(
  vtkImageData* ct, double spacing = 4.0, const double shift[3] = nullptr)
{
  const double defaultShift[3] = { 0.37, 0.61, 0.23 };
  if (!shift)
  {
    shift = defaultShift;
  }
  double b[6];
  ct->GetBounds(b);
  double origin[3], size[3];
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = b[2 * a] - shift[a] * spacing;
    size[a] = b[2 * a + 1] - b[2 * a];
    dims[a] = static_cast<int>(std::ceil((b[2 * a + 1] - origin[a]) / spacing)) + 1;
  }
  auto pet = vtkSmartPointer<vtkImageData>::New();
  pet->SetDimensions(dims);
  pet->SetSpacing(spacing, spacing, spacing);
  pet->SetOrigin(origin);
  vtkNew<vtkFloatArray> suv;
  suv->SetName("SUV");
  suv->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);

  struct Spot
  {
    double F[3];  // centre, as fractions of the CT's box
    double Sigma; // mm
    double Peak;  // SUV above the background
  };
  const Spot spots[] = {
    { { 0.32, 0.45, 0.78 }, 38.0, 2.4 },  // liver
    { { 0.33, 0.66, 0.62 }, 14.0, 6.0 },  // kidney
    { { 0.67, 0.66, 0.60 }, 14.0, 6.0 },  // kidney
    { { 0.50, 0.40, 0.12 }, 20.0, 12.0 }, // bladder
    { { 0.52, 0.58, 0.55 }, 9.0, 2.0 },   // aorta (blood pool)
    { { 0.62, 0.38, 0.42 }, 7.0, 9.0 },   // lesion
  };
  const double cx = b[0] + 0.5 * size[0], cy = b[2] + 0.5 * size[1];
  const double rx = 0.425 * size[0], ry = 0.425 * size[1];
  float* out = suv->GetPointer(0);
  for (int k = 0; k < dims[2]; ++k)
  {
    const double z = origin[2] + k * spacing;
    for (int j = 0; j < dims[1]; ++j)
    {
      const double y = origin[1] + j * spacing;
      for (int i = 0; i < dims[0]; ++i)
      {
        const double x = origin[0] + i * spacing;
        // Signed distance (mm, roughly) outside the body's elliptic cylinder, soft over 4 mm.
        const double e =
          std::sqrt(((x - cx) * (x - cx)) / (rx * rx) + ((y - cy) * (y - cy)) / (ry * ry));
        const double outside = (e - 1.0) * std::min(rx, ry);
        const double body = 1.0 / (1.0 + std::exp(outside / 4.0));
        double value = 0.9 * body;
        for (const Spot& s : spots)
        {
          const double dx = x - (b[0] + s.F[0] * size[0]);
          const double dy = y - (b[2] + s.F[1] * size[1]);
          const double dz = z - (b[4] + s.F[2] * size[2]);
          value += s.Peak * std::exp(-(dx * dx + dy * dy + dz * dz) / (2.0 * s.Sigma * s.Sigma));
        }
        *out++ = static_cast<float>(value);
      }
    }
  }
  pet->GetPointData()->SetScalars(suv);
  return pet;
}

} // namespace test
} // namespace dualvis

#endif
