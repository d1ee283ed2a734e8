// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Private to DualVisibility::Rendering: the label map's slots as an unsigned-integer 3D
// texture (GL_R8UI, nearest, never filtered), one per render window, uploaded when the label
// map changes and bound at a fixed texture unit for the draw (the shader's sampler names that
// unit in a layout qualifier: VTK's custom uniforms cannot set a sampler).
#ifndef dualvisLabelTexture_h
#define dualvisLabelTexture_h

#include <vtkType.h>
#include <vtkWeakPointer.h>

#include <cstdint>
#include <list>
#include <string>

class vtkOpenGLRenderWindow;
class vtkWindow;

namespace dualvis
{

class LabelTexture
{
public:
  LabelTexture() = default;
  ~LabelTexture();
  LabelTexture(const LabelTexture&) = delete;
  LabelTexture& operator=(const LabelTexture&) = delete;

  /// The texture unit the shader samples the label map from in @a window: its last one.
  static int UnitFor(vtkOpenGLRenderWindow* window);

  /// In @a window's (current) context: uploads @a slots (dims[0] x dims[1] x dims[2], x
  /// fastest) unless @a version was uploaded there already, and binds it at @a unit, which is
  /// reserved from VTK's texture unit manager until Unbind. "" or why not.
  std::string Bind(vtkOpenGLRenderWindow* window, int unit, const std::uint8_t* slots,
    const int dims[3], vtkMTimeType version);
  /// Unbinds after the draw and gives the unit back.
  void Unbind();
  void Release(vtkWindow* window);

private:
  struct WindowTexture
  {
    vtkWeakPointer<vtkOpenGLRenderWindow> Window;
    unsigned int Name = 0;
    vtkMTimeType Version = 0;
  };
  std::list<WindowTexture> Textures;
  vtkOpenGLRenderWindow* BoundWindow = nullptr;
  int BoundUnit = -1;
};

} // namespace dualvis

#endif
