// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCTBedRemoval.h"

#include "dualvis/ImageGrid.h"
#include "dualvis/TrilinearSampler.h"
#include "dualvisImageGrid.h"
#include "dualvisParallel.h"
#include "dualvisPipeline.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

vtkStandardNewMacro(vtkCTBedRemoval);

namespace
{
// Otsu's threshold is looked for between air and soft tissue, and kept in this range.
constexpr double OtsuLow = -1024.0, OtsuHigh = 400.0;
constexpr double OtsuMin = -800.0, OtsuMax = -250.0;
constexpr int OtsuBins = 512;

template <typename T>
void CopyFirstComponent(const T* in, vtkIdType count, int components, std::vector<float>& out)
{
  out.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[static_cast<std::size_t>(i)] = static_cast<float>(in[i * components]);
  }
}

bool ToFloat(vtkDataArray* array, std::vector<float>& out)
{
  const vtkIdType n = array->GetNumberOfTuples();
  const int c = array->GetNumberOfComponents();
  switch (array->GetDataType())
  {
    vtkTemplateMacro(
      CopyFirstComponent(static_cast<const VTK_TT*>(array->GetVoidPointer(0)), n, c, out));
    default:
      return false;
  }
  return true;
}

double OtsuThreshold(const std::vector<float>& hu)
{
  std::vector<double> histogram(OtsuBins, 0.0);
  const double width = (OtsuHigh - OtsuLow) / OtsuBins;
  for (float v : hu)
  {
    if (std::isfinite(v))
    {
      const double c = std::min(std::max(static_cast<double>(v), OtsuLow), OtsuHigh - 1e-6);
      histogram[static_cast<std::size_t>((c - OtsuLow) / width)] += 1.0;
    }
  }
  double total = 0.0, sum = 0.0;
  for (int b = 0; b < OtsuBins; ++b)
  {
    total += histogram[b];
    sum += b * histogram[b];
  }
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  int bestBin = -1;
  for (int b = 0; b < OtsuBins - 1; ++b)
  {
    w0 += histogram[b];
    sum0 += b * histogram[b];
    const double w1 = total - w0;
    if (w0 <= 0.0 || w1 <= 0.0)
    {
      continue;
    }
    const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best)
    {
      best = between;
      bestBin = b;
    }
  }
  const double threshold = bestBin < 0 ? -500.0 : OtsuLow + (bestBin + 1) * width;
  return std::min(std::max(threshold, OtsuMin), OtsuMax);
}

// Binary erosion (all) or dilation (any) along one axis with a window of +-h voxels,
// clamped to the image.
void BoxPass(std::vector<uint8_t>& mask, const int dims[3], int axis, int h, bool erode)
{
  if (h <= 0 || dims[axis] <= 1)
  {
    return;
  }
  const vtkIdType nx = dims[0], ny = dims[1], nz = dims[2];
  const vtkIdType n = dims[axis];
  const vtkIdType stride = axis == 0 ? 1 : (axis == 1 ? nx : nx * ny);
  const vtkIdType lines = nx * ny * nz / n;
  const std::vector<uint8_t> in = mask;
  dualvis::ParallelFor(0, lines,
    [&](vtkIdType l0, vtkIdType l1)
    {
      std::vector<vtkIdType> prefix(static_cast<std::size_t>(n + 1));
      for (vtkIdType l = l0; l < l1; ++l)
      {
        vtkIdType base;
        if (axis == 0)
        {
          base = l * nx;
        }
        else if (axis == 1)
        {
          base = (l % nx) + nx * ny * (l / nx);
        }
        else
        {
          base = l;
        }
        prefix[0] = 0;
        for (vtkIdType i = 0; i < n; ++i)
        {
          prefix[i + 1] = prefix[i] + (in[base + i * stride] ? 1 : 0);
        }
        for (vtkIdType i = 0; i < n; ++i)
        {
          const vtkIdType a = std::max<vtkIdType>(0, i - h);
          const vtkIdType b = std::min<vtkIdType>(n - 1, i + h);
          const vtkIdType ones = prefix[b + 1] - prefix[a];
          mask[base + i * stride] = erode ? (ones == b - a + 1) : (ones > 0);
        }
      }
    });
}

// The largest 6-connected component of @a mask (1 = candidate), as a 0/1 mask.
std::vector<uint8_t> LargestComponent(const std::vector<uint8_t>& mask, const int dims[3])
{
  const vtkIdType nx = dims[0], ny = dims[1], nz = dims[2], nxy = nx * ny;
  const vtkIdType n = nxy * nz;
  std::vector<uint8_t> state(mask); // 1 unvisited candidate, 2 visited
  std::deque<vtkIdType> queue;
  const auto flood = [&](vtkIdType seed, uint8_t from, uint8_t to) -> vtkIdType
  {
    vtkIdType size = 0;
    state[seed] = to;
    queue.push_back(seed);
    while (!queue.empty())
    {
      const vtkIdType id = queue.front();
      queue.pop_front();
      ++size;
      const vtkIdType i = id % nx, j = (id / nx) % ny, k = id / nxy;
      const std::array<std::pair<bool, vtkIdType>, 6> next = { { { i > 0, id - 1 },
        { i + 1 < nx, id + 1 }, { j > 0, id - nx }, { j + 1 < ny, id + nx }, { k > 0, id - nxy },
        { k + 1 < nz, id + nxy } } };
      for (const auto& nb : next)
      {
        if (nb.first && state[nb.second] == from)
        {
          state[nb.second] = to;
          queue.push_back(nb.second);
        }
      }
    }
    return size;
  };
  vtkIdType bestSeed = -1, bestSize = 0;
  for (vtkIdType id = 0; id < n; ++id)
  {
    if (state[id] == 1)
    {
      const vtkIdType size = flood(id, 1, 2);
      if (size > bestSize)
      {
        bestSize = size;
        bestSeed = id;
      }
    }
  }
  std::vector<uint8_t> body(static_cast<std::size_t>(n), 0);
  if (bestSeed >= 0)
  {
    flood(bestSeed, 2, 3);
    for (vtkIdType id = 0; id < n; ++id)
    {
      body[id] = state[id] == 3;
    }
  }
  return body;
}

// Fills, in every k plane, what the body encloses (not reachable from the plane's border).
void FillHolesPerSlice(std::vector<uint8_t>& body, const int dims[3])
{
  const vtkIdType nx = dims[0], ny = dims[1], nxy = nx * ny;
  dualvis::ParallelFor(0, dims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      std::vector<uint8_t> outside(static_cast<std::size_t>(nxy));
      std::vector<vtkIdType> stack;
      for (vtkIdType k = k0; k < k1; ++k)
      {
        uint8_t* plane = body.data() + k * nxy;
        std::fill(outside.begin(), outside.end(), 0);
        const auto push = [&](vtkIdType id)
        {
          if (!plane[id] && !outside[id])
          {
            outside[id] = 1;
            stack.push_back(id);
          }
        };
        for (vtkIdType i = 0; i < nx; ++i)
        {
          push(i);
          push(i + nx * (ny - 1));
        }
        for (vtkIdType j = 0; j < ny; ++j)
        {
          push(nx * j);
          push(nx - 1 + nx * j);
        }
        while (!stack.empty())
        {
          const vtkIdType id = stack.back();
          stack.pop_back();
          const vtkIdType i = id % nx, j = id / nx;
          if (i > 0)
          {
            push(id - 1);
          }
          if (i + 1 < nx)
          {
            push(id + 1);
          }
          if (j > 0)
          {
            push(id - nx);
          }
          if (j + 1 < ny)
          {
            push(id + nx);
          }
        }
        for (vtkIdType id = 0; id < nxy; ++id)
        {
          plane[id] = plane[id] || !outside[id];
        }
      }
    });
}

void AddCounts(
  vtkFieldData* fd, double threshold, vtkIdType body, vtkIdType removed, vtkIdType templ)
{
  vtkNew<vtkDoubleArray> t;
  t->SetName("BodyThresholdHU");
  t->InsertNextValue(threshold);
  fd->AddArray(t);
  const std::pair<const char*, vtkIdType> counts[3] = { { "BodyVoxelCount", body },
    { "RemovedVoxelCount", removed }, { "TemplateVoxelCount", templ } };
  for (const auto& c : counts)
  {
    vtkNew<vtkIdTypeArray> a;
    a->SetName(c.first);
    a->InsertNextValue(c.second);
    fd->AddArray(a);
  }
}
} // namespace

vtkCTBedRemoval::vtkCTBedRemoval()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

int vtkCTBedRemoval::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkCTBedRemoval::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* ct = inputVector[0]->GetInformationObject(0);
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* out = outputVector->GetInformationObject(port);
    dualvis::CopyGridInformation(ct, out);
    vtkDataObject::SetPointDataActiveScalarInfo(out, port == 0 ? VTK_FLOAT : VTK_UNSIGNED_CHAR, 1);
  }
  return 1;
}

int vtkCTBedRemoval::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  dualvis::RequestWholeExtents(inputVector, 2);
  return 1;
}

int vtkCTBedRemoval::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* ct = vtkImageData::GetData(inputVector[0]);
  vtkImageData* bed = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[1])
    : nullptr;
  vtkImageData* cleaned = vtkImageData::GetData(outputVector, 0);
  vtkImageData* maskImage = vtkImageData::GetData(outputVector, 1);
  this->BodyVoxelCount = this->RemovedVoxelCount = this->TemplateVoxelCount = 0;

  vtkDataArray* scalars = ct ? ct->GetPointData()->GetScalars() : nullptr;
  if (!scalars || ct->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "the CT input (port 0) has no point scalars");
    return 0;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkWarningMacro(<< "the CT has " << scalars->GetNumberOfComponents()
                    << " components; the first is used");
  }
  std::vector<float> hu;
  if (!ToFloat(scalars, hu))
  {
    vtkErrorMacro(<< "CT scalars of type " << scalars->GetDataTypeAsString()
                  << " are not supported");
    return 0;
  }
  int dims[3];
  ct->GetDimensions(dims);
  const vtkIdType n = static_cast<vtkIdType>(hu.size());

  // 1. Threshold.
  this->ThresholdUsed = this->ThresholdMode == OTSU ? OtsuThreshold(hu) : this->BodyThreshold;
  const float threshold = static_cast<float>(this->ThresholdUsed);
  std::vector<uint8_t> candidates(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    candidates[i] = hu[i] > threshold;
  }
  this->UpdateProgress(0.1);

  // 2. Template subtraction.
  if (bed && bed->GetNumberOfPoints() > 0)
  {
    vtkDataArray* bedScalars = bed->GetPointData()->GetScalars();
    std::vector<float> table;
    dualvis::ImageGrid ctGrid, bedGrid;
    if (!bedScalars || !ToFloat(bedScalars, table) || !dualvis::MakeImageGrid(bed, bedGrid) ||
      !dualvis::MakeImageGrid(ct, ctGrid))
    {
      vtkErrorMacro(<< "the bed template (port 1) has no usable scalars or geometry");
      return 0;
    }
    const dualvis::IndexMap map = dualvis::IndexMap::Between(ctGrid, bedGrid);
    // Within half a voxel of the template's outermost samples: the edge value; further out,
    // air (-1000 HU).
    const dualvis::TrilinearSampler<float> bedSampler(table.data(), bedGrid);
    const vtkIdType nx = dims[0], ny = dims[1];
    std::vector<vtkIdType> removedPerSlice(static_cast<std::size_t>(dims[2]), 0);
    dualvis::ParallelFor(0, dims[2],
      [&](vtkIdType k0, vtkIdType k1)
      {
        double q[3];
        for (vtkIdType k = k0; k < k1; ++k)
        {
          for (vtkIdType j = 0; j < ny; ++j)
          {
            for (vtkIdType i = 0; i < nx; ++i)
            {
              const vtkIdType id = i + nx * (j + ny * k);
              if (!candidates[id])
              {
                continue;
              }
              map.Apply(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k), q);
              double hu;
              if ((bedSampler.SampleAtIndex(q, hu, 0.5) ? hu : -1000.0) > threshold)
              {
                candidates[id] = 0;
                ++removedPerSlice[k];
              }
            }
          }
        }
      });
    for (vtkIdType c : removedPerSlice)
    {
      this->TemplateVoxelCount += c;
    }
  }
  this->UpdateProgress(0.3);

  // 3. and 4. Optional opening around the largest component.
  int half[3] = { 0, 0, 0 };
  const double* spacing = ct->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    half[a] = this->OpeningRadius > 0.0
      ? static_cast<int>(std::lround(this->OpeningRadius / std::abs(spacing[a])))
      : 0;
  }
  const bool opening = half[0] > 0 || half[1] > 0 || half[2] > 0;
  std::vector<uint8_t> body;
  if (opening)
  {
    std::vector<uint8_t> eroded = candidates;
    for (int a = 0; a < 3; ++a)
    {
      BoxPass(eroded, dims, a, half[a], true);
    }
    body = LargestComponent(eroded, dims);
    for (int a = 0; a < 3; ++a)
    {
      BoxPass(body, dims, a, half[a], false);
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      body[i] = body[i] && candidates[i];
    }
    // The dilation may have reached pieces of other candidates: keep the connected body.
    body = LargestComponent(body, dims);
  }
  else
  {
    body = LargestComponent(candidates, dims);
  }
  this->UpdateProgress(0.7);

  // 5. Holes.
  if (this->FillHoles)
  {
    FillHolesPerSlice(body, dims);
  }
  this->UpdateProgress(0.9);

  for (vtkIdType i = 0; i < n; ++i)
  {
    this->BodyVoxelCount += body[i];
    this->RemovedVoxelCount += candidates[i] && !body[i];
  }
  if (this->BodyVoxelCount == 0)
  {
    vtkWarningMacro(<< "no voxel above the body threshold " << this->ThresholdUsed
                    << " HU: the body mask is empty");
  }

  for (vtkImageData* out : { cleaned, maskImage })
  {
    out->SetExtent(ct->GetExtent());
    out->SetOrigin(ct->GetOrigin());
    out->SetSpacing(ct->GetSpacing());
    out->SetDirectionMatrix(ct->GetDirectionMatrix());
    out->GetFieldData()->ShallowCopy(ct->GetFieldData());
    AddCounts(out->GetFieldData(), this->ThresholdUsed, this->BodyVoxelCount,
      this->RemovedVoxelCount, this->TemplateVoxelCount);
  }
  cleaned->AllocateScalars(VTK_FLOAT, 1);
  maskImage->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkFloatArray* cleanedScalars =
    vtkFloatArray::SafeDownCast(cleaned->GetPointData()->GetScalars());
  cleanedScalars->SetName(scalars->GetName() ? scalars->GetName() : "HU");
  vtkUnsignedCharArray* maskScalars =
    vtkUnsignedCharArray::SafeDownCast(maskImage->GetPointData()->GetScalars());
  maskScalars->SetName("BodyMask");
  float* c = cleanedScalars->GetPointer(0);
  unsigned char* m = maskScalars->GetPointer(0);
  const float background = static_cast<float>(this->BackgroundValue);
  for (vtkIdType i = 0; i < n; ++i)
  {
    c[i] = body[i] ? hu[i] : background;
    m[i] = body[i];
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCTBedRemoval::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ThresholdMode: " << (this->ThresholdMode == OTSU ? "Otsu" : "Fixed") << "\n";
  os << indent << "BodyThreshold: " << this->BodyThreshold << "\n";
  os << indent << "OpeningRadius: " << this->OpeningRadius << "\n";
  os << indent << "FillHoles: " << (this->FillHoles ? "On" : "Off") << "\n";
  os << indent << "BackgroundValue: " << this->BackgroundValue << "\n";
  os << indent << "ThresholdUsed: " << this->ThresholdUsed << "\n";
  os << indent << "BodyVoxelCount: " << this->BodyVoxelCount << "\n";
  os << indent << "RemovedVoxelCount: " << this->RemovedVoxelCount << "\n";
  os << indent << "TemplateVoxelCount: " << this->TemplateVoxelCount << "\n";
}
