// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResamplePETToCTGrid.h"

#include "dualvis/ImageGrid.h"
#include "dualvis/TrilinearSampler.h"
#include "dualvisImageGrid.h"
#include "dualvisParallel.h"
#include "dualvisPipeline.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkResamplePETToCTGrid);

namespace
{
std::string FieldString(vtkImageData* image, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

template <typename T>
void Resample(const T* pet, const dualvis::ImageGrid& petGrid, const dualvis::IndexMap& map,
  const int outDims[3], double outside, float* out)
{
  const dualvis::TrilinearSampler<T> sampler(pet, petGrid);
  const vtkIdType nx = outDims[0], ny = outDims[1];
  dualvis::ParallelFor(0, outDims[2],
    [&](vtkIdType k0, vtkIdType k1)
    {
      double q[3];
      for (vtkIdType k = k0; k < k1; ++k)
      {
        for (vtkIdType j = 0; j < ny; ++j)
        {
          float* row = out + nx * (j + ny * k);
          for (vtkIdType i = 0; i < nx; ++i)
          {
            map.Apply(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k), q);
            // Within half a voxel of the outermost samples (the voxels' own extent): the edge
            // value.
            double value;
            row[i] = static_cast<float>(sampler.SampleAtIndex(q, value, 0.5) ? value : outside);
          }
        }
      }
    });
}
} // namespace

vtkResamplePETToCTGrid::vtkResamplePETToCTGrid()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

int vtkResamplePETToCTGrid::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return port < 2 ? 1 : 0;
}

int vtkResamplePETToCTGrid::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* ct = inputVector[1]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (!ct)
  {
    vtkErrorMacro(<< "no CT on input port 1: the output grid is the CT's");
    return 0;
  }
  dualvis::CopyGridInformation(ct, out);
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_FLOAT, 1);
  return 1;
}

int vtkResamplePETToCTGrid::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Both inputs whole: the PET because any of it may land on the grid, the CT for its grid.
  dualvis::RequestWholeExtents(inputVector, 2);
  return 1;
}

int vtkResamplePETToCTGrid::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* pet = vtkImageData::GetData(inputVector[0]);
  vtkImageData* ct = vtkImageData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!pet || !ct)
  {
    vtkErrorMacro(<< "needs a PET on port 0 and a CT on port 1");
    return 0;
  }
  vtkDataArray* scalars = pet->GetPointData()->GetScalars();
  if (!scalars || pet->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "the PET input (port 0) has no point scalars");
    return 0;
  }
  if (ct->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "the CT input (port 1) is empty: it gives the output grid");
    return 0;
  }
  const std::string petFrame = FieldString(pet, "FrameOfReferenceUID");
  const std::string ctFrame = FieldString(ct, "FrameOfReferenceUID");
  if (!petFrame.empty() && !ctFrame.empty() && petFrame != ctFrame)
  {
    vtkWarningMacro(<< "the PET's FrameOfReferenceUID " << petFrame << " is not the CT's "
                    << ctFrame << ": their world coordinates may not be the same frame");
  }

  output->SetExtent(ct->GetExtent());
  output->SetOrigin(ct->GetOrigin());
  output->SetSpacing(ct->GetSpacing());
  output->SetDirectionMatrix(ct->GetDirectionMatrix());
  output->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray* out = vtkFloatArray::SafeDownCast(output->GetPointData()->GetScalars());
  out->SetName(scalars->GetName() ? scalars->GetName() : "SUV");
  output->GetFieldData()->ShallowCopy(pet->GetFieldData());

  dualvis::ImageGrid petGrid, outGrid;
  if (!dualvis::MakeImageGrid(pet, petGrid))
  {
    vtkErrorMacro(<< "the PET's direction matrix is singular or a spacing is zero");
    return 0;
  }
  if (!dualvis::MakeImageGrid(output, outGrid))
  {
    vtkErrorMacro(<< "the CT's direction matrix is singular or a spacing is zero");
    return 0;
  }
  const dualvis::IndexMap map = dualvis::IndexMap::Between(outGrid, petGrid);
  int outDims[3];
  output->GetDimensions(outDims);

  std::vector<float> firstComponent;
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkWarningMacro(<< "the PET has " << scalars->GetNumberOfComponents()
                    << " components; the first is resampled");
    firstComponent.resize(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      firstComponent[static_cast<std::size_t>(i)] = static_cast<float>(scalars->GetComponent(i, 0));
    }
    Resample(firstComponent.data(), petGrid, map, outDims, this->OutsideValue, out->GetPointer(0));
  }
  else
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(Resample(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), petGrid,
        map, outDims, this->OutsideValue, out->GetPointer(0)));
      default:
        vtkErrorMacro(<< "PET scalars of type " << scalars->GetDataTypeAsString()
                      << " are not supported");
        return 0;
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkResamplePETToCTGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutsideValue: " << this->OutsideValue << "\n";
}
