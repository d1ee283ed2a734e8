// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// One modality's transfer functions as the CPU ray caster looks them up (no VTK): opacity and
// colour tabulated over the data range, linearly interpolated, the opacity already corrected
// for the step length (DESIGN.md section 1, as VTK's GPU opacity table is).
#ifndef dualvis_TransferFunctionTable_h
#define dualvis_TransferFunctionTable_h

#include "dualvis/VisibilityMath.h"

#include <algorithm>
#include <vector>

namespace dualvis
{

/// Size entries from GetLow() to GetHigh(): fill them with SetOpacity and SetColor (or
/// SetGray) from the transfer functions sampled there, then look scalars up. Scalars outside
/// the range take the first or last entry. Until a colour is set the colour is white.
class TransferFunctionTable
{
public:
  static constexpr int Size = 4096;

  /// Spans the data's finite range; constant data (high <= low) span [low, low + 1].
  void SetRange(const double range[2])
  {
    this->Low = range[0];
    this->High = range[1] > range[0] ? range[1] : range[0] + 1.0;
    this->Scale = (Size - 1) / (this->High - this->Low);
  }
  double GetLow() const { return this->Low; }
  double GetHigh() const { return this->High; }

  /// @a opacity: Size values of the opacity function from GetLow() to GetHigh(), for steps of
  /// @a unitDistance; stored corrected for steps of @a sampleDistance (CorrectOpacity).
  void SetOpacity(const double* opacity, double sampleDistance, double unitDistance)
  {
    this->Opacity.resize(Size);
    for (int i = 0; i < Size; ++i)
    {
      this->Opacity[i] =
        static_cast<float>(CorrectOpacity(opacity[i], sampleDistance, unitDistance));
    }
  }

  /// @a rgb: Size colour triples from GetLow() to GetHigh().
  void SetColor(const double* rgb) { std::copy_n(rgb, 3 * Size, this->Color.begin()); }

  /// @a gray: Size grey levels from GetLow() to GetHigh().
  void SetGray(const double* gray)
  {
    for (int i = 0; i < Size; ++i)
    {
      std::fill_n(this->Color.begin() + 3 * i, 3, static_cast<float>(gray[i]));
    }
  }

  /// Where @a scalar falls: between entries @a i and i + 1, at fraction @a f.
  void Locate(double scalar, int& i, double& f) const
  {
    const double x =
      std::min(std::max((scalar - this->Low) * this->Scale, 0.0), static_cast<double>(Size - 1));
    i = std::min(static_cast<int>(x), Size - 2);
    f = x - i;
  }

  /// The entries a scalar in [@a low, @a high] can read: @a first to @a last (Locate is
  /// monotone in the scalar, and a located position reads entries i and i + 1).
  void EntriesRead(double low, double high, int& first, int& last) const
  {
    double f;
    this->Locate(low, first, f);
    this->Locate(high, last, f);
    last += 1;
  }

  /// The corrected opacity entries (Size of them; all 0 until SetOpacity).
  const std::vector<float>& GetOpacities() const { return this->Opacity; }

  /// Corrected opacity at a located position.
  double OpacityAt(int i, double f) const
  {
    return this->Opacity[i] + f * (this->Opacity[i + 1] - this->Opacity[i]);
  }

  /// Colour at a located position.
  void ColorAt(int i, double f, double rgb[3]) const
  {
    for (int c = 0; c < 3; ++c)
    {
      const float a = this->Color[3 * i + c];
      rgb[c] = a + f * (this->Color[3 * (i + 1) + c] - a);
    }
  }

private:
  double Low = 0.0;
  double High = 1.0;
  double Scale = Size - 1; // entries per data unit
  std::vector<float> Opacity = std::vector<float>(Size, 0.0f);
  std::vector<float> Color = std::vector<float>(3 * Size, 1.0f); // rgb triples
};

} // namespace dualvis

#endif
