// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDualVisibilityHistogramFilter.h"

#include "dualvis/VisibilityMath.h"
#include "dualvisHistogramTable.h"
#include "dualvisTransferFunctionCheck.h"
#include "dualvisParallel.h"
#include "dualvisPipeline.h"

#include <vtkArrayDispatch.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArrayRange.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkDualVisibilityHistogramFilter);
vtkCxxSetObjectMacro(vtkDualVisibilityHistogramFilter, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkDualVisibilityHistogramFilter, ROIMatrix, vtkMatrix4x4);
vtkCxxSetObjectMacro(vtkDualVisibilityHistogramFilter, ClippingPlanes, vtkPlaneCollection);

namespace
{
constexpr int TransferTableSize = 4096;

using Vec3 = std::array<double, 3>;

// The scalars of one volume as float, with their finite range and NaN count.
struct VolumeScalars
{
  std::vector<float> Copy; // empty when Values points into a float input
  const float* Values = nullptr;
  double Range[2] = { 0.0, 0.0 };
  vtkIdType NaNCount = 0;
};

struct ToFloatWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, std::vector<float>& out)
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    out.resize(values.size());
    std::copy(values.begin(), values.end(), out.begin());
  }
};

bool ReadScalars(vtkDataArray* array, VolumeScalars& out)
{
  if (auto* floats = vtkFloatArray::SafeDownCast(array))
  {
    out.Values = floats->GetPointer(0);
  }
  else
  {
    ToFloatWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(array, worker, out.Copy))
    {
      worker(array, out.Copy);
    }
    out.Values = out.Copy.data();
  }
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const vtkIdType n = array->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = out.Values[i];
    if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    else
    {
      ++out.NaNCount; // NaN or infinite: not a usable sample
    }
  }
  out.Range[0] = lo;
  out.Range[1] = hi;
  return lo <= hi;
}

// Transfer function tables over the data range, linearly interpolated, opacity already
// corrected for the step length (as VTK's GPU opacity table is).
struct TransferTables
{
  double Low = 0.0;
  double Scale = 0.0; // entries per data unit
  std::vector<float> Opacity;
  std::vector<float> Color; // rgb triples

  void Build(vtkVolumeProperty* property, const double range[2], double sampleDistance)
  {
    const double low = range[0];
    const double high = range[1] > range[0] ? range[1] : range[0] + 1.0;
    this->Low = low;
    this->Scale = (TransferTableSize - 1) / (high - low);
    std::vector<double> opacity(TransferTableSize);
    property->GetScalarOpacity(0)->GetTable(low, high, TransferTableSize, opacity.data());
    const double unit = property->GetScalarOpacityUnitDistance(0);
    this->Opacity.resize(TransferTableSize);
    for (int i = 0; i < TransferTableSize; ++i)
    {
      this->Opacity[i] =
        static_cast<float>(dualvis::CorrectOpacity(opacity[i], sampleDistance, unit));
    }
    this->Color.assign(3 * TransferTableSize, 1.0f);
    if (property->GetColorChannels(0) == 3)
    {
      std::vector<double> rgb(3 * TransferTableSize);
      property->GetRGBTransferFunction(0)->GetTable(low, high, TransferTableSize, rgb.data());
      std::copy(rgb.begin(), rgb.end(), this->Color.begin());
    }
    else
    {
      std::vector<double> gray(TransferTableSize);
      property->GetGrayTransferFunction(0)->GetTable(low, high, TransferTableSize, gray.data());
      for (int i = 0; i < TransferTableSize; ++i)
      {
        std::fill_n(this->Color.begin() + 3 * i, 3, static_cast<float>(gray[i]));
      }
    }
  }

  // Interpolated position in the tables.
  void Locate(double scalar, int& i, double& f) const
  {
    const double x = std::min(std::max((scalar - this->Low) * this->Scale, 0.0),
      static_cast<double>(TransferTableSize - 1));
    i = std::min(static_cast<int>(x), TransferTableSize - 2);
    f = x - i;
  }
  double OpacityAt(int i, double f) const
  {
    return this->Opacity[i] + f * (this->Opacity[i + 1] - this->Opacity[i]);
  }
  void ColorAt(int i, double f, double rgb[3]) const
  {
    for (int c = 0; c < 3; ++c)
    {
      const float a = this->Color[3 * i + c];
      rgb[c] = a + f * (this->Color[3 * (i + 1) + c] - a);
    }
  }
};

// One volume ready for sampling in world coordinates.
struct VolumeSampler
{
  int Dims[3];
  const float* Values;
  double WorldToIndex[3][4];
  TransferTables Tables;
  dualvis::HistogramBinning Binning;

  void ToIndex(const Vec3& p, Vec3& idx) const
  {
    for (int r = 0; r < 3; ++r)
    {
      idx[r] = this->WorldToIndex[r][0] * p[0] + this->WorldToIndex[r][1] * p[1] +
        this->WorldToIndex[r][2] * p[2] + this->WorldToIndex[r][3];
    }
  }
  void DirectionToIndex(const Vec3& d, Vec3& idx) const
  {
    for (int r = 0; r < 3; ++r)
    {
      idx[r] = this->WorldToIndex[r][0] * d[0] + this->WorldToIndex[r][1] * d[1] +
        this->WorldToIndex[r][2] * d[2];
    }
  }

  // Trilinear interpolation at a continuous index; false outside the point bounds or where
  // a voxel it touches is not finite.
  bool Sample(const Vec3& idx, double& value) const
  {
    vtkIdType i0[3];
    double f[3];
    vtkIdType step[3] = { 1, this->Dims[0], static_cast<vtkIdType>(this->Dims[0]) * this->Dims[1] };
    vtkIdType offset = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double x = idx[a];
      const int last = this->Dims[a] - 1;
      if (!(x >= -1e-9 && x <= last + 1e-9))
      {
        return false;
      }
      if (last == 0)
      {
        i0[a] = 0;
        f[a] = 0.0;
        step[a] = 0;
        continue;
      }
      i0[a] = std::min(static_cast<vtkIdType>(std::max(x, 0.0)), static_cast<vtkIdType>(last - 1));
      f[a] = std::min(std::max(x - i0[a], 0.0), 1.0);
      offset += i0[a] * (a == 0 ? 1 : step[a]);
    }
    const float* v = this->Values + offset;
    const vtkIdType sx = step[0], sy = step[1], sz = step[2];
    const double c00 = v[0] + f[0] * (v[sx] - v[0]);
    const double c10 = v[sy] + f[0] * (v[sy + sx] - v[sy]);
    const double c01 = v[sz] + f[0] * (v[sz + sx] - v[sz]);
    const double c11 = v[sz + sy] + f[0] * (v[sz + sy + sx] - v[sz + sy]);
    const double c0 = c00 + f[1] * (c10 - c00);
    const double c1 = c01 + f[1] * (c11 - c01);
    value = c0 + f[2] * (c1 - c0);
    return std::isfinite(value); // a sample touching NaN or +-inf is not usable
  }

  // Parameter interval where the ray o + t d lies inside the point bounds (slab test).
  bool RayInterval(const Vec3& o, const Vec3& d, double& t0, double& t1) const
  {
    Vec3 io, id;
    this->ToIndex(o, io);
    this->DirectionToIndex(d, id);
    t0 = -std::numeric_limits<double>::infinity();
    t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      const double lo = 0.0, hi = this->Dims[a] - 1;
      if (std::abs(id[a]) < 1e-12)
      {
        if (io[a] < lo - 1e-9 || io[a] > hi + 1e-9)
        {
          return false;
        }
        continue;
      }
      double ta = (lo - io[a]) / id[a];
      double tb = (hi - io[a]) / id[a];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1;
  }
};

struct PlaneSpec
{
  Vec3 Origin;
  Vec3 Normal;
};

struct RayCastSettings
{
  std::vector<VolumeSampler> Volumes;
  std::vector<PlaneSpec> Planes;
  double NDCToWorld[16];
  int Width, Height;
  double SampleDistance;
  bool EarlyTermination;
  bool ROIEnabled;
  bool ROIEmpty;
  double ROIBounds[6];
  double WorldToBox[16];
};

// Results of a block of rows, merged into the totals in any order: integer sums commute.
struct PartialResult
{
  std::vector<dualvis::VisibilityHistogram> Histograms;
  std::uint64_t AlphaFixedPoint = 0;
};

Vec3 Unproject(const double m[16], double x, double y, double z)
{
  double in[4] = { x, y, z, 1.0 }, out[4];
  vtkMatrix4x4::MultiplyPoint(m, in, out);
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}

bool InsideBox(const double worldToBox[16], const double bounds[6], const Vec3& p)
{
  double in[4] = { p[0], p[1], p[2], 1.0 }, q[4];
  vtkMatrix4x4::MultiplyPoint(worldToBox, in, q);
  return q[0] >= bounds[0] && q[0] <= bounds[1] && q[1] >= bounds[2] && q[1] <= bounds[3] &&
    q[2] >= bounds[4] && q[2] <= bounds[5];
}

// Casts the rays of pixel rows [row0, row1): DESIGN.md section 1, sample by sample.
void CastRows(
  const RayCastSettings& s, vtkIdType row0, vtkIdType row1, float* rgba, PartialResult& result)
{
  const std::size_t nv = s.Volumes.size();
  std::vector<Vec3> idx(nv), didx(nv);
  for (vtkIdType row = row0; row < row1; ++row)
  {
    for (int col = 0; col < s.Width; ++col)
    {
      const double x = 2.0 * (col + 0.5) / s.Width - 1.0;
      const double y = 2.0 * (row + 0.5) / s.Height - 1.0;
      const Vec3 nearPoint = Unproject(s.NDCToWorld, x, y, -1.0);
      const Vec3 farPoint = Unproject(s.NDCToWorld, x, y, 1.0);
      Vec3 d = { farPoint[0] - nearPoint[0], farPoint[1] - nearPoint[1],
        farPoint[2] - nearPoint[2] };
      const double length = vtkMath::Norm(d.data());
      for (double& c : d)
      {
        c /= length;
      }

      // The ray enters the union of the volumes' boxes and leaves it, within the depth range.
      double tEnter = std::numeric_limits<double>::infinity();
      double tExit = -tEnter;
      for (const VolumeSampler& v : s.Volumes)
      {
        double t0, t1;
        if (v.RayInterval(nearPoint, d, t0, t1))
        {
          tEnter = std::min(tEnter, t0);
          tExit = std::max(tExit, t1);
        }
      }
      tEnter = std::max(tEnter, 0.0);
      tExit = std::min(tExit, length);
      for (const PlaneSpec& plane : s.Planes) // keep n . (p - o) >= 0
      {
        const double dn = vtkMath::Dot(d.data(), plane.Normal.data());
        const double dist = (nearPoint[0] - plane.Origin[0]) * plane.Normal[0] +
          (nearPoint[1] - plane.Origin[1]) * plane.Normal[1] +
          (nearPoint[2] - plane.Origin[2]) * plane.Normal[2];
        if (std::abs(dn) < 1e-12)
        {
          if (dist < 0.0)
          {
            tExit = -1.0;
          }
          continue;
        }
        const double t = -dist / dn;
        if (dn > 0.0)
        {
          tEnter = std::max(tEnter, t);
        }
        else
        {
          tExit = std::min(tExit, t);
        }
      }

      dualvis::RayAlpha alpha;
      double rgb[3] = { 0.0, 0.0, 0.0 };
      if (tEnter <= tExit)
      {
        const Vec3 start = { nearPoint[0] + tEnter * d[0], nearPoint[1] + tEnter * d[1],
          nearPoint[2] + tEnter * d[2] };
        for (std::size_t m = 0; m < nv; ++m)
        {
          s.Volumes[m].ToIndex(start, idx[m]);
          s.Volumes[m].DirectionToIndex(d, didx[m]);
        }
        // As VTK's ray caster (jittering off): the first sample is one step past the entry,
        // the last one at or before the exit (a small tolerance keeps one on the exit face).
        const auto steps =
          static_cast<long long>(std::floor((tExit - tEnter) / s.SampleDistance + 1e-6));
        for (long long k = 1; k <= steps; ++k)
        {
          const double t = k * s.SampleDistance;
          bool counted = !s.ROIEnabled;
          bool roiTested = false;
          for (std::size_t m = 0; m < nv; ++m) // first volume, then second, at each position
          {
            const VolumeSampler& v = s.Volumes[m];
            const Vec3 at = { idx[m][0] + t * didx[m][0], idx[m][1] + t * didx[m][1],
              idx[m][2] + t * didx[m][2] };
            double scalar;
            if (!v.Sample(at, scalar))
            {
              continue;
            }
            int ti;
            double tf;
            v.Tables.Locate(scalar, ti, tf);
            const double a = v.Tables.OpacityAt(ti, tf);
            if (a <= 0.0)
            {
              continue;
            }
            const double visibility = alpha.Composite(a); // a * (1 - A)
            double color[3];
            v.Tables.ColorAt(ti, tf, color);
            for (int c = 0; c < 3; ++c)
            {
              rgb[c] += visibility * color[c];
            }
            if (!roiTested && s.ROIEnabled)
            {
              roiTested = true;
              const double tw = tEnter + t;
              const Vec3 p = { nearPoint[0] + tw * d[0], nearPoint[1] + tw * d[1],
                nearPoint[2] + tw * d[2] };
              counted = !s.ROIEmpty && InsideBox(s.WorldToBox, s.ROIBounds, p);
            }
            if (counted)
            {
              result.Histograms[m].Add(v.Binning.Bin(scalar), visibility);
            }
          }
          if (s.EarlyTermination && alpha.IsOpaque())
          {
            break;
          }
        }
      }
      float* pixel = rgba + 4 * (row * s.Width + col);
      pixel[0] = static_cast<float>(rgb[0]);
      pixel[1] = static_cast<float>(rgb[1]);
      pixel[2] = static_cast<float>(rgb[2]);
      pixel[3] = static_cast<float>(alpha.Value());
      result.AlphaFixedPoint += dualvis::ToFixedPoint(alpha.Value());
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkDualVisibilityHistogramFilter::vtkDualVisibilityHistogramFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetInputArrayToProcess(
    1, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkDualVisibilityHistogramFilter::~vtkDualVisibilityHistogramFilter()
{
  this->SetCamera(nullptr);
  this->SetROIMatrix(nullptr);
  this->SetClippingPlanes(nullptr);
  for (int i = 0; i < MaximumNumberOfVolumes; ++i)
  {
    this->SetVolumeProperty(i, nullptr);
  }
}

int vtkDualVisibilityHistogramFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkDualVisibilityHistogramFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkTable" : "vtkImageData");
  return 1;
}

void vtkDualVisibilityHistogramFilter::SetVolumeProperty(int index, vtkVolumeProperty* property)
{
  if (index < 0 || index >= MaximumNumberOfVolumes)
  {
    vtkErrorMacro(<< "Volume index " << index << " is not 0 or 1.");
    return;
  }
  if (this->VolumeProperties[index] == property)
  {
    return;
  }
  if (this->VolumeProperties[index])
  {
    this->VolumeProperties[index]->UnRegister(this);
  }
  this->VolumeProperties[index] = property;
  if (property)
  {
    property->Register(this);
  }
  this->Modified();
}

vtkVolumeProperty* vtkDualVisibilityHistogramFilter::GetVolumeProperty(int index)
{
  return index >= 0 && index < MaximumNumberOfVolumes ? this->VolumeProperties[index] : nullptr;
}

void vtkDualVisibilityHistogramFilter::SetHistogramRange(int index, double low, double high)
{
  if (index < 0 || index >= MaximumNumberOfVolumes)
  {
    vtkErrorMacro(<< "Volume index " << index << " is not 0 or 1.");
    return;
  }
  this->HistogramRanges[index][0] = low;
  this->HistogramRanges[index][1] = high;
  this->AutomaticHistogramRanges[index] = false;
  this->Modified();
}

void vtkDualVisibilityHistogramFilter::GetHistogramRange(int index, double range[2])
{
  if (index >= 0 && index < MaximumNumberOfVolumes)
  {
    range[0] = this->HistogramRanges[index][0];
    range[1] = this->HistogramRanges[index][1];
  }
}

void vtkDualVisibilityHistogramFilter::SetAutomaticHistogramRange(int index, bool automatic)
{
  if (index >= 0 && index < MaximumNumberOfVolumes &&
    this->AutomaticHistogramRanges[index] != automatic)
  {
    this->AutomaticHistogramRanges[index] = automatic;
    this->Modified();
  }
}

bool vtkDualVisibilityHistogramFilter::GetAutomaticHistogramRange(int index)
{
  return index >= 0 && index < MaximumNumberOfVolumes && this->AutomaticHistogramRanges[index];
}

void vtkDualVisibilityHistogramFilter::SetModalityName(int index, const char* name)
{
  if (index < 0 || index >= MaximumNumberOfVolumes || !name || !*name)
  {
    vtkErrorMacro(<< "A modality name must be non-empty, for volume 0 or 1.");
    return;
  }
  if (this->ModalityNames[index] != name)
  {
    this->ModalityNames[index] = name;
    this->Modified();
  }
}

const char* vtkDualVisibilityHistogramFilter::GetModalityName(int index)
{
  return index >= 0 && index < MaximumNumberOfVolumes ? this->ModalityNames[index].c_str()
                                                      : nullptr;
}

vtkTable* vtkDualVisibilityHistogramFilter::GetHistogramTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(0));
}

vtkImageData* vtkDualVisibilityHistogramFilter::GetImage()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

double vtkDualVisibilityHistogramFilter::GetTotalVisibility(int index)
{
  return index >= 0 && index < MaximumNumberOfVolumes ? this->TotalVisibility[index] : 0.0;
}

vtkMTimeType vtkDualVisibilityHistogramFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  vtkObject* parts[] = { this->Camera, this->ROIMatrix, this->ClippingPlanes,
    this->VolumeProperties[0], this->VolumeProperties[1] };
  for (vtkObject* part : parts)
  {
    if (part)
    {
      t = std::max(t, part->GetMTime());
    }
  }
  if (this->ClippingPlanes)
  {
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
    {
      t = std::max(t, plane->GetMTime());
    }
  }
  return t;
}

int vtkDualVisibilityHistogramFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    dualvis::RequestWholeExtents(inputVector, MaximumNumberOfVolumes); // rays reach anywhere
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkDualVisibilityHistogramFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 1);
  table->Initialize();
  image->Initialize();
  this->TotalAlpha = 0.0;
  std::fill_n(this->TotalVisibility, MaximumNumberOfVolumes, 0.0);

  if (!this->Camera)
  {
    vtkErrorMacro(<< "No camera: set one with SetCamera().");
    return 0;
  }
  if (this->NumberOfBins < 1)
  {
    vtkErrorMacro(<< "NumberOfBins is " << this->NumberOfBins << "; it must be at least 1.");
    return 0;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1)
  {
    vtkErrorMacro(<< "ImageSize " << this->ImageSize[0] << " x " << this->ImageSize[1]
                  << " has no pixels.");
    return 0;
  }
  if (!(this->SampleDistance > 0.0) || !std::isfinite(this->SampleDistance))
  {
    vtkErrorMacro(<< "SampleDistance " << this->SampleDistance << " must be positive.");
    return 0;
  }

  RayCastSettings settings;
  std::vector<VolumeScalars> scalars(MaximumNumberOfVolumes);
  std::vector<dualvis::ModalityHistogram> modalities;
  for (int m = 0; m < MaximumNumberOfVolumes; ++m)
  {
    vtkImageData* input = vtkImageData::GetData(inputVector[m], 0);
    if (!input)
    {
      if (m == 0)
      {
        vtkErrorMacro(<< "No first volume: connect an image to input port 0.");
        return 0;
      }
      break;
    }
    const std::string& name = this->ModalityNames[m];
    vtkDataArray* array = this->GetInputArrayToProcess(m, inputVector);
    if (!array || input->GetNumberOfPoints() < 1)
    {
      vtkErrorMacro(<< name << " volume (port " << m << ") has no point scalars to render.");
      return 0;
    }
    if (array->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro(<< name << " array '" << (array->GetName() ? array->GetName() : "") << "' has "
                    << array->GetNumberOfComponents()
                    << " components; visibility histograms need a single-component scalar.");
      return 0;
    }
    if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      vtkErrorMacro(<< name << " array does not have one value per point (cell data?).");
      return 0;
    }
    vtkVolumeProperty* property = this->VolumeProperties[m];
    if (!property)
    {
      vtkErrorMacro(<< "No volume property for the " << name << " volume (index " << m << ").");
      return 0;
    }
    if (!(property->GetScalarOpacityUnitDistance(0) > 0.0))
    {
      vtkErrorMacro(<< name << " scalar opacity unit distance must be positive.");
      return 0;
    }
    const std::string badFunction = dualvis::FindNonFiniteTransferFunctionPoint(property, name);
    if (!badFunction.empty())
    {
      vtkErrorMacro(<< "The histograms cannot be computed: " << badFunction << ".");
      return 0;
    }
    VolumeScalars& vs = scalars[m];
    if (!ReadScalars(array, vs))
    {
      vtkErrorMacro(<< name << " volume has no finite values (all NaN or infinite).");
      return 0;
    }
    if (vs.NaNCount > 0)
    {
      vtkWarningMacro(<< name << " volume has " << vs.NaNCount
                      << " NaN or infinite values; samples touching them are transparent and "
                         "not counted.");
    }
    if (property->HasGradientOpacity(0))
    {
      vtkWarningMacro(<< name << " gradient opacity is ignored by the CPU reference.");
    }

    double range[2];
    switch (dualvis::ResolveHistogramRange(
      this->AutomaticHistogramRanges[m], this->HistogramRanges[m], vs.Range, range))
    {
      case dualvis::RangeStatus::Widened:
        vtkWarningMacro(<< name << " volume is constant (" << vs.Range[0]
                        << "); its histogram spans " << range[0] << " to " << range[1] << ".");
        break;
      case dualvis::RangeStatus::Invalid:
        vtkErrorMacro(<< name << " histogram range [" << this->HistogramRanges[m][0] << ", "
                      << this->HistogramRanges[m][1] << "] is empty or not finite.");
        return 0;
      case dualvis::RangeStatus::Ok:
        break;
    }

    VolumeSampler v;
    int dims[3];
    input->GetDimensions(dims);
    std::copy_n(dims, 3, v.Dims);
    v.Values = vs.Values;
    vtkNew<vtkMatrix4x4> indexToWorld;
    indexToWorld->DeepCopy(input->GetIndexToPhysicalMatrix());
    // Extents need not start at 0: shift so that index 0 is the first point.
    int extent[6];
    input->GetExtent(extent);
    vtkNew<vtkMatrix4x4> shift;
    for (int a = 0; a < 3; ++a)
    {
      shift->SetElement(a, 3, extent[2 * a]);
    }
    vtkMatrix4x4::Multiply4x4(indexToWorld, shift, indexToWorld);
    vtkNew<vtkMatrix4x4> worldToIndex;
    vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        v.WorldToIndex[r][c] = worldToIndex->GetElement(r, c);
      }
    }
    v.Tables.Build(property, vs.Range, this->SampleDistance);
    v.Binning = dualvis::HistogramBinning(range[0], range[1], this->NumberOfBins);
    settings.Volumes.push_back(v);
    modalities.push_back({ name, v.Binning, dualvis::VisibilityHistogram(this->NumberOfBins) });
  }

  settings.ROIEnabled = this->ROIEnabled;
  settings.ROIEmpty = this->ROIBounds[0] > this->ROIBounds[1] ||
    this->ROIBounds[2] > this->ROIBounds[3] || this->ROIBounds[4] > this->ROIBounds[5];
  std::copy_n(this->ROIBounds, 6, settings.ROIBounds);
  vtkMatrix4x4::Identity(settings.WorldToBox);
  if (this->ROIEnabled)
  {
    if (settings.ROIEmpty)
    {
      vtkWarningMacro(<< "The ROI cuboid is empty (min > max): the histograms will be zero.");
    }
    if (this->ROIMatrix)
    {
      if (this->ROIMatrix->Determinant() == 0.0)
      {
        vtkErrorMacro(<< "The ROI box-to-world matrix is singular.");
        return 0;
      }
      vtkMatrix4x4::Invert(*this->ROIMatrix->Element, settings.WorldToBox);
    }
  }

  if (this->ClippingPlanes)
  {
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
    {
      PlaneSpec p;
      plane->GetOrigin(p.Origin.data());
      plane->GetNormal(p.Normal.data());
      if (vtkMath::Normalize(p.Normal.data()) == 0.0)
      {
        vtkErrorMacro(<< "A clipping plane has a zero normal.");
        return 0;
      }
      settings.Planes.push_back(p);
    }
  }

  settings.Width = this->ImageSize[0];
  settings.Height = this->ImageSize[1];
  settings.SampleDistance = this->SampleDistance;
  settings.EarlyTermination = this->EarlyRayTermination;
  const double aspect = static_cast<double>(settings.Width) / settings.Height;
  vtkMatrix4x4* worldToNDC = this->Camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  vtkMatrix4x4::Invert(*worldToNDC->Element, settings.NDCToWorld);

  image->SetDimensions(settings.Width, settings.Height, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(settings.Width) * settings.Height);
  image->GetPointData()->SetScalars(rgba);

  PartialResult total;
  for (const auto& m : modalities)
  {
    total.Histograms.emplace_back(m.Histogram.GetNumberOfBins());
  }
  std::mutex merge;
  float* pixels = rgba->GetPointer(0);
  dualvis::ParallelFor(0, settings.Height,
    [&](vtkIdType row0, vtkIdType row1)
    {
      PartialResult part;
      part.Histograms = std::vector<dualvis::VisibilityHistogram>(
        total.Histograms.size(), dualvis::VisibilityHistogram(this->NumberOfBins));
      CastRows(settings, row0, row1, pixels, part);
      std::lock_guard<std::mutex> lock(merge);
      for (std::size_t m = 0; m < part.Histograms.size(); ++m)
      {
        total.Histograms[m].Merge(part.Histograms[m]);
      }
      total.AlphaFixedPoint += part.AlphaFixedPoint;
    });

  for (std::size_t m = 0; m < modalities.size(); ++m)
  {
    modalities[m].Histogram = total.Histograms[m];
    this->TotalVisibility[m] = total.Histograms[m].GetTotal();
  }
  this->TotalAlpha = dualvis::FromFixedPoint(total.AlphaFixedPoint);
  dualvis::FillHistogramTable(modalities, table);
  vtkNew<vtkDoubleArray> totalAlpha;
  totalAlpha->SetName("TotalAlpha");
  totalAlpha->InsertNextValue(this->TotalAlpha);
  table->GetFieldData()->AddArray(totalAlpha);
  return 1;
}

void vtkDualVisibilityHistogramFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "EarlyRayTermination: " << (this->EarlyRayTermination ? "On" : "Off") << "\n";
  os << indent << "NumberOfBins: " << this->NumberOfBins << "\n";
  for (int m = 0; m < MaximumNumberOfVolumes; ++m)
  {
    os << indent << "Volume " << m << " (" << this->ModalityNames[m] << "): property "
       << this->VolumeProperties[m] << ", histogram range ";
    if (this->AutomaticHistogramRanges[m])
    {
      os << "automatic\n";
    }
    else
    {
      os << this->HistogramRanges[m][0] << " to " << this->HistogramRanges[m][1] << "\n";
    }
  }
  os << indent << "ROIEnabled: " << (this->ROIEnabled ? "On" : "Off") << "\n";
  os << indent << "ROIBounds: " << this->ROIBounds[0] << " " << this->ROIBounds[1] << " "
     << this->ROIBounds[2] << " " << this->ROIBounds[3] << " " << this->ROIBounds[4] << " "
     << this->ROIBounds[5] << "\n";
  os << indent << "ROIMatrix: " << this->ROIMatrix << "\n";
  os << indent << "ClippingPlanes: " << this->ClippingPlanes << "\n";
}
