// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisShaderHooks.h"

#include "vtkDualVisibilityAccumulate.h"
#include "vtkDualVisibilityDeclarations.h"
#include "vtkDualVisibilityLabelDeclarations.h"
#include "vtkDualVisibilityLabelRayInit.h"
#include "vtkDualVisibilityLabelSlot.h"
#include "vtkDualVisibilityPointBounds.h"
#include "vtkDualVisibilityRayInit.h"
#include "vtkDualVisibilityScreenDeclarations.h"
#include "vtkDualVisibilityScreenExit.h"
#include "vtkDualVisibilityScreenPiece.h"
#include "vtkDualVisibilityScreenRayInit.h"
#include "vtkDualVisibilitySkipDeclarations.h"
#include "vtkDualVisibilitySkipExit.h"
#include "vtkDualVisibilitySkipRayInit.h"
#include "vtkDualVisibilitySkipStep.h"

#include <vtkShaderProperty.h>

namespace dualvis
{
namespace
{
constexpr int MaximumInputs = 2;

// VTK 9.2's text (vtkVolumeShaderComposer.h), read from the generated shader.
// The line composited for every sample, once per input (ShadingSingleInput/MultipleInputs).
const std::string CompositingLine =
  "g_fragColor = (1.0f - g_fragColor.a) * g_srcColor + g_fragColor;";
// Multi-volume mode: where input i's texture position is computed (k = i + 1) ...
std::string TexturePositionStart(int input)
{
  return "texPos = (in_cellToPoint[" + std::to_string(input + 1) + "]";
}
// ... and the range test that follows it, the same for every input.
const std::string TextureRangeTest = "if ((all(lessThanEqual(texPos, vec3(1.0))) &&\n"
                                     "        all(greaterThanEqual(texPos, vec3(0.0)))))";

const std::string SystemTag = "//VTK::System::Dec";
const std::string MatricesTag = "//VTK::Matrices::Init";
const std::string BoundsTest = "if (dvInsidePointBounds(texPos))";
const std::string AccumulateMarker = "if (dvAccumulate != 0)";
const std::string LabelSlotMarker = "//DualVisibility::LabelSlot";
const std::string LabelSampler = "uniform usampler3D dvLabelMap;";

std::string Replaced(std::string text, const std::string& what, const std::string& with)
{
  const std::size_t at = text.find(what);
  return at == std::string::npos ? text : text.replace(at, what.size(), with);
}

// Empty-space skipping: the end of VTK's ray set-up (after clipping has moved the ray's start
// and end), the top of its ray loop, and the end of the shader.
const std::string RayInitEndLine = "g_jitterValue = jitterValue;";
const std::string RayLoopStart = "while (!g_exit)\n  {";
const std::string PickingExitTag = "//VTK::Picking::Exit";
// Several MPI ranks: after VTK's fragment output, where g_fragColor.a is the ray's final alpha.
const std::string RenderToImageExitTag = "//VTK::RenderToImage::Exit";
// VTK 9.2's loop text that the skip reproduces (the advance and both stop tests, raycasterfs
// and the Terminate::Impl text): if VTK's loop changes, skipping must not run.
const std::string VTKLoopText[] = { "g_dataPos += g_dirStep;",
  "any(greaterThan(max(g_dirStep, vec3(0.0))*(g_dataPos - in_texMax[0]),vec3(0.0)))",
  "any(greaterThan(min(g_dirStep, vec3(0.0))*(g_dataPos - in_texMin[0]),vec3(0.0)))",
  "g_currentT >= g_terminatePointMax)", "++g_currentT;" };

// Input i's point bounds in texture coordinates: in_cellToPoint maps [0, 1] over the point
// bounds to texel coordinates (a scale and a shift per axis).
std::string SelectInput(int input)
{
  const std::string k = std::to_string(input + 1);
  return "g_dvVolume = " + std::to_string(input) + "; g_dvTexelMin = in_cellToPoint[" + k +
    "][3].xyz;\n      g_dvTexelMax = g_dvTexelMin + vec3(in_cellToPoint[" + k +
    "][0][0], in_cellToPoint[" + k + "][1][1], in_cellToPoint[" + k + "][2][2]);\n      ";
}

std::size_t Count(const std::string& text, const std::string& what)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
  {
    ++n;
  }
  return n;
}
} // namespace

void ShaderHooks::Install(vtkShaderProperty* property, const ShaderHookLayout& layout)
{
  std::string declarations = SystemTag + "\n";
  if (layout.Histograms)
  {
    // The extension must follow #version directly, before any declaration.
    declarations += "#extension GL_ARB_shader_storage_buffer_object : require\n";
    if (layout.Labels)
    {
      declarations += "#extension GL_ARB_shading_language_420pack : require\n";
    }
    declarations += vtkDualVisibilityDeclarations;
    if (layout.Distributed)
    {
      declarations += vtkDualVisibilityScreenDeclarations;
    }
    if (layout.Labels)
    {
      declarations += Replaced(vtkDualVisibilityLabelDeclarations, LabelSampler,
        "layout(binding = " + std::to_string(layout.LabelUnit) + ") " + LabelSampler);
    }
  }
  if (layout.Skipping)
  {
    if (!layout.Histograms)
    {
      declarations += "#extension GL_ARB_shader_storage_buffer_object : require\n";
    }
    declarations += vtkDualVisibilitySkipDeclarations;
  }
  declarations += vtkDualVisibilityPointBounds;
  property->AddFragmentShaderReplacement(SystemTag, false, declarations, false);
  if (layout.Histograms)
  {
    std::string rayInit = vtkDualVisibilityRayInit;
    std::string accumulate = vtkDualVisibilityAccumulate;
    if (layout.Labels)
    {
      rayInit += vtkDualVisibilityLabelRayInit;
      accumulate = Replaced(accumulate, LabelSlotMarker, vtkDualVisibilityLabelSlot);
    }
    if (layout.Distributed)
    {
      rayInit += vtkDualVisibilityScreenRayInit;
      accumulate = vtkDualVisibilityScreenPiece + accumulate;
      property->AddFragmentShaderReplacement(RenderToImageExitTag, false,
        std::string(vtkDualVisibilityScreenExit) + RenderToImageExitTag, false);
    }
    property->AddFragmentShaderReplacement(MatricesTag, false, rayInit, false);
    property->AddFragmentShaderReplacement(
      CompositingLine, false, accumulate + CompositingLine, true);
  }
  if (layout.MultiVolume)
  {
    for (int i = 0; i < layout.Inputs; ++i)
    {
      property->AddFragmentShaderReplacement(
        TexturePositionStart(i), false, SelectInput(i) + TexturePositionStart(i), false);
    }
    property->AddFragmentShaderReplacement(TextureRangeTest, false, BoundsTest, true);
  }
  if (layout.Skipping)
  {
    property->AddFragmentShaderReplacement(RayInitEndLine, false,
      RayInitEndLine + "\n" + std::string(vtkDualVisibilitySkipRayInit), false);
    property->AddFragmentShaderReplacement(
      RayLoopStart, false, RayLoopStart + "\n" + std::string(vtkDualVisibilitySkipStep), false);
    property->AddFragmentShaderReplacement(
      PickingExitTag, false, std::string(vtkDualVisibilitySkipExit) + PickingExitTag, false);
  }
}

void ShaderHooks::Remove(vtkShaderProperty* property)
{
  property->ClearFragmentShaderReplacement(SystemTag, false);
  property->ClearFragmentShaderReplacement(MatricesTag, false);
  property->ClearFragmentShaderReplacement(CompositingLine, false);
  property->ClearFragmentShaderReplacement(TextureRangeTest, false);
  property->ClearFragmentShaderReplacement(RayInitEndLine, false);
  property->ClearFragmentShaderReplacement(RayLoopStart, false);
  property->ClearFragmentShaderReplacement(PickingExitTag, false);
  property->ClearFragmentShaderReplacement(RenderToImageExitTag, false);
  for (int i = 0; i < MaximumInputs; ++i)
  {
    property->ClearFragmentShaderReplacement(TexturePositionStart(i), false);
  }
}

bool ShaderHooks::IsRayCastShader(const std::string& source)
{
  return source.find("castRay") != std::string::npos &&
    source.find("in_volume") != std::string::npos;
}

std::string ShaderHooks::Verify(const std::string& source, const ShaderHookLayout& layout)
{
  const std::size_t inputs = static_cast<std::size_t>(layout.Inputs);
  if (source.find("bool dvInsidePointBounds(") == std::string::npos ||
    (layout.Histograms && source.find("buffer DualVisibilityHistograms") == std::string::npos))
  {
    return "the declarations hook (" + SystemTag + ") is not in VTK's ray-cast shader";
  }
  if (layout.Histograms)
  {
    if (source.find("g_dvTexToBox = dvWorldToBox") == std::string::npos)
    {
      return "the ray-start hook (" + MatricesTag + ") is not in VTK's ray-cast shader";
    }
    const std::size_t accumulations = Count(source, AccumulateMarker);
    if (accumulations != inputs)
    {
      return "the compositing hook (VTK's line '" + CompositingLine + "') was found " +
        std::to_string(accumulations) + " times in VTK's ray-cast shader, expected " +
        std::to_string(inputs);
    }
    if (layout.Labels &&
      (Count(source, "g_dvTexToLabel = dvWorldToLabel") != 1 ||
        Count(source, "texelFetch(dvLabelMap") != inputs))
    {
      return "the label-map hooks (ray start and lookup) are not in VTK's ray-cast shader";
    }
  }
  if (layout.Histograms && layout.Distributed &&
    (source.find("buffer DualVisibilityScreen") == std::string::npos ||
      Count(source, "g_dvFront = g_dvPixel >= 0 ? dvScreen[g_dvPixel]") != 1 ||
      Count(source, "dvScreen[g_dvPixel] = g_fragColor.a;") != 1 ||
      Count(source, "greaterThanEqual(dvWorld, dvPieceMax)") != inputs))
  {
    return "a hook of several MPI ranks (the screen buffer, VTK's '" + MatricesTag + "' or '" +
      RenderToImageExitTag + "') is not in VTK's ray-cast shader";
  }
  if (layout.MultiVolume)
  {
    for (int i = 0; i < layout.Inputs; ++i)
    {
      if (source.find("g_dvVolume = " + std::to_string(i) + "; g_dvTexelMin") == std::string::npos)
      {
        return "the input hook of input " + std::to_string(i) + " (VTK's '" +
          TexturePositionStart(i) + "') is not in VTK's ray-cast shader";
      }
    }
    if (Count(source, BoundsTest) != inputs)
    {
      return "the point-bounds hook (VTK's texture range test) is not in VTK's ray-cast shader "
             "for every input";
    }
  }
  if (layout.Skipping)
  {
    for (const std::string& text : VTKLoopText)
    {
      if (source.find(text) == std::string::npos)
      {
        return "empty-space skipping: VTK's ray loop no longer reads '" + text + "'";
      }
    }
    if (source.find("buffer DualVisibilityOccupancy") == std::string::npos ||
      Count(source, "g_dvTexToOcc = dvWorldToOcc") != 1 ||
      Count(source, "dvStepsInCell(dvCell, dvOccDims, dvEmpty)") != 1 ||
      Count(source, "atomicAdd(dvOccupancy[0], g_dvSkipped)") != 1)
    {
      return "an empty-space skipping hook (VTK's '" + RayInitEndLine + "', '" + RayLoopStart +
        "' or '" + PickingExitTag + "') is not in VTK's ray-cast shader";
    }
  }
  return "";
}

} // namespace dualvis
