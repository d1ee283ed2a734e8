// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDualVisibilityVolumeMapper
 * @brief   GPU ray casting of CT and PET together, with both visibility histograms
 *          accumulated in the same pass
 *
 * A vtkOpenGLGPUVolumeRayCastMapper whose ray-cast shader also adds, for every composited
 * sample, its visibility (opacity x accumulated transparency, DESIGN.md section 1) to its
 * modality's histogram bin. Port 0 is the first volume (CT), port 1 the second (PET). Render
 * two inputs through a vtkMultiVolume (one vtkVolume per port, each with its own property and
 * matrix; VTK composites them per sample in port order, so CT before PET as in the paper), or
 * one input through a plain vtkVolume (one histogram).
 *
 * The histograms count exactly what the image composites: the same samples, the same
 * opacity correction, gradient opacity and clip planes. Sums are 64-bit fixed point on the
 * GPU (units of 2^-24, dualvis::FixedPointBits; 32-bit atomics with a carry word), so the
 * same view gives bit-identical tables. After each render, GetHistogramTable() holds the
 * table of the contract in dualvisHistogramTable.h (the same as the CPU reference,
 * vtkDualVisibilityHistogramFilter), and HistogramsUpdatedEvent is fired.
 *
 * Region of interest: the standard mapper clipping planes (AddClippingPlane, at most 8) cut
 * what they remove from drawing and counting; the ROI cuboid (bounds in a box frame placed by
 * a box-to-world matrix) restricts counting only.
 *
 * With two inputs, each is composited only inside its own point bounds, as VTK composites a
 * single volume and as the CPU reference does (VTK 9.2's multi-volume path alone would
 * composite a coarse input up to half a voxel beyond its outermost points).
 *
 * A table is valid only for the render that made it: every render replaces it. Where the
 * histograms cannot be right, they are marked invalid (GetHistogramsValid(),
 * GetInvalidReason(), an empty table with field data "InvalidReason") and a warning names the
 * reason once: no OpenGL 4.3 / GL_ARB_shader_storage_buffer_object, blend modes other than
 * composite, ImageSampleDistance other than 1, the depth pass, volumetric depth peeling (ray
 * segments over several passes), cropping in multi-volume mode (VTK renders nothing),
 * more than 8 clipping planes, a singular ROI matrix, an input that is missing, empty, of an
 * unsupported type, multi-component or holds NaN or infinite values, a render VTK did not
 * draw, an OpenGL error on the histogram buffer, and any of our shader hooks missing from
 * VTK's final shader (each render checks the shader VTK compiled). A SampleDistance that is
 * not a positive number is refused: nothing is drawn (VTK would march for minutes).
 * Multisampling is turned off for this mapper's draw (it would run the ray caster more than
 * once on edge pixels). Hardware selection (picking) passes leave the histograms as they were.
 *
 * AutoAdjustSampleDistances is off by default here (VTK's default is on), so that the
 * histograms do not depend on frame timing; set SampleDistance instead.
 *
 * @sa vtkDualVisibilityHistogramFilter vtkMultiVolume
 */
#ifndef vtkDualVisibilityVolumeMapper_h
#define vtkDualVisibilityVolumeMapper_h

#include "DualVisibilityRenderingModule.h"
#include "vtkCommand.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkMatrix4x4;
class vtkMultiVolume;
class vtkShaderProperty;
class vtkTable;

class DUALVISIBILITYRENDERING_EXPORT vtkDualVisibilityVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkDualVisibilityVolumeMapper* New();
  vtkTypeMacro(vtkDualVisibilityVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fired after each render that accumulated histograms (valid or not).
  enum
  {
    HistogramsUpdatedEvent = vtkCommand::UserEvent + 4201
  };

  ///@{
  /**
   * Accumulate the histograms while rendering. Default on. Off removes the shader code, so
   * rendering costs what the stock mapper costs.
   */
  void SetComputeHistograms(bool compute);
  vtkGetMacro(ComputeHistograms, bool);
  vtkBooleanMacro(ComputeHistograms, bool);
  ///@}

  ///@{
  /**
   * Number of bins of both histograms, 1 to 65536. Default 256. A value outside is refused
   * with an error (the setting is kept).
   */
  void SetNumberOfBins(int bins);
  vtkGetMacro(NumberOfBins, int);
  ///@}

  ///@{
  /**
   * Histogram range of input @a port in data units; by default (automatic) the input's
   * finite scalar range. Setting one turns the automatic range off for that input; samples
   * outside count in the first or last bin.
   */
  void SetHistogramRange(int port, double low, double high);
  void GetHistogramRange(int port, double range[2]);
  void SetAutomaticHistogramRange(int port, bool automatic);
  bool GetAutomaticHistogramRange(int port);
  ///@}

  ///@{
  /**
   * Name of input @a port in the table's columns. Defaults "CT" and "PET".
   */
  void SetModalityName(int port, const char* name);
  const char* GetModalityName(int port);
  ///@}

  ///@{
  /**
   * The ROI cuboid restricts counting only. Off by default. Bounds (xmin, xmax, ymin, ymax,
   * zmin, zmax) in the box frame; the box-to-world matrix places it (identity if none).
   * Bounds with min > max are empty: nothing is counted.
   */
  vtkSetMacro(ROIEnabled, bool);
  vtkGetMacro(ROIEnabled, bool);
  vtkBooleanMacro(ROIEnabled, bool);
  vtkSetVector6Macro(ROIBounds, double);
  vtkGetVector6Macro(ROIBounds, double);
  virtual void SetROIMatrix(vtkMatrix4x4*);
  vtkGetObjectMacro(ROIMatrix, vtkMatrix4x4);
  ///@}

  ///@{
  /**
   * Results of the last render: the histogram table, whether it is valid and why not, the
   * totals, and the time spent reading the histograms back from the GPU.
   */
  vtkTable* GetHistogramTable();
  bool GetHistogramsValid() { return this->HistogramsValid; }
  const char* GetInvalidReason() { return this->InvalidReason.c_str(); }
  double GetTotalVisibility(int port);
  double GetLastReadBackSeconds() { return this->LastReadBackSeconds; }
  ///@}

  /// Checks what VTK cannot be trusted with, then renders; the table is replaced every time.
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  vtkMTimeType GetMTime() override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkDualVisibilityVolumeMapper();
  ~vtkDualVisibilityVolumeMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;
  void RefreshMultiVolumeBounds(vtkMultiVolume* multi);

  /// Why this render must not be drawn at all, or "".
  std::string FindRefusal(vtkVolume* vol);
  /// Why the histograms of the render about to be drawn cannot be right, or "".
  std::string FindInvalidReason(vtkVolume* vol, bool multiMode, int inputs);
  /// Binning and ROI uniforms; "" or why the histograms cannot be right.
  std::string SetHistogramUniforms(vtkShaderProperty* property, int inputs);
  /// The table and totals from the words read back from the histogram buffer.
  void FillTable(const std::vector<std::uint32_t>& words, int inputs);
  /// Marks the table invalid for @a reason, warns once.
  void SetInvalid(const std::string& reason);

  bool ComputeHistograms = true;
  int NumberOfBins = 256;
  double HistogramRanges[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  bool AutomaticHistogramRanges[2] = { true, true };
  bool ROIEnabled = false;
  double ROIBounds[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  vtkMatrix4x4* ROIMatrix = nullptr;
  bool HistogramsValid = false;
  std::string InvalidReason;
  double LastReadBackSeconds = 0.0;

private:
  vtkDualVisibilityVolumeMapper(const vtkDualVisibilityVolumeMapper&) = delete;
  void operator=(const vtkDualVisibilityVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
