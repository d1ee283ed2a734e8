// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Private to DualVisibility::Rendering: the shader storage buffer the ray caster adds
// visibility to, zeroed and bound before a draw and read back after it. A buffer name means
// nothing in another OpenGL context, so each render window has its own buffer.
#ifndef dualvisHistogramBuffer_h
#define dualvisHistogramBuffer_h

#include <vtkWeakPointer.h>

#include <cstddef>
#include <cstdint>
#include <list>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkWindow;

namespace dualvis
{

class HistogramBuffer
{
public:
  HistogramBuffer() = default;
  /// Deletes the buffers of the windows still alive (a mapper deleted before its windows).
  ~HistogramBuffer();
  HistogramBuffer(const HistogramBuffer&) = delete;
  HistogramBuffer& operator=(const HistogramBuffer&) = delete;

  /// In @a window's (current) context: @a words zeroed 32-bit words, bound at shader storage
  /// block binding 0. Returns "" or the OpenGL error.
  std::string Prepare(vtkOpenGLRenderWindow* window, std::size_t words);
  /// Waits for the draw, reads the words back and unbinds. Returns "" or the OpenGL error.
  std::string ReadBack(std::vector<std::uint32_t>& words);
  /// Deletes @a window's buffer (its context is made current).
  void Release(vtkWindow* window);

private:
  struct WindowBuffer
  {
    vtkWeakPointer<vtkOpenGLRenderWindow> Window;
    unsigned int Name = 0;
    std::size_t Words = 0;
  };
  std::list<WindowBuffer> Buffers; // stable addresses: Current survives other releases
  WindowBuffer* Current = nullptr;
};

} // namespace dualvis

#endif
