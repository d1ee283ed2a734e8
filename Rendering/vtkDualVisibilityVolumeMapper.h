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
 * Where the histograms cannot be right, they are marked invalid (GetHistogramsValid(),
 * GetInvalidReason(), an empty table with field data "InvalidReason") and a warning names the
 * reason once: no OpenGL 4.3 / GL_ARB_shader_storage_buffer_object, blend modes other than
 * composite, ImageSampleDistance other than 1, the depth pass, volumetric depth peeling (ray
 * segments over several passes), cropping in multi-volume mode (VTK renders nothing),
 * multi-component scalars, NaN or infinite scalars. Multisampling is turned off for this
 * mapper's draw (it would run the ray caster more than once on edge pixels). Hardware
 * selection (picking) passes leave the histograms as they were.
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

#include <memory>
#include <string>

class vtkMatrix4x4;
class vtkMultiVolume;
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
   * Number of bins of both histograms. Default 256.
   */
  vtkSetClampMacro(NumberOfBins, int, 1, 65536);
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

  vtkMTimeType GetMTime() override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkDualVisibilityVolumeMapper();
  ~vtkDualVisibilityVolumeMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;
  void RefreshMultiVolumeBounds(vtkMultiVolume* multi);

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
