// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisHistogramBuffer.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtk_glew.h>

#include <algorithm>
#include <sstream>

namespace dualvis
{
namespace
{
// Drains OpenGL's error flags; "" if there were none.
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

std::string HistogramBuffer::Prepare(vtkOpenGLRenderWindow* window, std::size_t words)
{
  // Windows that are gone took their contexts, and so their buffers, with them.
  this->Buffers.remove_if([](const WindowBuffer& b) { return !b.Window; });
  auto it = std::find_if(this->Buffers.begin(), this->Buffers.end(),
    [window](const WindowBuffer& b) { return b.Window == window; });
  if (it == this->Buffers.end())
  {
    it = this->Buffers.insert(this->Buffers.end(), WindowBuffer{ window, 0, 0 });
  }
  this->Current = &*it;
  TakeGLErrors(""); // errors before ours are not ours

  WindowBuffer& b = *this->Current;
  if (!b.Name)
  {
    glGenBuffers(1, &b.Name);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, b.Name);
  const std::vector<GLuint> zeros(words, 0u);
  if (b.Words != words)
  {
    glBufferData(GL_SHADER_STORAGE_BUFFER, words * sizeof(GLuint), zeros.data(), GL_DYNAMIC_READ);
    b.Words = words;
  }
  else
  {
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, words * sizeof(GLuint), zeros.data());
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, b.Name);
  return TakeGLErrors("preparing the histogram buffer");
}

std::string HistogramBuffer::ReadBack(std::vector<std::uint32_t>& words)
{
  if (!this->Current)
  {
    return "the histogram buffer was not prepared";
  }
  const WindowBuffer& b = *this->Current;
  this->Current = nullptr;
  words.assign(b.Words, 0u);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, b.Name);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, b.Words * sizeof(GLuint), words.data());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return TakeGLErrors("reading the histogram buffer back");
}

HistogramBuffer::~HistogramBuffer()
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

void HistogramBuffer::Release(vtkWindow* window)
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
