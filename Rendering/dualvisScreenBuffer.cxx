// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisScreenBuffer.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtk_glew.h>

#include <algorithm>
#include <sstream>

namespace dualvis
{
namespace
{
constexpr GLuint Binding = 2; // vtkDualVisibilityScreenDeclarations.glsl

std::string TakeGLErrors(const char* during)
{
  std::ostringstream errors;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
  {
    errors << (errors.tellp() > 0 ? ", " : "") << "0x" << std::hex << e;
  }
  const std::string list = errors.str();
  return list.empty() ? "" : std::string("OpenGL error ") + list + " " + during;
}
} // namespace

std::string ScreenBuffer::Prepare(vtkOpenGLRenderWindow* window, const std::vector<float>& values)
{
  this->Buffers.remove_if([](const WindowBuffer& b) { return !b.Window; });
  auto it = std::find_if(this->Buffers.begin(), this->Buffers.end(),
    [window](const WindowBuffer& b) { return b.Window == window; });
  if (it == this->Buffers.end())
  {
    it = this->Buffers.insert(this->Buffers.end(), WindowBuffer{ window, 0, 0 });
  }
  this->Current = &*it;
  TakeGLErrors("");
  WindowBuffer& b = *this->Current;
  if (!b.Name)
  {
    glGenBuffers(1, &b.Name);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, b.Name);
  // At least one value: a buffer of size 0 cannot be bound.
  const std::size_t n = std::max<std::size_t>(values.size(), 1);
  const float zero = 0.0f;
  const float* data = values.empty() ? &zero : values.data();
  if (b.Values != n)
  {
    glBufferData(GL_SHADER_STORAGE_BUFFER, n * sizeof(float), data, GL_DYNAMIC_READ);
    b.Values = n;
  }
  else
  {
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, n * sizeof(float), data);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, Binding, b.Name);
  return TakeGLErrors("preparing the screen buffer");
}

std::string ScreenBuffer::ReadBack(std::vector<float>& values)
{
  if (!this->Current)
  {
    return "the screen buffer was not prepared";
  }
  const WindowBuffer& b = *this->Current;
  this->Current = nullptr;
  values.assign(b.Values, 0.0f);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, b.Name);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, b.Values * sizeof(float), values.data());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, Binding, 0);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return TakeGLErrors("reading the screen buffer back");
}

void ScreenBuffer::Unbind()
{
  if (this->Current)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, Binding, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    this->Current = nullptr;
  }
}

ScreenBuffer::~ScreenBuffer()
{
  for (WindowBuffer& buffer : this->Buffers)
  {
    if (buffer.Window && buffer.Name)
    {
      buffer.Window->PushContext();
      glDeleteBuffers(1, &buffer.Name);
      buffer.Window->PopContext();
    }
  }
}

void ScreenBuffer::Release(vtkWindow* window)
{
  for (auto it = this->Buffers.begin(); it != this->Buffers.end(); ++it)
  {
    if (it->Window && it->Window.GetPointer() == window)
    {
      if (it->Name)
      {
        it->Window->PushContext();
        glDeleteBuffers(1, &it->Name);
        it->Window->PopContext();
      }
      if (this->Current == &*it)
      {
        this->Current = nullptr;
      }
      this->Buffers.erase(it);
      return;
    }
  }
}

} // namespace dualvis
