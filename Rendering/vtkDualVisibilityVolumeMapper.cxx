// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDualVisibilityVolumeMapper.h"

#include "dualvis/VisibilityMath.h"
#include "dualvisHistogramBuffer.h"
#include "dualvisHistogramTable.h"
#include "dualvisShaderHooks.h"
#include "dualvisTransferFunctionCheck.h"

#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiVolume.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderPass.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkPlaneCollection.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUniforms.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWeakPointer.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDualVisibilityVolumeMapper);
vtkCxxSetObjectMacro(vtkDualVisibilityVolumeMapper, ROIMatrix, vtkMatrix4x4);

namespace
{
constexpr int MaximumInputs = 2;
constexpr int MaximumBins = 65536;
// VTK 9.2's ray caster declares and applies at most this many clipping planes.
constexpr int MaximumClippingPlanes = 8;

bool HasFiniteValuesOnly(vtkDataArray* array);
}

struct vtkDualVisibilityVolumeMapper::Internals
{
  std::string ModalityNames[MaximumInputs] = { "CT", "PET" };
  vtkNew<vtkTable> Table;
  double Totals[MaximumInputs] = { 0.0, 0.0 };
  dualvis::HistogramBuffer Buffer;
  vtkWeakPointer<vtkShaderProperty> HookedProperty;   // where our shader code is installed
  dualvis::ShaderHookLayout HookedLayout;             // what it is installed for
  std::vector<dualvis::ModalityHistogram> Modalities; // binning of the render being drawn
  bool ReachedGPURender = false;
  std::string InputProblem;     // found before VTK's own checks, for a render VTK refuses
  std::set<std::string> Warned; // reasons warned about once
  // The NaN scan runs again only when an input's scalars change.
  vtkWeakPointer<vtkDataArray> Scanned[MaximumInputs];
  vtkMTimeType ScannedTime[MaximumInputs] = { 0, 0 };
  bool ScannedFinite[MaximumInputs] = { true, true };

  bool IsFinite(int port, vtkDataArray* array)
  {
    if (this->Scanned[port] != array || this->ScannedTime[port] != array->GetMTime())
    {
      this->Scanned[port] = array;
      this->ScannedTime[port] = array->GetMTime();
      this->ScannedFinite[port] = HasFiniteValuesOnly(array);
    }
    return this->ScannedFinite[port];
  }
};

vtkDualVisibilityVolumeMapper::vtkDualVisibilityVolumeMapper()
  : Internal(new Internals)
{
  // Histograms must not depend on frame timing.
  this->AutoAdjustSampleDistances = 0;
}

vtkDualVisibilityVolumeMapper::~vtkDualVisibilityVolumeMapper()
{
  this->SetROIMatrix(nullptr);
}

void vtkDualVisibilityVolumeMapper::SetComputeHistograms(bool compute)
{
  if (this->ComputeHistograms != compute)
  {
    this->ComputeHistograms = compute;
    this->Modified();
  }
}

void vtkDualVisibilityVolumeMapper::SetHistogramRange(int port, double low, double high)
{
  if (port < 0 || port >= MaximumInputs)
  {
    vtkErrorMacro(<< "Input port " << port << " is not 0 or 1.");
    return;
  }
  this->HistogramRanges[port][0] = low;
  this->HistogramRanges[port][1] = high;
  this->AutomaticHistogramRanges[port] = false;
  this->Modified();
}

void vtkDualVisibilityVolumeMapper::GetHistogramRange(int port, double range[2])
{
  if (port >= 0 && port < MaximumInputs)
  {
    range[0] = this->HistogramRanges[port][0];
    range[1] = this->HistogramRanges[port][1];
  }
}

void vtkDualVisibilityVolumeMapper::SetAutomaticHistogramRange(int port, bool automatic)
{
  if (port >= 0 && port < MaximumInputs && this->AutomaticHistogramRanges[port] != automatic)
  {
    this->AutomaticHistogramRanges[port] = automatic;
    this->Modified();
  }
}

bool vtkDualVisibilityVolumeMapper::GetAutomaticHistogramRange(int port)
{
  return port >= 0 && port < MaximumInputs && this->AutomaticHistogramRanges[port];
}

void vtkDualVisibilityVolumeMapper::SetModalityName(int port, const char* name)
{
  if (port < 0 || port >= MaximumInputs || !name || !*name)
  {
    vtkErrorMacro(<< "A modality name must be non-empty, for input port 0 or 1.");
    return;
  }
  if (this->Internal->ModalityNames[port] != name)
  {
    this->Internal->ModalityNames[port] = name;
    this->Modified();
  }
}

const char* vtkDualVisibilityVolumeMapper::GetModalityName(int port)
{
  return port >= 0 && port < MaximumInputs ? this->Internal->ModalityNames[port].c_str() : nullptr;
}

vtkTable* vtkDualVisibilityVolumeMapper::GetHistogramTable()
{
  return this->Internal->Table;
}

double vtkDualVisibilityVolumeMapper::GetTotalVisibility(int port)
{
  return port >= 0 && port < MaximumInputs ? this->Internal->Totals[port] : 0.0;
}

vtkMTimeType vtkDualVisibilityVolumeMapper::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->ROIMatrix ? std::max(t, this->ROIMatrix->GetMTime()) : t;
}

void vtkDualVisibilityVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->Buffer.Release(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkDualVisibilityVolumeMapper::SetNumberOfBins(int bins)
{
  if (bins < 1 || bins > MaximumBins)
  {
    vtkErrorMacro(<< "NumberOfBins " << bins << " refused: it must be 1 to " << MaximumBins
                  << "; keeping " << this->NumberOfBins << ".");
    return;
  }
  if (this->NumberOfBins != bins)
  {
    this->NumberOfBins = bins;
    this->Modified();
  }
}

namespace
{
// Integer scalars are always finite; floating-point ones are scanned.
template <typename T>
bool AllFinite(const T* values, vtkIdType n)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!std::isfinite(values[i]))
    {
      return false;
    }
  }
  return true;
}

bool HasFiniteValuesOnly(vtkDataArray* array)
{
  const vtkIdType n = array->GetNumberOfValues();
  if (auto* f = vtkFloatArray::SafeDownCast(array))
  {
    return AllFinite(f->GetPointer(0), n);
  }
  if (auto* d = vtkDoubleArray::SafeDownCast(array))
  {
    return AllFinite(d->GetPointer(0), n);
  }
  return true;
}
} // namespace

void vtkDualVisibilityVolumeMapper::RefreshMultiVolumeBounds(vtkMultiVolume* multi)
{
  // vtkMultiVolume caches its bounds and proxy box; when they were computed before the inputs
  // were updated (the first render of a pipeline, or new data), VTK draws an empty box.
  vtkMTimeType newestInput = 0;
  for (int port = 0; port < this->GetInputCount(); ++port)
  {
    if (vtkDataSet* input = this->GetTransformedInput(port))
    {
      newestInput = std::max(newestInput, input->GetMTime());
    }
  }
  if (multi->GetBoundsTime() < newestInput)
  {
    multi->GetVolume(0)->Modified(); // vtkMultiVolume recomputes when a volume changed
    multi->GetBounds();
  }
}

void vtkDualVisibilityVolumeMapper::SetInvalid(const std::string& reason)
{
  Internals& internal = *this->Internal;
  internal.Table->Initialize();
  std::fill_n(internal.Totals, MaximumInputs, 0.0);
  this->HistogramsValid = false;
  this->InvalidReason = reason;
  if (internal.Warned.insert(reason).second)
  {
    vtkWarningMacro(<< "Visibility histograms are invalid: " << reason << ".");
  }
  vtkNew<vtkStringArray> why;
  why->SetName("InvalidReason");
  why->InsertNextValue(reason);
  internal.Table->GetFieldData()->AddArray(why);
}

std::string vtkDualVisibilityVolumeMapper::FindRefusal(vtkVolume*)
{
  // With a fixed sample distance VTK marches in steps of it: 0 or NaN would take minutes.
  const bool fixedDistance =
    !this->AutoAdjustSampleDistances && !this->LockSampleDistanceToInputSpacing;
  if (fixedDistance && !(this->SampleDistance > 0.0f && std::isfinite(this->SampleDistance)))
  {
    std::ostringstream why;
    why << "SampleDistance is " << this->SampleDistance
        << ": it must be a positive number of world units; nothing is drawn";
    return why.str();
  }
  return "";
}

void vtkDualVisibilityVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& internal = *this->Internal;
  if (ren->GetSelector())
  {
    this->Superclass::Render(ren, vol); // picking: the histograms stay as they were
    return;
  }
  const std::string refusal = this->FindRefusal(vol);
  if (!refusal.empty())
  {
    if (internal.Warned.insert(refusal).second)
    {
      vtkErrorMacro(<< "Render refused: " << refusal << ".");
    }
    this->SetInvalid(refusal);
    this->InvokeEvent(HistogramsUpdatedEvent, internal.Table.Get());
    return;
  }

  // Inputs VTK's own checks refuse without saying so to the histograms.
  internal.InputProblem.clear();
  auto* multi = vtkMultiVolume::SafeDownCast(vol);
  for (int port = 0; port < MaximumInputs && internal.InputProblem.empty(); ++port)
  {
    const bool wanted = multi ? multi->GetVolume(port) != nullptr : port == 0;
    if (!wanted || port >= this->GetNumberOfInputPorts())
    {
      continue;
    }
    auto* input = this->GetNumberOfInputConnections(port) > 0
      ? vtkDataSet::SafeDownCast(this->GetInputDataObject(port, 0))
      : nullptr;
    const std::string which =
      "input " + std::to_string(port) + " (" + internal.ModalityNames[port] + ")";
    if (!input)
    {
      internal.InputProblem = multi ? "the vtkMultiVolume has a volume on port " +
          std::to_string(port) + " but the mapper has no " + which
                                    : "the mapper has no " + which;
    }
    else if (input->GetNumberOfPoints() == 0)
    {
      internal.InputProblem = which + " is empty";
    }
    else
    {
      int cellFlag = 0;
      vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
        input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
      if (!scalars)
      {
        internal.InputProblem = which + " has no scalars to render";
      }
    }
  }

  internal.ReachedGPURender = false;
  this->Superclass::Render(ren, vol);
  if (!internal.ReachedGPURender && this->ComputeHistograms)
  {
    this->SetInvalid(internal.InputProblem.empty()
        ? "VTK's ray caster drew nothing for this render (see its messages)"
        : internal.InputProblem);
    this->InvokeEvent(HistogramsUpdatedEvent, internal.Table.Get());
  }
}

std::string vtkDualVisibilityVolumeMapper::FindInvalidReason(
  vtkVolume* vol, bool multiMode, int inputs)
{
  Internals& internal = *this->Internal;
  if (!(GLEW_VERSION_4_3 || GLEW_ARB_shader_storage_buffer_object))
  {
    return "this OpenGL context lacks OpenGL 4.3 / GL_ARB_shader_storage_buffer_object";
  }
  if (!internal.InputProblem.empty())
  {
    return internal.InputProblem;
  }
  for (int port = 0; port < inputs; ++port)
  {
    vtkDataSet* input = this->GetTransformedInput(port);
    int cellFlag = 0;
    vtkDataArray* scalars = input
      ? vtkAbstractMapper::GetScalars(
          input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag)
      : nullptr;
    const std::string which =
      "input " + std::to_string(port) + " (" + internal.ModalityNames[port] + ")";
    if (!scalars)
    {
      return which + " has no scalars to render";
    }
    if (scalars->GetNumberOfComponents() != 1)
    {
      return which + " has " + std::to_string(scalars->GetNumberOfComponents()) +
        " components; histograms need single-component scalars";
    }
    if (!internal.IsFinite(port, scalars))
    {
      return which +
        " holds NaN or infinite values, which the GPU samples undefined; "
        "replace them first";
    }
  }
  auto* multi = vtkMultiVolume::SafeDownCast(vol);
  for (int port = 0; port < inputs; ++port)
  {
    vtkVolume* volume = multiMode ? multi->GetVolume(port) : vol;
    const std::string badFunction = dualvis::FindNonFiniteTransferFunctionPoint(
      volume ? volume->GetProperty() : nullptr, internal.ModalityNames[port]);
    if (!badFunction.empty())
    {
      return badFunction;
    }
  }
  if (multiMode &&
    multi->GetVolume(0)->GetProperty()->HasGradientOpacity() !=
      multi->GetVolume(1)->GetProperty()->HasGradientOpacity())
  {
    return "VTK's multi-volume path draws nothing when only one volume has gradient opacity";
  }
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    return "visibility needs composite blending (the blend mode is not composite)";
  }
  if (this->ImageSampleDistance != 1.0f)
  {
    return "ImageSampleDistance is not 1: fewer rays are cast than pixels drawn";
  }
  if (this->UseDepthPass)
  {
    return "the depth pass starts rays at an isosurface, not at the volume";
  }
  if (multiMode && this->Cropping)
  {
    return "cropping is not supported by VTK's multi-volume path (it renders nothing); "
           "use clipping planes";
  }
  const int planes = this->ClippingPlanes ? this->ClippingPlanes->GetNumberOfItems() : 0;
  if (planes > MaximumClippingPlanes)
  {
    return std::to_string(planes) + " clipping planes are set; VTK's ray caster applies at most " +
      std::to_string(MaximumClippingPlanes) + " (its image is wrong too)";
  }
  if (this->ROIEnabled && this->ROIMatrix && this->ROIMatrix->Determinant() == 0.0)
  {
    return "the ROI matrix is singular (the box has no volume); use empty ROIBounds "
           "(min > max) to count nothing";
  }
  if (vol->GetPropertyKeys() && vol->GetPropertyKeys()->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return "volumetric depth peeling (translucent geometry) splits rays over several passes";
  }
  return "";
}

std::string vtkDualVisibilityVolumeMapper::SetHistogramUniforms(
  vtkShaderProperty* property, int inputs)
{
  Internals& internal = *this->Internal;
  std::string reason;
  internal.Modalities.clear();
  vtkUniforms* uniforms = property->GetFragmentCustomUniforms();
  uniforms->SetUniformi("dvNumberOfBins", this->NumberOfBins);
  uniforms->SetUniformf("dvFixedPointScale", static_cast<float>(dualvis::FixedPointScale));
  for (int port = 0; port < MaximumInputs; ++port)
  {
    float map[2] = { 0.0f, 0.0f };
    if (port < inputs && reason.empty())
    {
      // VTK normalises each texture by the array's finite range; bins are in data units.
      int cellFlag = 0;
      vtkDataArray* scalars = vtkAbstractMapper::GetScalars(this->GetTransformedInput(port),
        this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
      double data[2];
      scalars->GetFiniteRange(data, 0);
      double range[2];
      if (dualvis::ResolveHistogramRange(this->AutomaticHistogramRanges[port],
            this->HistogramRanges[port], data, range) == dualvis::RangeStatus::Invalid)
      {
        reason = "the histogram range of input " + std::to_string(port) + " is empty";
        range[0] = 0.0;
        range[1] = 1.0;
      }
      const double binsPerUnit = this->NumberOfBins / (range[1] - range[0]);
      map[0] = static_cast<float>((data[1] - data[0]) * binsPerUnit);
      map[1] = static_cast<float>((data[0] - range[0]) * binsPerUnit);
      internal.Modalities.push_back({ internal.ModalityNames[port],
        dualvis::HistogramBinning(range[0], range[1], this->NumberOfBins),
        dualvis::VisibilityHistogram(this->NumberOfBins) });
    }
    uniforms->SetUniform2f(port == 0 ? "dvBinMap0" : "dvBinMap1", map);
  }
  uniforms->SetUniformi("dvROIEnabled", this->ROIEnabled ? 1 : 0);
  const float roiMin[3] = { static_cast<float>(this->ROIBounds[0]),
    static_cast<float>(this->ROIBounds[2]), static_cast<float>(this->ROIBounds[4]) };
  const float roiMax[3] = { static_cast<float>(this->ROIBounds[1]),
    static_cast<float>(this->ROIBounds[3]), static_cast<float>(this->ROIBounds[5]) };
  uniforms->SetUniform3f("dvROIMin", roiMin);
  uniforms->SetUniform3f("dvROIMax", roiMax);
  vtkNew<vtkMatrix4x4> worldToBox;
  if (this->ROIMatrix)
  {
    vtkMatrix4x4::Invert(this->ROIMatrix, worldToBox);
  }
  worldToBox->Transpose(); // vtkUniforms uploads row-major elements; GLSL reads columns
  uniforms->SetUniformMatrix("dvWorldToBox", worldToBox);
  return reason;
}

void vtkDualVisibilityVolumeMapper::FillTable(const std::vector<std::uint32_t>& words, int inputs)
{
  Internals& internal = *this->Internal;
  internal.Table->Initialize();
  std::fill_n(internal.Totals, MaximumInputs, 0.0);
  for (std::size_t m = 0; m < internal.Modalities.size() && static_cast<int>(m) < inputs; ++m)
  {
    for (int b = 0; b < this->NumberOfBins; ++b)
    {
      const std::size_t w = 2 * (m * this->NumberOfBins + b);
      const std::uint64_t sum =
        static_cast<std::uint64_t>(words[w]) | (static_cast<std::uint64_t>(words[w + 1]) << 32);
      internal.Modalities[m].Histogram.AddFixedPoint(b, sum);
    }
    internal.Totals[m] = internal.Modalities[m].Histogram.GetTotal();
  }
  dualvis::FillHistogramTable(internal.Modalities, internal.Table);
}

void vtkDualVisibilityVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& internal = *this->Internal;
  internal.ReachedGPURender = true;
  auto* multi = vtkMultiVolume::SafeDownCast(vol);
  int inputs = 0;
  while (inputs < MaximumInputs && inputs < this->GetNumberOfInputPorts() &&
    this->GetNumberOfInputConnections(inputs) > 0 && this->GetTransformedInput(inputs))
  {
    ++inputs;
  }
  const bool multiMode = multi && inputs > 1;
  // The shader property VTK reads is the one of the prop being rendered (in multi-volume
  // mode the vtkMultiVolume's own); the final shader is checked below in any case.
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();

  if (ren->GetSelector())
  {
    // A picking pass: what it draws is not what the user sees; keep the last histograms.
    if (internal.HookedProperty)
    {
      internal.HookedProperty->GetFragmentCustomUniforms()->SetUniformi("dvAccumulate", 0);
    }
    this->Superclass::GPURender(ren, vol);
    return;
  }

  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  renWin->MakeCurrent();
  if (multiMode)
  {
    this->RefreshMultiVolumeBounds(multi);
  }

  // --- Can the histograms be right for this render? Which hooks does it need? --------------
  const bool supported = GLEW_VERSION_4_3 || GLEW_ARB_shader_storage_buffer_object;
  std::string reason =
    this->ComputeHistograms ? this->FindInvalidReason(vol, multiMode, inputs) : "";
  dualvis::ShaderHookLayout layout;
  layout.Inputs = std::max(inputs, 1);
  layout.MultiVolume = multiMode;
  layout.Histograms = this->ComputeHistograms && supported;
  if (internal.HookedProperty &&
    (internal.HookedProperty != shaderProperty || internal.HookedLayout != layout))
  {
    dualvis::ShaderHooks::Remove(internal.HookedProperty);
    internal.HookedProperty = nullptr;
  }
  if (!internal.HookedProperty)
  {
    dualvis::ShaderHooks::Install(shaderProperty, layout);
    internal.HookedProperty = shaderProperty;
    internal.HookedLayout = layout;
  }

  // --- Uniforms, and the buffer bound at block binding 0 -----------------------------------
  const std::size_t words = 2 * static_cast<std::size_t>(MaximumInputs) * this->NumberOfBins;
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  bool prepared = false;
  if (layout.Histograms)
  {
    // Every uniform is set on every render: VTK declares custom uniforms from what is set.
    const std::string binning =
      this->SetHistogramUniforms(shaderProperty, reason.empty() ? inputs : 0);
    reason = reason.empty() ? binning : reason;
    if (reason.empty())
    {
      reason = internal.Buffer.Prepare(renWin, words);
      prepared = true;
    }
    uniforms->SetUniformi("dvAccumulate", reason.empty() ? 1 : 0);
  }
  {
    // One fragment per pixel: multisampling would run the ray caster on edge pixels twice.
    vtkOpenGLState* state = renWin->GetState();
    vtkOpenGLState::ScopedglEnableDisable multisample(state, GL_MULTISAMPLE);
    state->vtkglDisable(GL_MULTISAMPLE);
    this->Superclass::GPURender(ren, vol);
  }

  // --- Did every hook land in the shader VTK compiled? --------------------------------------
  std::string hookProblem;
  vtkShaderProgram* program = renWin->GetShaderCache()->GetLastShaderBound();
  const std::string source = program && program->GetFragmentShader()
    ? program->GetFragmentShader()->GetSource()
    : std::string();
  if (!dualvis::ShaderHooks::IsRayCastShader(source))
  {
    hookProblem = "the ray-cast shader VTK used could not be read to check our hooks";
  }
  else
  {
    hookProblem = dualvis::ShaderHooks::Verify(source, layout);
  }
  if (!this->ComputeHistograms)
  {
    if (!hookProblem.empty() && internal.Warned.insert(hookProblem).second)
    {
      vtkWarningMacro(<< "Inputs may be drawn beyond their bounds: " << hookProblem << ".");
    }
    return;
  }

  // --- Read back -----------------------------------------------------------------------------
  if (reason.empty())
  {
    reason = hookProblem;
  }
  if (prepared)
  {
    // Read back (which also unbinds) even when the result is not used.
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::uint32_t> words32;
    const std::string error = internal.Buffer.ReadBack(words32);
    this->LastReadBackSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    reason = reason.empty() ? error : reason;
    if (reason.empty())
    {
      this->FillTable(words32, inputs);
    }
  }
  if (reason.empty())
  {
    this->HistogramsValid = true;
    this->InvalidReason.clear();
  }
  else
  {
    this->SetInvalid(reason);
  }
  this->InvokeEvent(HistogramsUpdatedEvent, internal.Table.Get());
}

void vtkDualVisibilityVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeHistograms: " << (this->ComputeHistograms ? "On" : "Off") << "\n";
  os << indent << "NumberOfBins: " << this->NumberOfBins << "\n";
  for (int port = 0; port < MaximumInputs; ++port)
  {
    os << indent << "Input " << port << " (" << this->Internal->ModalityNames[port]
       << "): histogram range ";
    if (this->AutomaticHistogramRanges[port])
    {
      os << "automatic\n";
    }
    else
    {
      os << this->HistogramRanges[port][0] << " to " << this->HistogramRanges[port][1] << "\n";
    }
  }
  os << indent << "ROIEnabled: " << (this->ROIEnabled ? "On" : "Off") << "\n";
  os << indent << "ROIBounds: " << this->ROIBounds[0] << " " << this->ROIBounds[1] << " "
     << this->ROIBounds[2] << " " << this->ROIBounds[3] << " " << this->ROIBounds[4] << " "
     << this->ROIBounds[5] << "\n";
  os << indent << "ROIMatrix: " << this->ROIMatrix << "\n";
  os << indent << "HistogramsValid: " << (this->HistogramsValid ? "yes" : "no") << "\n";
  if (!this->HistogramsValid)
  {
    os << indent << "InvalidReason: " << this->InvalidReason << "\n";
  }
}
