// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Private to DualVisibility::Rendering: empty-space skipping and tight ray bounds for
// vtkDualVisibilityVolumeMapper (issue 9), the CPU side. The shader side is
// glsl/vtkDualVisibilitySkip*.glsl; dualvisShaderHooks installs and verifies it.
//
// - Per input, a block table: min and max scalar over blocks of BlockSize^3 points, each
//   grown by one point on every side, so that every trilinear read from a position inside the
//   block (or up to a point beyond it) is within [min, max]. Rebuilt when the data changes.
// - Per render, from the current scalar opacity functions: a block is visible unless every
//   entry of VTK's opacity lookup table that the shader could read for a value in [min, max]
//   is exactly 0 (the same table VTK uploads: vtkPiecewiseFunction::GetTable over the same
//   range and width; linear texture filtering reads two neighbouring entries, two more are
//   taken on each side for rounding). Opacity correction keeps 0 at 0; gradient opacity only
//   multiplies it.
// - An occupancy grid in the ray's own frame: one input, the blocks themselves (in the
//   input's point index space); two inputs (vtkMultiVolume), a grid over the union of their
//   world bounds where a cell is empty only if no input can be visible in it (each input's
//   trilinear reads of the cell, half a point of margin, mapped to its blocks).
// Zero-opacity samples add nothing to the image or the histograms, so skipping them in whole
// steps changes neither, bit for bit.
#ifndef dualvisEmptySpace_h
#define dualvisEmptySpace_h

#include <vtkType.h>
#include <vtkWeakPointer.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <list>
#include <string>
#include <vector>

class vtkDataArray;
class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLGPUVolumeRayCastMapper;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkUniforms;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;

namespace dualvis
{

/// Min/max scalar per block of points, each block grown by one point on every side.
struct ScalarBlockTable
{
  static constexpr int BlockSize = 8;
  int PointDims[3] = { 0, 0, 0 };
  int Blocks[3] = { 0, 0, 0 };
  std::vector<double> Min, Max; ///< per block, x fastest
  bool Finite = true;           ///< false if a NaN or infinite value was seen

  void Build(const int dims[3], vtkDataArray* scalars);
  std::size_t GetNumberOfBlocks() const { return this->Min.size(); }
  std::size_t GetMemoryBytes() const { return 2 * sizeof(double) * this->Min.size(); }
};

/// Which table entries VTK's opacity texture holds: the width VTK 9.2 chooses
/// (vtkOpenGLVolumeLookupTable) and whether an entry range is all zero.
class OpacityTableZeros
{
public:
  /// Builds the table as VTK does: GetTable(range, width) with the width VTK chooses.
  void Build(vtkPiecewiseFunction* opacity, const double range[2], int maxTextureSize);
  /// True when a sample whose (interpolated) scalar lies in [low, high] can have opacity > 0.
  bool CanBeVisible(double low, double high) const;
  int GetWidth() const { return this->Width; }
  const double* GetRange() const { return this->Range; }
  static int VTKTableWidth(
    vtkPiecewiseFunction* opacity, const double range[2], int maxTextureSize);

private:
  int Width = 0;
  double Range[2] = { 0.0, 1.0 };
  std::vector<int> NonZeroBefore; ///< prefix count of non-zero entries (Width + 1)
};

/// What one input contributes to a render.
struct EmptySpaceInput
{
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  vtkVolumeProperty* Property = nullptr;
  vtkMatrix4x4* VolumeMatrix = nullptr; ///< data to world (the input's vtkVolume matrix)
  bool NativeOpacityRange = false;      ///< the mapper's ScalarOpacityRangeType is NATIVE
};

class EmptySpaceSkipping
{
public:
  EmptySpaceSkipping() = default;
  /// Deletes the occupancy buffers of the windows still alive.
  ~EmptySpaceSkipping();
  EmptySpaceSkipping(const EmptySpaceSkipping&) = delete;
  EmptySpaceSkipping& operator=(const EmptySpaceSkipping&) = delete;

  /// For the render of @a vol by @a mapper (@a inputs connected; @a multiVolume: VTK's
  /// multi-volume shader), with @a window current: decides whether skipping can run, brings
  /// the tables and occupancy up to date, sets the uniforms and binds the buffer. Returns ""
  /// when skipping runs, or why not (then every step is marched; also in GetOffReason()).
  std::string Prepare(vtkGPUVolumeRayCastMapper* mapper, vtkVolume* vol,
    vtkOpenGLRenderWindow* window, vtkUniforms* uniforms, bool multiVolume, int inputs);
  const std::string& GetOffReason() const { return this->OffReason; }
  /// A render without skipping code: counters zero, @a reason says why.
  void SetOff(const std::string& reason);

  /// Brings the block tables and the occupancy up to date for this render. Returns "" when
  /// skipping can run, or why not (then the render marches every step).
  std::string Update(const std::vector<EmptySpaceInput>& inputs, int maxTextureSize);

  /// Sets the skipping uniforms (every render: VTK declares custom uniforms from what is set)
  /// and, when @a active, uploads the occupancy into @a window's buffer at shader storage
  /// binding 1 with zeroed counters. Returns "" or the OpenGL error.
  std::string Bind(vtkOpenGLRenderWindow* window, vtkUniforms* uniforms, bool active);
  /// After the draw: reads the counters back (when bound) and unbinds; then checks that the
  /// opacity tables VTK drew with are the ones the occupancy assumed (width and range). If
  /// not, returns why: that render may have skipped visible samples (its histograms are not
  /// to be trusted), and skipping stays off from the next render on. "" otherwise.
  std::string Finish(vtkOpenGLGPUVolumeRayCastMapper* mapper);
  void Release(vtkWindow* window);

  ///@{ Figures of the last Update / render.
  std::uint64_t SkippedSteps = 0;  ///< ray steps skipped (no texture reads)
  std::uint64_t TakenSteps = 0;    ///< ray steps sampled
  std::uint64_t EmptyRays = 0;     ///< rays that found nothing visible at their start
  double BlockTableSeconds = 0.0;  ///< last block-table build (all inputs rebuilt then)
  double OccupancySeconds = 0.0;   ///< last occupancy update (after a TF or matrix change)
  std::size_t BlockTableBytes = 0; ///< all inputs
  std::size_t OccupiedCells = 0;
  std::size_t Cells = 0;
  ///@}

private:
  struct InputState
  {
    vtkWeakPointer<vtkDataArray> Scalars;
    vtkMTimeType ScalarsTime = 0;
    vtkMTimeType ImageTime = 0;
    ScalarBlockTable Table;
    OpacityTableZeros Zeros;
    bool NativeRange = false;
  };
  struct WindowBuffer
  {
    vtkWeakPointer<vtkOpenGLRenderWindow> Window;
    unsigned int Name = 0;
    std::size_t Words = 0;
    std::size_t UploadedVersion = 0;
  };

  void BuildSingleGrid(const EmptySpaceInput& input, const std::vector<char>& visible);
  void BuildUnionGrid(
    const std::vector<EmptySpaceInput>& inputs, const std::vector<std::vector<char>>& visible);

  /// Why skipping cannot run for this render of this mapper ("" if it can); fills @a out.
  static std::string CollectInputs(vtkGPUVolumeRayCastMapper* mapper, vtkVolume* vol,
    bool multiVolume, int inputs, std::vector<EmptySpaceInput>& out);

  std::string OffReason = "no render yet";
  std::string Mismatch; ///< VTK's tables were not the assumed ones (then skipping stays off)
  bool Active = false;  ///< this render skips
  std::vector<InputState> States;
  std::vector<double> Signature; ///< what the occupancy was built from
  // The grid: cell coordinates = WorldToCell * world; bits x fastest.
  int CellDims[3] = { 1, 1, 1 };
  double WorldToCell[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  float BoxMin[3] = { 0, 0, 0 }, BoxMax[3] = { -1, -1, -1 }; ///< occupied cells, grown by one
  std::vector<std::uint32_t> Words;                          ///< 4 counter words, then bits
  std::size_t Version = 0;                                   ///< bumped when Words change
  std::list<WindowBuffer> Buffers;
  WindowBuffer* Current = nullptr;
};

} // namespace dualvis

#endif
