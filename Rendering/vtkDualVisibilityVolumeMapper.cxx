#include "vtkDualVisibilityVolumeMapper.h"

#include "dualvis/VisibilityMath.h"
#include "dualvisHistogramTable.h"
#include "vtkDualVisibilityAccumulate.h"
#include "vtkDualVisibilityDeclarations.h"
#include "vtkDualVisibilityRayInit.h"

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
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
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
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDualVisibilityVolumeMapper);
vtkCxxSetObjectMacro(vtkDualVisibilityVolumeMapper, ROIMatrix, vtkMatrix4x4);

namespace
{
constexpr int MaximumInputs = 2;

// The line VTK's composer writes for every composited sample, in single- and multi-volume
// composite mode (vtkVolumeShaderComposer.h, ShadingSingleInput / ShadingMultipleInputs).
const std::string CompositingLine =
  "g_fragColor = (1.0f - g_fragColor.a) * g_srcColor + g_fragColor;";

// Multi-volume mode samples each input on its own line; the tag tells which one is current.
std::string SamplingLine(int input)
{
  return "vec4 scalar = texture3D(in_volume[" + std::to_string(input) + "], texPos);";
}
} // namespace

namespace
{
bool HasFiniteValuesOnly(vtkDataArray* array);
}

struct vtkDualVisibilityVolumeMapper::Internals
{
  std::string ModalityNames[MaximumInputs] = { "CT", "PET" };
  vtkNew<vtkTable> Table;
  double Totals[MaximumInputs] = { 0.0, 0.0 };
  GLuint Buffer = 0;
  std::size_t BufferWords = 0;
  vtkWeakPointer<vtkShaderProperty> HookedProperty; // where our shader code is installed
  std::set<std::string> Warned;                     // reasons warned about once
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
  if (this->Internal->Buffer)
  {
    if (auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(window))
    {
      renWin->MakeCurrent();
      glDeleteBuffers(1, &this->Internal->Buffer);
    }
    this->Internal->Buffer = 0;
    this->Internal->BufferWords = 0;
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

namespace
{
// Installs or removes our shader code on the shader property VTK uses for this render.
void InstallShaderHooks(vtkShaderProperty* property, bool multiVolume)
{
  property->AddFragmentShaderReplacement(
    "//VTK::System::Dec", false, vtkDualVisibilityDeclarations, false);
  property->AddFragmentShaderReplacement(
    "//VTK::Matrices::Init", false, vtkDualVisibilityRayInit, false);
  property->AddFragmentShaderReplacement(
    CompositingLine, false, std::string(vtkDualVisibilityAccumulate) + CompositingLine, true);
  if (multiVolume)
  {
    for (int i = 0; i < MaximumInputs; ++i)
    {
      property->AddFragmentShaderReplacement(SamplingLine(i), false,
        SamplingLine(i) + " g_dvVolume = " + std::to_string(i) + ";", false);
    }
  }
}

void RemoveShaderHooks(vtkShaderProperty* property)
{
  property->ClearFragmentShaderReplacement("//VTK::System::Dec", false);
  property->ClearFragmentShaderReplacement("//VTK::Matrices::Init", false);
  property->ClearFragmentShaderReplacement(CompositingLine, false);
  for (int i = 0; i < MaximumInputs; ++i)
  {
    property->ClearFragmentShaderReplacement(SamplingLine(i), false);
  }
}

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

void vtkDualVisibilityVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& internal = *this->Internal;
  auto* multi = vtkMultiVolume::SafeDownCast(vol);
  const bool multiMode = multi && this->GetInputCount() > 1;
  // The prop whose shader property VTK reads (vtkOpenGLGPUVolumeRayCastMapper::BuildShader).
  vtkVolume* active = multiMode ? vol : (multi ? multi->GetVolume(0) : vol);
  vtkShaderProperty* shaderProperty = active ? active->GetShaderProperty() : nullptr;

  if (internal.HookedProperty && internal.HookedProperty != shaderProperty)
  {
    RemoveShaderHooks(internal.HookedProperty);
    internal.HookedProperty = nullptr;
  }
  if (!this->ComputeHistograms || !shaderProperty)
  {
    if (internal.HookedProperty)
    {
      RemoveShaderHooks(internal.HookedProperty);
      internal.HookedProperty = nullptr;
    }
    this->Superclass::GPURender(ren, vol);
    return;
  }
  if (ren->GetSelector())
  {
    // A picking pass: what it draws is not what the user sees; keep the last histograms.
    shaderProperty->GetFragmentCustomUniforms()->SetUniformi("dvAccumulate", 0);
    this->Superclass::GPURender(ren, vol);
    return;
  }

  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  renWin->MakeCurrent();
  if (multiMode)
  {
    this->RefreshMultiVolumeBounds(multi);
  }

  // --- Can the histograms be right for this render? ----------------------------------------
  // Without SSBOs our shader code would not even compile: it is not installed then.
  const bool supported = GLEW_VERSION_4_3 || GLEW_ARB_shader_storage_buffer_object;
  std::string reason =
    supported ? "" : "this OpenGL context lacks OpenGL 4.3 / GL_ARB_shader_storage_buffer_object";
  const int inputs = multiMode ? MaximumInputs : 1;
  std::vector<vtkDataArray*> scalars(inputs, nullptr);
  for (int port = 0; port < inputs && reason.empty(); ++port)
  {
    vtkDataSet* input = this->GetTransformedInput(port);
    int cellFlag = 0;
    scalars[port] = input ? vtkAbstractMapper::GetScalars(input, this->ScalarMode,
                              this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag)
                          : nullptr;
    if (!scalars[port])
    {
      reason = "input " + std::to_string(port) + " has no scalars to render";
    }
    else if (scalars[port]->GetNumberOfComponents() != 1)
    {
      reason = "input " + std::to_string(port) + " has " +
        std::to_string(scalars[port]->GetNumberOfComponents()) +
        " components; histograms need single-component scalars";
    }
    else if (!internal.IsFinite(port, scalars[port]))
    {
      reason = "input " + std::to_string(port) +
        " holds NaN or infinite values, which the GPU samples undefined; replace them first";
    }
  }
  if (!reason.empty())
  {
    // already known
  }
  else if (multiMode &&
    multi->GetVolume(0)->GetProperty()->HasGradientOpacity() !=
      multi->GetVolume(1)->GetProperty()->HasGradientOpacity())
  {
    reason = "VTK's multi-volume path draws nothing when only one volume has gradient opacity";
  }
  else if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    reason = "visibility needs composite blending (the blend mode is not composite)";
  }
  else if (this->ImageSampleDistance != 1.0f)
  {
    reason = "ImageSampleDistance is not 1: fewer rays are cast than pixels drawn";
  }
  else if (this->UseDepthPass)
  {
    reason = "the depth pass starts rays at an isosurface, not at the volume";
  }
  else if (multiMode && this->Cropping)
  {
    reason = "cropping is not supported by VTK's multi-volume path (it renders nothing); "
             "use clipping planes";
  }
  else if (vol->GetPropertyKeys() &&
    vol->GetPropertyKeys()->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    reason = "volumetric depth peeling (translucent geometry) splits rays over several passes";
  }

  if (!supported)
  {
    if (internal.HookedProperty)
    {
      RemoveShaderHooks(internal.HookedProperty);
      internal.HookedProperty = nullptr;
    }
  }
  else if (!internal.HookedProperty)
  {
    InstallShaderHooks(shaderProperty, multiMode);
    internal.HookedProperty = shaderProperty;
  }

  // --- Uniforms: binning, ROI ------------------------------------------------------------
  std::vector<dualvis::ModalityHistogram> modalities;
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  if (supported)
  {
    uniforms->SetUniformi("dvAccumulate", reason.empty() ? 1 : 0);
    uniforms->SetUniformi("dvNumberOfBins", this->NumberOfBins);
    uniforms->SetUniformf("dvFixedPointScale", static_cast<float>(dualvis::FixedPointScale));
    for (int port = 0; port < MaximumInputs; ++port)
    {
      float map[2] = { 0.0f, 0.0f };
      if (port < inputs && reason.empty())
      {
        // VTK normalises each texture by the array's finite range; bins are in data units.
        double data[2];
        scalars[port]->GetFiniteRange(data, 0);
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
        modalities.push_back({ internal.ModalityNames[port],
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
    if (!reason.empty())
    {
      uniforms->SetUniformi("dvAccumulate", 0);
    }
  }

  // --- Render with the histogram buffer bound at block binding 0 --------------------------
  const std::size_t words = 2 * static_cast<std::size_t>(MaximumInputs) * this->NumberOfBins;
  if (supported && reason.empty())
  {
    if (!internal.Buffer)
    {
      glGenBuffers(1, &internal.Buffer);
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, internal.Buffer);
    const std::vector<GLuint> zeros(words, 0u);
    if (internal.BufferWords != words)
    {
      glBufferData(GL_SHADER_STORAGE_BUFFER, words * sizeof(GLuint), zeros.data(), GL_DYNAMIC_READ);
      internal.BufferWords = words;
    }
    else
    {
      glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, words * sizeof(GLuint), zeros.data());
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, internal.Buffer);
  }
  {
    // One fragment per pixel: multisampling would run the ray caster on edge pixels twice.
    vtkOpenGLState* state = renWin->GetState();
    vtkOpenGLState::ScopedglEnableDisable multisample(state, GL_MULTISAMPLE);
    state->vtkglDisable(GL_MULTISAMPLE);
    this->Superclass::GPURender(ren, vol);
  }

  // --- Read back -----------------------------------------------------------------------------
  internal.Table->Initialize();
  std::fill_n(internal.Totals, MaximumInputs, 0.0);
  this->HistogramsValid = supported && reason.empty();
  this->InvalidReason = reason;
  if (this->HistogramsValid)
  {
    const auto start = std::chrono::steady_clock::now();
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<GLuint> words32(words);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, internal.Buffer);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, words * sizeof(GLuint), words32.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    for (std::size_t m = 0; m < modalities.size(); ++m)
    {
      for (int b = 0; b < this->NumberOfBins; ++b)
      {
        const std::size_t w = 2 * (m * this->NumberOfBins + b);
        const std::uint64_t sum = static_cast<std::uint64_t>(words32[w]) |
          (static_cast<std::uint64_t>(words32[w + 1]) << 32);
        modalities[m].Histogram.AddFixedPoint(b, sum);
      }
      internal.Totals[m] = modalities[m].Histogram.GetTotal();
    }
    dualvis::FillHistogramTable(modalities, internal.Table);
    this->LastReadBackSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  else
  {
    if (internal.Warned.insert(reason).second)
    {
      vtkWarningMacro(<< "Visibility histograms are invalid: " << reason << ".");
    }
    vtkNew<vtkStringArray> why;
    why->SetName("InvalidReason");
    why->InsertNextValue(reason);
    internal.Table->GetFieldData()->AddArray(why);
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
