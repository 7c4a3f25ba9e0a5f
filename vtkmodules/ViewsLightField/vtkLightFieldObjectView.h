/**
 * @class   vtkLightFieldObjectView
 * @brief   the dynamic object in a vtkLightFieldViewer: drawn in its own
 *          radiance, dragged with the mouse, kept out of the static scene
 *
 * SetUp connects a vtkLightFieldDynamicObject to a viewer: the viewer shows
 * the filter's element mesh (port 1, the scene with the object's shadow and
 * bounce), and an actor of its own shows the object (port 0) in its
 * radiance, lighting off, through the viewer's tone map and exposure. The
 * placement the filter had becomes the start of the filter's Transform
 * (GetTransform), which every move changes, so a move re-executes the
 * filter only.
 *
 * The mouse (on the interactor given to SetupInteractor, before the
 * viewer's style): a left drag that starts on the object moves it in the
 * plane facing the camera through the point grabbed, which stays under the
 * cursor; with Shift held at the press, moving the mouse up takes the
 * object away from the camera and down towards it; with Ctrl, the drag
 * turns it about its centre (left-right about the camera's up, up-down
 * about its right, half a degree per pixel). A drag that starts elsewhere
 * turns the camera as before.
 *
 * While KeepOutOfScene is on (the default) no move takes the object's
 * bounding box into a static triangle it was not already in: a move stops
 * where the box meets a surface (vlf::freeFraction over the box swept along
 * the move), so a fast drag does not jump through a thin wall, and the
 * object slides along a surface it rests on. A box placed into a surface
 * can still be moved out of it.
 *
 * Keys: `s` cycles the shading mode (simple, advanced, full, field), `d` the
 * shadow mode (none, hard, soft, full, field). A status line along the
 * bottom, wrapped to the window's width, shows the modes, the filter's last
 * update time in milliseconds and the mouse's use. The viewer's energy
 * chart (`e`) draws the object's coupled ledger, in a field mode, over the
 * propagation's.
 */
#ifndef vtkLightFieldObjectView_h
#define vtkLightFieldObjectView_h

#include "vlfViewsLightFieldModule.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>

class vtkActor;
class vtkCallbackCommand;
class vtkCellLocator;
class vtkLightFieldDynamicObject;
class vtkLightFieldStatusLine;
class vtkLightFieldToneMap;
class vtkLightFieldViewer;
class vtkMatrix4x4;
class vtkPolyDataMapper;
class vtkRenderWindowInteractor;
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
   * Transform) becomes the start of the Transform the view moves.
   */
  void SetUp(vtkLightFieldViewer* viewer, vtkLightFieldDynamicObject* filter);

  /**
   * Drives the object with `interactor`'s mouse and keys (call after
   * vtkLightFieldViewer::SetupInteractor).
   */
  void SetupInteractor(vtkRenderWindowInteractor* interactor);

  /**
   * The placement: the filter's Transform.
   */
  vtkTransform* GetTransform();

  ///@{
  /**
   * Whether moves stop at the static scene's surfaces (default on).
   */
  vtkSetMacro(KeepOutOfScene, bool);
  vtkGetMacro(KeepOutOfScene, bool);
  vtkBooleanMacro(KeepOutOfScene, bool);
  ///@}

  ///@{
  /**
   * Moves the object by (dx, dy, dz) in world space, or turns it by `degrees`
   * about the axis (x, y, z) through its centre, as a drag does (stopping
   * at the scene's surfaces while KeepOutOfScene), and renders. Returns the
   * fraction of the move made, 1 when nothing was in the way.
   */
  double MoveBy(double dx, double dy, double dz);
  double RotateBy(double degrees, double x, double y, double z);
  ///@}

  /**
   * Whether the left button went down on the object and the drag is its.
   */
  bool IsDragging() const { return this->Drag != DragMode::None; }

  ///@{
  /**
   * What `s` and `d` do.
   */
  void CycleShadingMode();
  void CycleShadowMode();
  ///@}

  ///@{
  /**
   * The status line and its text (before wrapping).
   */
  void SetShowStatus(bool show);
  const char* GetStatusText();
  vtkLightFieldStatusLine* GetStatusLine();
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
  enum class DragMode
  {
    None,
    Plane,
    Depth,
    Turn
  };

  void UpdateStatus();
  void OnKey(vtkRenderWindowInteractor* interactor, vtkCallbackCommand* command);
  void OnMouse(vtkRenderWindowInteractor* interactor, unsigned long event, vtkCallbackCommand* command);
  // Starts a drag when display point (x, y) is on the object.
  bool StartDrag(int x, int y, DragMode mode);
  void DragTo(int x, int y);
  // The world point at display (x, y) and display depth z.
  void DisplayToWorld(double x, double y, double z, double world[3]);
  // Applies changeAt(t) (world space, after the placement) for the largest
  // t in [0, 1] at which the object's box enters no new static triangle
  // (with `swept`, the box's whole path there); renders and returns t.
  double Apply(const std::function<vtkSmartPointer<vtkMatrix4x4>(double)>& changeAt, bool swept);

  vtkSmartPointer<vtkLightFieldViewer> Viewer;
  vtkSmartPointer<vtkLightFieldDynamicObject> Filter;
  vtkNew<vtkTransform> Placement;
  vtkNew<vtkLightFieldToneMap> ToneMap;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkLightFieldStatusLine> Status;
  vtkNew<vtkCellLocator> Locator;
  vtkNew<vtkCallbackCommand> OnChar;
  vtkNew<vtkCallbackCommand> OnMouseEvent;
  vtkNew<vtkCallbackCommand> OnRenderStart;
  std::string StatusText;
  bool KeepOutOfScene = true;
  DragMode Drag = DragMode::None;
  double DragDepth = 0.0; // display depth of the grabbed point
  int LastPosition[2] = { 0, 0 };
};

#endif
