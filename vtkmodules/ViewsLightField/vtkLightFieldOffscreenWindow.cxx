#include "vtkLightFieldOffscreenWindow.h"

#include "vtkContextItem.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <string>

vtkStandardNewMacro(vtkLightFieldOffscreenWindow);

namespace
{
// One display for the process, never terminated: EGL displays are not
// reference-counted, so terminating it for one window would break the others.
EGLDisplay surfacelessDisplay()
{
  static const EGLDisplay display = []
  {
    EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && !eglInitialize(d, nullptr, nullptr))
    {
      d = EGL_NO_DISPLAY;
    }
    return d;
  }();
  return display;
}

// "EGL error 0x300C" for the last EGL call (VTK's message stream cannot
// take a manipulator such as std::hex).
std::string lastEglError()
{
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04X", unsigned(eglGetError()));
  return text;
}
}

bool vtkLightFieldOffscreenWindow::HasDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

vtkRenderWindow* vtkLightFieldOffscreenWindow::NewRenderWindow()
{
  if (HasDisplay())
  {
    return vtkRenderWindow::New();
  }
  return vtkLightFieldOffscreenWindow::New();
}

vtkImageData* vtkLightFieldOffscreenWindow::NewPixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* pixels = vtkImageData::New();
  pixels->ShallowCopy(grab->GetOutput());
  return pixels;
}

vtkContextView* vtkLightFieldOffscreenWindow::NewChartView(vtkContextItem* chart, int width, int height)
{
  vtkContextView* view = vtkContextView::New();
  view->SetRenderWindow(vtkSmartPointer<vtkRenderWindow>::Take(NewRenderWindow()));
  view->GetScene()->AddItem(chart);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderWindow()->Render();
  return view;
}

vtkLightFieldOffscreenWindow::vtkLightFieldOffscreenWindow()
{
  // There is no window and no default framebuffer to show the frame in:
  // VTK's own framebuffers hold it, and reading pixels reads those.
  this->SetOffScreenRendering(1);
  this->SetFrameBlitModeToNoBlit();
}

vtkLightFieldOffscreenWindow::~vtkLightFieldOffscreenWindow()
{
  if (this->Context)
  {
    // The superclass frees VTK's OpenGL objects too, but only after this
    // class is gone and its context can no longer be made current.
    this->MakeCurrent();
    this->Finalize();
    this->ReleaseCurrent();
    eglDestroyContext(surfacelessDisplay(), this->Context);
  }
}

bool vtkLightFieldOffscreenWindow::CreateContext()
{
  if (this->Context || this->ContextFailed)
  {
    return this->Context != nullptr;
  }
  // Until the context exists, the window draws nothing and reads no pixels
  // (vtkGenericOpenGLRenderWindow's own guard): OpenGL calls without a
  // context would go through null entry points.
  this->ContextFailed = true;
  this->ReadyForRendering = false;
  const EGLDisplay display = surfacelessDisplay();
  if (display == EGL_NO_DISPLAY)
  {
    vtkErrorMacro("no EGL display on the surfaceless platform (eglGetPlatformDisplay or eglInitialize: "
      << lastEglError() << "): drawing without an X server needs Mesa's EGL (libegl-mesa0)");
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API))
  {
    vtkErrorMacro("eglBindAPI(EGL_OPENGL_API) failed: " << lastEglError());
    return false;
  }
  // The same as VTK's GLX windows ask for: OpenGL 3.2 or later, core profile.
  // Without a surface there is no config to choose (EGL_KHR_no_config_context).
  const EGLint attributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  this->Context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (this->Context == EGL_NO_CONTEXT)
  {
    this->Context = nullptr;
    vtkErrorMacro("eglCreateContext for OpenGL 3.2 core without a surface failed: " << lastEglError());
    return false;
  }
  this->ContextFailed = false;
  this->ReadyForRendering = true;
  return true;
}

void vtkLightFieldOffscreenWindow::MakeCurrent()
{
  if (this->CreateContext() && eglGetCurrentContext() != this->Context &&
    !eglMakeCurrent(surfacelessDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, this->Context))
  {
    vtkErrorMacro("eglMakeCurrent without a surface failed: " << lastEglError());
  }
}

void vtkLightFieldOffscreenWindow::ReleaseCurrent()
{
  if (this->IsCurrent())
  {
    eglMakeCurrent(surfacelessDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool vtkLightFieldOffscreenWindow::IsCurrent()
{
  return this->Context && eglGetCurrentContext() == this->Context;
}

int vtkLightFieldOffscreenWindow::SupportsOpenGL()
{
  return this->CreateContext() ? 1 : 0;
}

vtkTypeBool vtkLightFieldOffscreenWindow::IsDirect()
{
  return 1;
}

void vtkLightFieldOffscreenWindow::OpenGLInit()
{
  this->MakeCurrent();
  if (this->IsCurrent())
  {
    this->Superclass::OpenGLInit();
  }
}

void vtkLightFieldOffscreenWindow::OpenGLInitContext()
{
  // Debian builds GLEW for GLX: glewInit loads the OpenGL entry points, then
  // fails looking for the current GLX display, which an EGL context does not
  // have. VTK's own call would log that failure and leave the window
  // uninitialised, so that it is set up again, and every OpenGL object made
  // anew, on each frame. The entry points are all VTK needs from GLEW.
  if (!this->Initialized)
  {
    if (!this->IsCurrent())
    {
      return;
    }
    const GLenum glew = glewInit();
    if (glew != GLEW_OK && glew != GLEW_ERROR_NO_GLX_DISPLAY)
    {
      vtkErrorMacro("GLEW could not be initialized: " << reinterpret_cast<const char*>(glewGetErrorString(glew)));
      return;
    }
    if (!GLEW_VERSION_3_2)
    {
      vtkErrorMacro("the EGL context has no OpenGL 3.2 (it has "
                    << reinterpret_cast<const char*>(glGetString(GL_VERSION)) << ")");
      return;
    }
    this->Initialized = true;
    this->GlewInitValid = true;
    // What VTK's set-up does next: wider lines are drawn as triangles.
    GLfloat lineWidths[2] = { 1.0f, 1.0f };
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineWidths);
    this->MaximumHardwareLineWidth = lineWidths[1];
  }
  // Marks the context as new, so that VTK's OpenGL objects are made in it.
  this->Superclass::OpenGLInitContext();
}

void vtkLightFieldOffscreenWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << (this->Context ? "EGL, surfaceless" : this->ContextFailed ? "failed" : "none")
     << "\n";
}
