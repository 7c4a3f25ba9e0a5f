/**
 * @class   vtkLightFieldOffscreenWindow
 * @brief   a render window that draws off screen without an X server
 *
 * Debian's VTK 9.1 is built for X11/GLX only: its render window needs an X
 * server even off screen, and aborts the process without one. This window is
 * a vtkGenericOpenGLRenderWindow on an OpenGL context of EGL's surfaceless
 * platform (Mesa's EGL_PLATFORM_SURFACELESS_MESA: no display, no surface).
 * VTK draws into framebuffer objects of its own in any case, and
 * vtkWindowToImageFilter reads them back, so nothing else is needed.
 *
 * NewRenderWindow() is where vlf chooses its windows: VTK's own when an X
 * display is named (DISPLAY set), which opens on screen or draws off it, and
 * this one otherwise. New() asks for this one explicitly.
 */
#ifndef vtkLightFieldOffscreenWindow_h
#define vtkLightFieldOffscreenWindow_h

#include "vlfViewsLightFieldModule.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkWrappingHints.h"

class vtkContextItem;
class vtkContextView;
class vtkImageData;

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldOffscreenWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkLightFieldOffscreenWindow* New();
  vtkTypeMacro(vtkLightFieldOffscreenWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * A new render window that works here: VTK's own (X) window when DISPLAY
   * names an X display, otherwise a vtkLightFieldOffscreenWindow.
   */
  VTK_NEWINSTANCE static vtkRenderWindow* NewRenderWindow();

  /**
   * Whether DISPLAY names an X display (set and not empty), so that windows
   * can open on screen.
   */
  static bool HasDisplay();

  /**
   * What `window` shows, read back from its back buffer as RGB (as VTK's
   * own framebuffers hold it off screen).
   */
  VTK_NEWINSTANCE static vtkImageData* NewPixels(vtkRenderWindow* window);

  /**
   * A view of `chart` (any 2-D context item) on white, in a window of
   * NewRenderWindow width x height pixels off screen, drawn once: what vlf
   * writes as a chart's PNG and the tests read back (NewPixels).
   */
  VTK_NEWINSTANCE static vtkContextView* NewChartView(vtkContextItem* chart, int width, int height);

  ///@{
  /**
   * The EGL context, created on first use. On failure VTK's error names the
   * EGL call and its error, and the window is not ready for rendering: it
   * draws nothing and reads no pixels.
   */
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override;
  ///@}

  /**
   * Makes the context current first (vtkGenericOpenGLRenderWindow saves and
   * restores the OpenGL state around its set-up, which needs the context);
   * without one, does nothing.
   */
  void OpenGLInit() override;

protected:
  vtkLightFieldOffscreenWindow();
  ~vtkLightFieldOffscreenWindow() override;

  /**
   * Initialises GLEW for the EGL context (see the .cxx for why VTK's own
   * call does not).
   */
  void OpenGLInitContext() override;

private:
  bool CreateContext();

  void* Context = nullptr; // EGLContext
  bool ContextFailed = false;
};

#endif
