// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPatientFrameImageReader.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkPatientFrameImageReader);

namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

enum class Format
{
  Unknown,
  NIfTI,
  MetaImage
};

Format FormatOf(const std::string& name)
{
  const std::string n = Lower(name);
  for (const char* ext : { ".nii", ".nii.gz", ".hdr", ".hdr.gz", ".img", ".img.gz" })
  {
    if (EndsWith(n, ext))
    {
      return Format::NIfTI;
    }
  }
  if (EndsWith(n, ".mha") || EndsWith(n, ".mhd"))
  {
    return Format::MetaImage;
  }
  return Format::Unknown;
}

// MetaImage header values (key = value lines up to ElementDataFile).
void ReadMetaHeader(const std::string& name, std::string& matrix, std::string& orientation)
{
  std::ifstream in(name, std::ios::binary);
  std::string line;
  while (std::getline(in, line))
  {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      continue;
    }
    std::string key = line.substr(0, eq);
    key.erase(std::remove_if(key.begin(), key.end(),
                [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
      key.end());
    std::string value = line.substr(eq + 1);
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back())))
    {
      value.pop_back();
    }
    value.erase(0, value.find_first_not_of(" \t"));
    if (key == "TransformMatrix" || key == "Rotation" || key == "Orientation")
    {
      matrix = value;
    }
    else if (key == "AnatomicalOrientation")
    {
      orientation = value;
    }
    else if (key == "ElementDataFile")
    {
      return;
    }
  }
}

void AddString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

template <typename T>
void RescaleToFloat(const T* in, vtkIdType count, double slope, double intercept, float* out)
{
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[i] = static_cast<float>(slope * static_cast<double>(in[i]) + intercept);
  }
}
} // namespace

struct vtkPatientFrameImageReader::Frame
{
  vtkSmartPointer<vtkImageAlgorithm> Reader;
  std::string Errors; // the inner reader's error messages
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double Slope = 1.0, Intercept = 0.0;
  bool Rescale = false;
  std::string SourceFormat, SourceMatrix, AnatomicalOrientation;
};

vtkPatientFrameImageReader::vtkPatientFrameImageReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkPatientFrameImageReader::~vtkPatientFrameImageReader()
{
  this->SetFileName(nullptr);
}

int vtkPatientFrameImageReader::CanReadFile(const char* name)
{
  if (!name)
  {
    return 0;
  }
  switch (FormatOf(name))
  {
    case Format::NIfTI:
    {
      vtkNew<vtkNIFTIImageReader> r;
      return r->CanReadFile(name) > 0 ? 1 : 0;
    }
    case Format::MetaImage:
    {
      vtkNew<vtkMetaImageReader> r;
      return r->CanReadFile(name) > 0 ? 1 : 0;
    }
    default:
      return 0;
  }
}

bool vtkPatientFrameImageReader::ReadFrame(Frame& f)
{
  const std::string name = this->FileName ? this->FileName : "";
  if (name.empty())
  {
    vtkErrorMacro(<< "no FileName");
    return false;
  }
  {
    std::ifstream probe(name, std::ios::binary);
    if (!probe)
    {
      vtkErrorMacro(<< "cannot open '" << name << "'");
      return false;
    }
  }
  const Format format = FormatOf(name);
  if (format == Format::Unknown)
  {
    vtkErrorMacro(<< "'" << name
                  << "' is neither NIfTI (.nii, .nii.gz, .hdr, .img) nor MetaImage (.mha, .mhd)");
    return false;
  }
  vtkSmartPointer<vtkNIFTIImageReader> nifti;
  vtkSmartPointer<vtkMetaImageReader> meta;
  if (format == Format::NIfTI)
  {
    nifti = vtkSmartPointer<vtkNIFTIImageReader>::New();
    nifti->SetFileName(name.c_str());
    f.Reader = nifti;
  }
  else
  {
    meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(name.c_str());
    f.Reader = meta;
  }
  vtkNew<vtkCallbackCommand> errors;
  errors->SetClientData(&f.Errors);
  errors->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* text = static_cast<std::string*>(clientData);
      *text += (text->empty() ? "" : "; ") + std::string(static_cast<const char*>(callData));
    });
  f.Reader->AddObserver(vtkCommand::ErrorEvent, errors);
  f.Reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  f.Reader->UpdateInformation();
  vtkInformation* info = f.Reader->GetOutputInformation(0);
  if (!f.Errors.empty() || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    vtkErrorMacro(<< "cannot read '" << name
                  << "': " << (f.Errors.empty() ? std::string("not a valid file") : f.Errors));
    return false;
  }
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), f.Extent);
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  if (info->Has(vtkDataObject::ORIGIN()))
  {
    info->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (info->Has(vtkDataObject::SPACING()))
  {
    info->Get(vtkDataObject::SPACING(), spacing);
  }

  // The 3x4 map from VTK data coordinates (origin + spacing * ijk) to LPS.
  double a[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double t[3] = { 0, 0, 0 };
  if (format == Format::NIfTI)
  {
    f.SourceFormat = "NIfTI";
    vtkNIFTIImageHeader* header = nifti->GetNIFTIHeader();
    int source = this->MatrixSource;
    if (source == AUTOMATIC)
    {
      if (header->GetQFormCode() > 0)
      {
        source = QFORM;
      }
      else if (header->GetSFormCode() > 0)
      {
        source = SFORM;
      }
      else
      {
        vtkErrorMacro(<< "'" << name
                      << "' has neither a qform nor an sform (both codes 0): it has no patient "
                         "frame to align with DICOM; set MatrixSource to QFORM or SFORM to read "
                         "it on the voxel grid as if RAS");
        return false;
      }
    }
    vtkMatrix4x4* m = source == QFORM ? nifti->GetQFormMatrix() : nifti->GetSFormMatrix();
    f.SourceMatrix = std::string(source == QFORM ? "qform" : "sform") + " code " +
      std::to_string(source == QFORM ? header->GetQFormCode() : header->GetSFormCode());
    for (int r = 0; r < 3; ++r)
    {
      const double flip = r < 2 ? -1.0 : 1.0; // RAS -> LPS
      for (int c = 0; c < 3; ++c)
      {
        a[r][c] = flip * (m ? m->GetElement(r, c) : (r == c ? 1.0 : 0.0));
      }
      t[r] = flip * (m ? m->GetElement(r, 3) : 0.0);
    }
    if (!m)
    {
      vtkWarningMacro(<< "'" << name << "' has no " << f.SourceMatrix
                      << " matrix: the voxel grid is taken as RAS");
    }
    const double slope = header->GetSclSlope(), intercept = header->GetSclInter();
    if (slope != 0.0 && std::isfinite(slope) && std::isfinite(intercept) &&
      (slope != 1.0 || intercept != 0.0))
    {
      f.Rescale = true;
      f.Slope = slope;
      f.Intercept = intercept;
    }
  }
  else
  {
    f.SourceFormat = "MetaImage";
    std::string matrix;
    ReadMetaHeader(name, matrix, f.AnatomicalOrientation);
    if (!matrix.empty())
    {
      std::istringstream values(matrix);
      double e[9];
      int count = 0;
      while (count < 9 && values >> e[count])
      {
        ++count;
      }
      if (count == 9)
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          for (int r = 0; r < 3; ++r)
          {
            a[r][axis] = e[3 * axis + r]; // ITK: one axis' direction per triple
          }
        }
        f.SourceMatrix = "TransformMatrix";
      }
      else if (count == 4)
      {
        a[0][0] = e[0];
        a[1][0] = e[1];
        a[0][1] = e[2];
        a[1][1] = e[3];
        f.SourceMatrix = "TransformMatrix (2-D)";
      }
      else
      {
        vtkErrorMacro(<< "'" << name << "': TransformMatrix '" << matrix
                      << "' does not hold 9 (or 4) numbers");
        return false;
      }
    }
    else
    {
      f.SourceMatrix = "none (identity)";
    }
    // vtkMetaImageReader's origin is the Offset; the matrix turns spacing * ijk only.
    for (int r = 0; r < 3; ++r)
    {
      t[r] = origin[r];
      for (int c = 0; c < 3; ++c)
      {
        t[r] -= a[r][c] * origin[c];
      }
    }
  }

  // Spacing and direction: the columns' lengths and unit columns; shear is refused.
  double columns[3][3];
  for (int c = 0; c < 3; ++c)
  {
    const double length = std::sqrt(a[0][c] * a[0][c] + a[1][c] * a[1][c] + a[2][c] * a[2][c]);
    if (!(length > 0.0))
    {
      vtkErrorMacro(<< "'" << name << "': the " << f.SourceMatrix << " matrix has a zero column");
      return false;
    }
    for (int r = 0; r < 3; ++r)
    {
      columns[c][r] = a[r][c] / length;
    }
    f.Spacing[c] = spacing[c] * length;
  }
  for (int c = 0; c < 3; ++c)
  {
    for (int d = c + 1; d < 3; ++d)
    {
      const double dot = columns[c][0] * columns[d][0] + columns[c][1] * columns[d][1] +
        columns[c][2] * columns[d][2];
      if (std::abs(dot) > 1e-4)
      {
        vtkErrorMacro(<< "'" << name << "': the " << f.SourceMatrix
                      << " matrix has shear (axes not orthogonal), which vtkImageData cannot "
                         "hold; for NIfTI try MatrixSource QFORM");
        return false;
      }
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    f.Origin[r] = t[r];
    for (int c = 0; c < 3; ++c)
    {
      f.Origin[r] += a[r][c] * origin[c];
      f.Direction[3 * r + c] = columns[c][r];
    }
  }
  return true;
}

int vtkPatientFrameImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Frame f;
  if (!this->ReadFrame(f))
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkInformation* inner = f.Reader->GetOutputInformation(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), f.Extent, 6);
  info->Set(vtkDataObject::ORIGIN(), f.Origin, 3);
  info->Set(vtkDataObject::SPACING(), f.Spacing, 3);
  info->Set(vtkDataObject::DIRECTION(), f.Direction, 9);
  vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
    inner, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  const int type = scalarInfo ? scalarInfo->Get(vtkDataObject::FIELD_ARRAY_TYPE()) : VTK_FLOAT;
  const int components =
    scalarInfo ? scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()) : 1;
  vtkDataObject::SetPointDataActiveScalarInfo(info, f.Rescale ? VTK_FLOAT : type, components);
  return 1;
}

int vtkPatientFrameImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  Frame f;
  if (!this->ReadFrame(f))
  {
    return 0;
  }
  f.Reader->Update();
  vtkImageData* read = vtkImageData::SafeDownCast(f.Reader->GetOutputDataObject(0));
  if (!f.Errors.empty() || !read || !read->GetPointData()->GetScalars())
  {
    vtkErrorMacro(<< "cannot read the voxels of '" << this->FileName
                  << "': " << (f.Errors.empty() ? std::string("no scalars") : f.Errors));
    return 0;
  }
  output->ShallowCopy(read);
  output->SetOrigin(f.Origin);
  output->SetSpacing(f.Spacing);
  output->SetDirectionMatrix(f.Direction);
  vtkDataArray* scalars = read->GetPointData()->GetScalars();
  if (f.Rescale)
  {
    vtkNew<vtkFloatArray> rescaled;
    rescaled->SetName(scalars->GetName() ? scalars->GetName() : "Scalars");
    rescaled->SetNumberOfComponents(scalars->GetNumberOfComponents());
    rescaled->SetNumberOfTuples(scalars->GetNumberOfTuples());
    const vtkIdType count = scalars->GetNumberOfValues();
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(RescaleToFloat(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), count,
        f.Slope, f.Intercept, rescaled->GetPointer(0)));
      default:
        vtkErrorMacro(<< "cannot rescale scalars of type " << scalars->GetDataTypeAsString());
        return 0;
    }
    output->GetPointData()->SetScalars(rescaled);
  }
  vtkFieldData* fd = output->GetFieldData();
  AddString(fd, "PatientFrame", "LPS");
  AddString(fd, "SourceFormat", f.SourceFormat);
  AddString(fd, "SourceMatrix", f.SourceMatrix);
  if (!f.AnatomicalOrientation.empty())
  {
    AddString(fd, "AnatomicalOrientation", f.AnatomicalOrientation);
  }
  return 1;
}

void vtkPatientFrameImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MatrixSource: "
     << (this->MatrixSource == QFORM ? "QForm"
                                     : (this->MatrixSource == SFORM ? "SForm" : "Automatic"))
     << "\n";
}
