// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPETCTPhantomSource.h"

#include "dualvisParallel.h"
#include <vtkDataObject.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkPETCTPhantomSource);

namespace
{
constexpr double Keep = std::numeric_limits<double>::quiet_NaN(); // "leave this modality"

// The body, in world millimetres: x lateral, y anterior (-) to posterior (+), z superior.
constexpr double BodyBounds[6] = { -255.0, 255.0, -128.0, 128.0, -4.0, 920.0 };

enum class Shape
{
  Ellipsoid,
  Cylinder // elliptic cylinder along z, radii x/y, half length in Radius[2]
};

struct Structure
{
  Shape Kind;
  double Center[3];
  double Radius[3];
  double HU;  // Keep: leaves the CT as it is
  double SUV; // Keep: leaves the PET as it is
};

// Painted in order, each blended over what is below it by its coverage.
std::vector<Structure> Anatomy()
{
  std::vector<Structure> s;
  const auto ell = [&](double cx, double cy, double cz, double rx, double ry, double rz, double hu,
                     double suv) {
    s.push_back({ Shape::Ellipsoid, { cx, cy, cz }, { rx, ry, rz }, hu, suv });
  };
  const auto cyl = [&](double cx, double cy, double cz, double rx, double ry, double halfZ,
                     double hu, double suv) {
    s.push_back({ Shape::Cylinder, { cx, cy, cz }, { rx, ry, halfZ }, hu, suv });
  };

  for (double side : { -1.0, 1.0 })
  {
    cyl(side * 95, 0, 170, 80, 80, 170, -100, 0.4); // thigh: subcutaneous fat
    cyl(side * 95, 0, 170, 68, 68, 170, 45, 0.7);   // muscle
    cyl(side * 95, 5, 170, 15, 15, 170, 1400, 0.8); // femur, cortex
    cyl(side * 95, 5, 170, 8, 8, 170, 300, 1.2);    // marrow
    cyl(side * 215, 10, 540, 40, 40, 140, 40, 0.7); // arm
    cyl(side * 215, 10, 540, 10, 10, 140, 1200, 0.8);
  }
  cyl(0, 0, 510, 175, 120, 180, -100, 0.4); // trunk: fat
  cyl(0, 0, 510, 163, 108, 180, 40, 0.9);   // muscle and soft tissue
  cyl(0, 10, 360, 140, 90, 30, 900, 1.0);   // pelvic ring
  cyl(0, 10, 360, 125, 78, 30, 35, 0.9);
  for (double z = 470; z <= 670; z += 25) // ribs: thin rings, tissue inside
  {
    cyl(0, 0, z, 160, 105, 5, 1000, 1.0);
    cyl(0, 0, z, 150, 96, 5, 40, 0.9);
  }
  cyl(0, 15, 720, 55, 50, 42, 40, 1.0); // neck
  for (double side : { -1.0, 1.0 })
  {
    ell(side * 78, 5, 585, 62, 78, 100, -820, 0.45); // lungs
  }
  ell(-15, -25, 540, 52, 48, 55, 45, 7.0); // heart: myocardium
  ell(-15, -25, 540, 34, 30, 37, 40, 1.8); // blood pool
  ell(-65, -5, 450, 95, 80, 65, 60, 2.5);  // liver
  ell(85, 25, 460, 38, 35, 50, 48, 2.0);   // spleen
  cyl(10, 45, 480, 12, 12, 140, 45, 1.7);  // aorta
  for (double side : { -1.0, 1.0 })
  {
    ell(side * 72, 55, 410, 30, 25, 50, 35, 4.5); // kidney: cortex
    ell(side * 72, 55, 410, 12, 10, 20, 10, 9.0); // renal pelvis, urine
  }
  ell(0, -35, 355, 42, 35, 32, 10, 22.0);  // bladder, the hottest organ
  cyl(0, 75, 510, 20, 18, 190, 1100, 1.3); // spine: cortical bone
  cyl(0, 75, 510, 15, 13, 190, 350, 1.5);  // cancellous bone
  for (double z = 335; z <= 695; z += 30)
  {
    cyl(0, 75, z, 20, 18, 3, 80, 0.9); // intervertebral discs
  }
  cyl(0, 35, 720, 12, 12, 42, 800, 1.2); // cervical spine
  ell(0, 5, 815, 78, 95, 100, 40, 1.0);  // scalp
  ell(0, 5, 815, 74, 91, 96, 1300, 1.0); // skull
  ell(0, 5, 815, 67, 84, 89, 35, 6.5);   // brain, FDG-avid grey matter
  ell(0, 5, 825, 10, 25, 15, 5, 1.0);    // ventricles
  // Lesions, several inside uptake ranges of normal organs (heart 7, kidney 4.5, brain 6.5).
  ell(85, -15, 615, 11, 11, 11, 30, 8.0);   // lung nodule
  ell(-85, -30, 440, 16, 16, 16, 45, 6.0);  // liver metastasis
  ell(0, 75, 470, 10, 10, 10, 500, 12.0);   // spine metastasis
  ell(35, 0, 710, 8, 8, 8, 40, 4.5);        // neck lymph node
  ell(-100, -25, 160, 38, 35, 45, 35, 9.0); // thigh sarcoma
  ell(-100, -25, 160, 15, 15, 18, 20, 1.5); // its necrotic core
  return s;
}

// Approximate signed distance (mm), negative inside.
double SignedDistance(const Structure& s, const double p[3])
{
  const double dx = (p[0] - s.Center[0]) / s.Radius[0];
  const double dy = (p[1] - s.Center[1]) / s.Radius[1];
  if (s.Kind == Shape::Ellipsoid)
  {
    const double dz = (p[2] - s.Center[2]) / s.Radius[2];
    const double rmin = std::min({ s.Radius[0], s.Radius[1], s.Radius[2] });
    return (std::sqrt(dx * dx + dy * dy + dz * dz) - 1.0) * rmin;
  }
  const double radial = (std::sqrt(dx * dx + dy * dy) - 1.0) * std::min(s.Radius[0], s.Radius[1]);
  const double axial = std::abs(p[2] - s.Center[2]) - s.Radius[2];
  return std::max(radial, axial);
}

// Cheap rejection before the distance: is p within the structure's box, plus the edge?
bool NearBox(const Structure& s, const double p[3], double margin)
{
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(p[a] - s.Center[a]) > s.Radius[a] + margin)
    {
      return false;
    }
  }
  return true;
}

// Fraction of a voxel covered, with a linear ramp of the given width across the surface.
double Coverage(double signedDistance, double width)
{
  return std::min(std::max(0.5 - signedDistance / width, 0.0), 1.0);
}

// Deterministic noise in [-1, 1] from a voxel index (splitmix64).
double HashNoise(std::uint64_t i, std::uint64_t seed)
{
  std::uint64_t z = i * 0x9E3779B97F4A7C15ull + seed;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

void GridOrigin(const int dims[3], const double spacing[3], double origin[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const double centre = 0.5 * (BodyBounds[2 * a] + BodyBounds[2 * a + 1]);
    origin[a] = centre - 0.5 * (dims[a] - 1) * spacing[a];
  }
}

struct GridSpec
{
  int Dimensions[3];
  double Spacing[3];
};

// Paints one modality (0 CT, 1 PET) on the points of @a extent (a sub-extent of the grid:
// a piece) into @a out, which holds that extent's points.
void Paint(const std::vector<Structure>& anatomy, int modality, const GridSpec& grid,
  const int extent[6], double edgeWidth, bool noise, float* out)
{
  double origin[3];
  GridOrigin(grid.Dimensions, grid.Spacing, origin);
  const vtkIdType nx = grid.Dimensions[0];
  const vtkIdType ny = grid.Dimensions[1];
  const vtkIdType pieceX = extent[1] - extent[0] + 1;
  const vtkIdType pieceY = extent[3] - extent[2] + 1;
  const double background = modality == 0 ? -1000.0 : 0.0;

  dualvis::ParallelFor(extent[4], extent[5] + 1,
    [&](vtkIdType k0, vtkIdType k1)
    {
      for (vtkIdType k = k0; k < k1; ++k)
      {
        for (vtkIdType j = extent[2]; j <= extent[3]; ++j)
        {
          for (vtkIdType i = extent[0]; i <= extent[1]; ++i)
          {
            const double p[3] = { origin[0] + i * grid.Spacing[0], origin[1] + j * grid.Spacing[1],
              origin[2] + k * grid.Spacing[2] };
            double value = background;
            for (const Structure& s : anatomy)
            {
              const double target = modality == 0 ? s.HU : s.SUV;
              if (std::isnan(target) || !NearBox(s, p, edgeWidth))
              {
                continue;
              }
              const double w = Coverage(SignedDistance(s, p), edgeWidth);
              value += w * (target - value);
            }
            const vtkIdType id = i + nx * (j + ny * k); // the noise follows the whole grid
            if (noise)
            {
              const double n =
                0.5 * (HashNoise(id, 1 + modality) + HashNoise(id, 17 + modality)); // triangular
              value += modality == 0 ? (value > -900.0 ? 15.0 * n : 5.0 * n) : 0.1 * value * n;
            }
            const vtkIdType at =
              (i - extent[0]) + pieceX * ((j - extent[2]) + pieceY * (k - extent[4]));
            out[at] = static_cast<float>(modality == 1 ? std::max(value, 0.0) : value);
          }
        }
      }
    });
}
} // namespace

vtkPETCTPhantomSource::vtkPETCTPhantomSource()
  : CTDimensions{ 128, 80, 232 }
  , CTSpacing{ 4.0, 4.0, 4.0 }
  , PETDimensions{ 64, 40, 116 }
  , PETSpacing{ 8.0, 8.0, 8.0 }
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

void vtkPETCTPhantomSource::GetBodyBounds(double bounds[6])
{
  std::copy(BodyBounds, BodyBounds + 6, bounds);
}

void vtkPETCTPhantomSource::FitSpacingToBody()
{
  for (int a = 0; a < 3; ++a)
  {
    const double length = BodyBounds[2 * a + 1] - BodyBounds[2 * a];
    this->CTSpacing[a] = length / std::max(this->CTDimensions[a] - 1, 1);
    this->PETSpacing[a] = length / std::max(this->PETDimensions[a] - 1, 1);
  }
  this->Modified();
}

int vtkPETCTPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const GridSpec grids[2] = {
    { { this->CTDimensions[0], this->CTDimensions[1], this->CTDimensions[2] },
      { this->CTSpacing[0], this->CTSpacing[1], this->CTSpacing[2] } },
    { { this->PETDimensions[0], this->PETDimensions[1], this->PETDimensions[2] },
      { this->PETSpacing[0], this->PETSpacing[1], this->PETSpacing[2] } }
  };
  for (int port = 0; port < 2; ++port)
  {
    const GridSpec& g = grids[port];
    for (int a = 0; a < 3; ++a)
    {
      if (g.Dimensions[a] < 1 || !(g.Spacing[a] > 0.0))
      {
        vtkErrorMacro(<< (port == 0 ? "CT" : "PET")
                      << " grid needs dimensions >= 1 and spacing > 0 on every axis");
        return 0;
      }
    }
    double origin[3];
    GridOrigin(g.Dimensions, g.Spacing, origin);
    int extent[6] = { 0, g.Dimensions[0] - 1, 0, g.Dimensions[1] - 1, 0, g.Dimensions[2] - 1 };
    vtkInformation* info = outputVector->GetInformationObject(port);
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkDataObject::SPACING(), g.Spacing[0], g.Spacing[1], g.Spacing[2]);
    info->Set(vtkDataObject::ORIGIN(), origin, 3);
    vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
    // Piece requests (MPI ranks) are answered with sub-extents: each rank paints only its own.
    info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  }
  return 1;
}

int vtkPETCTPhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const std::vector<Structure> anatomy = Anatomy();
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    vtkImageData* image = vtkImageData::GetData(info);
    const bool ct = port == 0;
    GridSpec grid;
    std::copy_n(ct ? this->CTDimensions : this->PETDimensions, 3, grid.Dimensions);
    std::copy_n(ct ? this->CTSpacing : this->PETSpacing, 3, grid.Spacing);
    double origin[3];
    GridOrigin(grid.Dimensions, grid.Spacing, origin);

    // The requested extent (the whole grid, or a piece's sub-extent), within the grid.
    int extent[6] = { 0, grid.Dimensions[0] - 1, 0, grid.Dimensions[1] - 1, 0,
      grid.Dimensions[2] - 1 };
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
    {
      int requested[6];
      info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
      for (int a = 0; a < 3; ++a)
      {
        extent[2 * a] = std::max(extent[2 * a], requested[2 * a]);
        extent[2 * a + 1] = std::min(extent[2 * a + 1], requested[2 * a + 1]);
      }
    }
    image->SetExtent(extent);
    image->SetSpacing(grid.Spacing);
    image->SetOrigin(origin);
    image->AllocateScalars(VTK_FLOAT, 1);
    vtkFloatArray* scalars = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    scalars->SetName(ct ? "HU" : "SUV");

    const double finest = std::min({ grid.Spacing[0], grid.Spacing[1], grid.Spacing[2] });
    const double edge = ct ? 0.5 * finest : std::max(finest, 6.0);
    Paint(anatomy, port, grid, extent, edge, this->Noise, scalars->GetPointer(0));
    this->UpdateProgress(0.5 * (port + 1));
  }
  return 1;
}

void vtkPETCTPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CTDimensions: " << this->CTDimensions[0] << " " << this->CTDimensions[1] << " "
     << this->CTDimensions[2] << "\n";
  os << indent << "CTSpacing: " << this->CTSpacing[0] << " " << this->CTSpacing[1] << " "
     << this->CTSpacing[2] << "\n";
  os << indent << "PETDimensions: " << this->PETDimensions[0] << " " << this->PETDimensions[1]
     << " " << this->PETDimensions[2] << "\n";
  os << indent << "PETSpacing: " << this->PETSpacing[0] << " " << this->PETSpacing[1] << " "
     << this->PETSpacing[2] << "\n";
  os << indent << "Noise: " << (this->Noise ? "On" : "Off") << "\n";
}
