/**
 * @class   vtkLightFieldObjectView
 * @brief   the dynamic object in a vtkLightFieldViewer: drawn in its own radiance, moved with a box widget
 *
 * SetViewer and SetObjectFilter connect a vtkLightFieldDynamicObject to a
 * viewer: the viewer shows the filter's element mesh (port 1, the scene with
 * the object's shadow and bounce), and an actor of its own shows the object
 * (port 0) in its radiance, lighting off, through the viewer's tone map and
 * exposure. A vtkBoxWidget2 around the object moves, rotates and scales it:
 * its transform, composed with the placement the filter had when the view was
 * set up, is the filter's Transform, so a drag re-executes the filter only.
 *
 * Keys (on the interactor given to SetupInteractor, before the viewer's):
 * `s` cycles the shading mode (simple, advanced, full, field), `d` the
 * shadow mode (none, hard, soft, full, field). A status line shows the modes
 * and the filter's last update time in milliseconds. The viewer's energy
 * chart (`e`) draws the object's coupled ledger, in a field mode, over the
 * propagation's.
 */
#ifndef vtkLightFieldObjectView_h
#define vtkLightFieldObjectView_h

#include "vlfViewsLightFieldModule.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkActor;
class vtkBoxRepresentation;
class vtkBoxWidget2;
class vtkCallbackCommand;
class vtkLightFieldDynamicObject;
class vtkLightFieldToneMap;
class vtkLightFieldViewer;
class vtkPolyDataMapper;
class vtkRenderWindowInteractor;
class vtkTextActor;
class vtkTransform;

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldObjectView : public vtkObject
{
public:
  static vtkLightFieldObjectView* New();
  vtkTypeMacro(vtkLightFieldObjectView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The viewer and the filter; the filter's inputs must be connected. The
   * filter's current placement (Scale, Rotation, Translation, or its
   * Transform) becomes the widget's starting point.
   */
  void SetUp(vtkLightFieldViewer* viewer, vtkLightFieldDynamicObject* filter);

  /**
   * Enables the widget and the keys on the viewer's interactor (call after
   * vtkLightFieldViewer::SetupInteractor).
   */
  void SetupInteractor(vtkRenderWindowInteractor* interactor);

  ///@{
  /**
   * The placement as the widget sets it: the filter's Transform.
   */
  vtkTransform* GetTransform();
  vtkBoxWidget2* GetWidget();
  vtkBoxRepresentation* GetWidgetRepresentation();
  ///@}

  /**
   * Moves the object by (dx, dy, dz) in world space, as dragging the box
   * would, and renders.
   */
  void MoveBy(double dx, double dy, double dz);

  /**
   * Reads the widget's transform into the placement (what a drag does).
   */
  void ApplyWidget();

  ///@{
  /**
   * What `s` and `d` do.
   */
  void CycleShadingMode();
  void CycleShadowMode();
  ///@}

  ///@{
  /**
   * The status line and its text.
   */
  void SetShowStatus(bool show);
  const char* GetStatusText();
  ///@}

  vtkActor* GetObjectActor();

  /**
   * Brings the filter up to date, refreshes the status and renders.
   */
  void Render();

protected:
  vtkLightFieldObjectView();
  ~vtkLightFieldObjectView() override;

private:
  vtkLightFieldObjectView(const vtkLightFieldObjectView&) = delete;
  void operator=(const vtkLightFieldObjectView&) = delete;

  void UpdateStatus();
  void OnKey(vtkRenderWindowInteractor* interactor, vtkCallbackCommand* command);

  vtkSmartPointer<vtkLightFieldViewer> Viewer;
  vtkSmartPointer<vtkLightFieldDynamicObject> Filter;
  vtkNew<vtkTransform> Start;     // the placement at SetUp
  vtkNew<vtkTransform> Placement; // widget * start
  vtkNew<vtkTransform> WidgetTransform;
  vtkNew<vtkLightFieldToneMap> ToneMap;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkTextActor> Status;
  vtkNew<vtkBoxRepresentation> Representation;
  vtkNew<vtkBoxWidget2> Widget;
  vtkNew<vtkCallbackCommand> OnInteraction;
  vtkNew<vtkCallbackCommand> OnChar;
  vtkNew<vtkCallbackCommand> OnRenderStart;
  std::string StatusText;
};

#endif
