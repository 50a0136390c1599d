// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLRenderTarget.h"

#include <vtkCollection.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <vtkOpenGLState.h>

GLuint gumOpenGLRenderTarget::MakeTexture2D(
  GLenum internal, int w, int h, GLenum format, GLenum type, GLenum filter)
{
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), w, h, 0, format, type, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

bool gumOpenGLRenderTarget::QueryDepthFormat(
  GLint readFramebuffer, GLenum& internal, GLenum& format, GLenum& type, GLenum& attachment)
{
  const GLenum which = readFramebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, which, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType == GL_NONE)
  {
    return false;
  }
  GLint bits = 0, stencil = 0, component = GL_UNSIGNED_NORMALIZED;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, which, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, which, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &component);
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER,
    readFramebuffer == 0 ? GL_STENCIL : GL_STENCIL_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
  glGetError(); // the stencil query fails harmlessly where there is no stencil attachment
  if (stencil > 0 && bits == 32)
  {
    internal = GL_DEPTH32F_STENCIL8;
    format = GL_DEPTH_STENCIL;
    type = GL_FLOAT_32_UNSIGNED_INT_24_8_REV;
    attachment = GL_DEPTH_STENCIL_ATTACHMENT;
  }
  else if (stencil > 0)
  {
    internal = GL_DEPTH24_STENCIL8;
    format = GL_DEPTH_STENCIL;
    type = GL_UNSIGNED_INT_24_8;
    attachment = GL_DEPTH_STENCIL_ATTACHMENT;
  }
  else
  {
    format = GL_DEPTH_COMPONENT;
    attachment = GL_DEPTH_ATTACHMENT;
    if (component == GL_FLOAT)
    {
      internal = GL_DEPTH_COMPONENT32F;
      type = GL_FLOAT;
    }
    else if (bits >= 32)
    {
      internal = GL_DEPTH_COMPONENT32;
      type = GL_UNSIGNED_INT;
    }
    else if (bits >= 24)
    {
      internal = GL_DEPTH_COMPONENT24;
      type = GL_UNSIGNED_INT;
    }
    else
    {
      internal = GL_DEPTH_COMPONENT16;
      type = GL_UNSIGNED_SHORT;
    }
  }
  return true;
}

void gumOpenGLRenderTarget::EnsureColor(int w, int h, bool depth)
{
  if (this->Framebuffer && this->Width == w && this->Height == h)
  {
    return;
  }
  this->Release();
  glGenFramebuffers(1, &this->Framebuffer);
  this->Color = MakeTexture2D(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, GL_LINEAR);
  if (depth)
  {
    glGenRenderbuffers(1, &this->Depth);
    glBindRenderbuffer(GL_RENDERBUFFER, this->Depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
  }
  this->Width = w;
  this->Height = h;
}

bool gumOpenGLRenderTarget::CopyDepth(
  vtkOpenGLState* state, GLint source, int x, int y, int w, int h, int W, int H)
{
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(source));
  GLenum internal = 0, format = 0, type = 0, attachment = 0;
  if (!QueryDepthFormat(source, internal, format, type, attachment))
  {
    return false;
  }
  if (!this->Framebuffer || this->Width != W || this->Height != H || this->DepthFormat != internal)
  {
    this->Release();
    glGenFramebuffers(1, &this->Framebuffer);
    this->Depth = MakeTexture2D(internal, W, H, format, type, GL_NEAREST);
    this->DepthIsTexture = true;
    this->DepthFormat = internal;
    this->Width = W;
    this->Height = H;
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, this->Framebuffer);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, attachment, GL_TEXTURE_2D, this->Depth, 0);
    state->vtkglDrawBuffer(GL_NONE);
  }
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, this->Framebuffer);
  while (glGetError() != GL_NO_ERROR)
  {
  }
  glBlitFramebuffer(x, y, x + w, y + h, 0, 0, W, H,
    GL_DEPTH_BUFFER_BIT | (format == GL_DEPTH_STENCIL ? GL_STENCIL_BUFFER_BIT : 0), GL_NEAREST);
  return glGetError() == GL_NO_ERROR &&
    glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void gumOpenGLRenderTarget::Release()
{
  if (this->Framebuffer)
  {
    glDeleteFramebuffers(1, &this->Framebuffer);
  }
  if (this->Color)
  {
    glDeleteTextures(1, &this->Color);
  }
  if (this->Depth)
  {
    if (this->DepthIsTexture)
    {
      glDeleteTextures(1, &this->Depth);
    }
    else
    {
      glDeleteRenderbuffers(1, &this->Depth);
    }
  }
  *this = gumOpenGLRenderTarget();
}

bool gumOpenGLRenderTarget::HasOpaqueGeometry(vtkRenderer* ren, vtkProp* self)
{
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    vtkProp3D* prop3d = vtkProp3D::SafeDownCast(prop);
    if (prop != self && prop->GetVisibility() && prop3d && !vtkVolume::SafeDownCast(prop) &&
      prop->HasOpaqueGeometry())
    {
      // a prop without geometry (uninitialised bounds: ParaView keeps a visible actor of an
      // empty data set in every view) draws no depth: copying the depth buffer for it would
      // cost every frame and clip nothing
      // (the returned pointer: vtkProp3D::GetBounds(double[6]) copies a member that
      // vtkActor leaves at its initial unit box for an empty mapper)
      const double* bounds = prop3d->GetBounds();
      if (bounds && vtkMath::AreBoundsInitialized(bounds))
      {
        return true;
      }
    }
  }
  return false;
}

void gumOpenGLRenderTarget::ReadFloatImage(
  vtkOpenGLState* state, int w, int h, vtkFloatArray*& image, int size[2])
{
  if (!image)
  {
    image = vtkFloatArray::New();
    image->SetName("gumRGBA");
  }
  image->SetNumberOfComponents(4);
  image->SetNumberOfTuples(vtkIdType(w) * h);
  state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, image->GetPointer(0));
  size[0] = w;
  size[1] = h;
}
