// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisLabelTexture.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkTextureUnitManager.h>
#include <vtk_glew.h>

#include <algorithm>
#include <sstream>

namespace dualvis
{

int LabelTexture::UnitFor(vtkOpenGLRenderWindow* window)
{
  return window->GetTextureUnitManager()->GetNumberOfTextureUnits() - 1;
}

std::string LabelTexture::Bind(vtkOpenGLRenderWindow* window, int unit, const std::uint8_t* slots,
  const int dims[3], vtkMTimeType version)
{
  this->Textures.remove_if([](const WindowTexture& t) { return !t.Window; });
  auto it = std::find_if(this->Textures.begin(), this->Textures.end(),
    [window](const WindowTexture& t) { return t.Window == window; });
  if (it == this->Textures.end())
  {
    it = this->Textures.insert(this->Textures.end(), WindowTexture{ window, 0, 0 });
  }
  GLint size = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &size);
  if (dims[0] > size || dims[1] > size || dims[2] > size)
  {
    std::ostringstream why;
    why << "the label map (" << dims[0] << " x " << dims[1] << " x " << dims[2]
        << ") exceeds this OpenGL's 3D texture size " << size;
    return why.str();
  }
  vtkTextureUnitManager* units = window->GetTextureUnitManager();
  if (unit < 0 || units->Allocate(unit) != unit)
  {
    return "texture unit " + std::to_string(unit) + " for the label map is taken";
  }
  this->BoundWindow = window;
  this->BoundUnit = unit;
  while (glGetError() != GL_NO_ERROR)
  {
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglActiveTexture active(state);
  state->vtkglActiveTexture(GL_TEXTURE0 + unit);
  WindowTexture& t = *it;
  if (!t.Name)
  {
    glGenTextures(1, &t.Name);
  }
  glBindTexture(GL_TEXTURE_3D, t.Name);
  if (t.Version != version)
  {
    GLint alignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); // rows of one byte per voxel
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_R8UI, dims[0], dims[1], dims[2], 0, GL_RED_INTEGER,
      GL_UNSIGNED_BYTE, slots);
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    t.Version = version;
  }
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    t.Version = 0;
    std::ostringstream why;
    why << "OpenGL error 0x" << std::hex << error << " uploading the label map";
    return why.str();
  }
  return "";
}

void LabelTexture::Unbind()
{
  if (!this->BoundWindow)
  {
    return;
  }
  vtkOpenGLState* state = this->BoundWindow->GetState();
  {
    vtkOpenGLState::ScopedglActiveTexture active(state);
    state->vtkglActiveTexture(GL_TEXTURE0 + this->BoundUnit);
    glBindTexture(GL_TEXTURE_3D, 0);
  }
  this->BoundWindow->GetTextureUnitManager()->Free(this->BoundUnit);
  this->BoundWindow = nullptr;
  this->BoundUnit = -1;
}

LabelTexture::~LabelTexture()
{
  for (WindowTexture& t : this->Textures)
  {
    if (t.Window && t.Name)
    {
      t.Window->PushContext();
      glDeleteTextures(1, &t.Name);
      t.Window->PopContext();
    }
  }
}

void LabelTexture::Release(vtkWindow* window)
{
  for (auto it = this->Textures.begin(); it != this->Textures.end(); ++it)
  {
    if (it->Window && it->Window.GetPointer() == window)
    {
      if (it->Name)
      {
        it->Window->PushContext();
        glDeleteTextures(1, &it->Name);
        it->Window->PopContext();
      }
      this->Textures.erase(it);
      return;
    }
  }
}

} // namespace dualvis
