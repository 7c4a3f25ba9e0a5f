/**
 * @class   vtkLightFieldInteractorStyle
 * @brief   trackball camera with the keys of the light field view
 *
 * `+` / `-` change the exposure by half a stop, `e` opens the energy chart
 * and closes it,
 * `p` shows the radiance per direction at the surface point under the mouse;
 * the other keys and the mouse work as in vtkInteractorStyleTrackballCamera
 * (whose own `e`, exit, and `p`, pick, these replace; `q` still quits).
 */
#ifndef vtkLightFieldInteractorStyle_h
#define vtkLightFieldInteractorStyle_h

#include "vlfViewsLightFieldModule.h"
#include "vtkInteractorStyleTrackballCamera.h"

class vtkLightFieldViewer;

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkLightFieldInteractorStyle* New();
  vtkTypeMacro(vtkLightFieldInteractorStyle, vtkInteractorStyleTrackballCamera);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The viewer the keys act on. Not reference counted: the viewer owns the
   * style and clears this when it goes.
   */
  void SetViewer(vtkLightFieldViewer* viewer) { this->Viewer = viewer; }

  void OnChar() override;

protected:
  vtkLightFieldInteractorStyle() = default;
  ~vtkLightFieldInteractorStyle() override = default;

private:
  vtkLightFieldViewer* Viewer = nullptr;
};

#endif
