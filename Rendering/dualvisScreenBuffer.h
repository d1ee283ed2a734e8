// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Private to DualVisibility::Rendering: the screen buffer of distributed rendering (several MPI
// ranks, issue 13), one float per viewport pixel at shader storage block binding 2: the rank's
// alpha image written by its rays, or the transparency in front of its piece read by them.
// A buffer name means nothing in another OpenGL context, so each render window has its own.
#ifndef dualvisScreenBuffer_h
#define dualvisScreenBuffer_h

#include <vtkWeakPointer.h>

#include <list>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkWindow;

namespace dualvis
{

class ScreenBuffer
{
public:
  ScreenBuffer() = default;
  ~ScreenBuffer();
  ScreenBuffer(const ScreenBuffer&) = delete;
  ScreenBuffer& operator=(const ScreenBuffer&) = delete;

  /// In @a window's (current) context: @a values uploaded, bound at binding 2. "" or the error.
  std::string Prepare(vtkOpenGLRenderWindow* window, const std::vector<float>& values);
  /// Waits for the draw, reads the values back and unbinds. "" or the OpenGL error.
  std::string ReadBack(std::vector<float>& values);
  /// Unbinds without reading.
  void Unbind();
  /// Deletes @a window's buffer (its context is made current).
  void Release(vtkWindow* window);

private:
  struct WindowBuffer
  {
    vtkWeakPointer<vtkOpenGLRenderWindow> Window;
    unsigned int Name = 0;
    std::size_t Values = 0;
  };
  std::list<WindowBuffer> Buffers;
  WindowBuffer* Current = nullptr;
};

} // namespace dualvis

#endif
