/**
 * @class   vtkLightFieldViewer
 * @brief   the element mesh of a light field in its PNG colours, with the
 *          energy chart and the radiance per direction at a picked point
 *
 * The mesh (output port 0 of vtkLightFieldBuilder or vtkLightFieldReader) is
 * drawn unlit with the colours vlf writes to PNG files (vtkLightFieldToneMap
 * of the point radiance at Exposure), so what is on screen is the radiance.
 * A status line at the top shows the exposure, the frame rate and the keys,
 * wrapped to the window's width.
 *
 * With SetupInteractor, the keys of vtkLightFieldInteractorStyle work. The
 * energy chart (`e` opens it, drawn at once; `e` again closes it) and the
 * probe open in windows of their own that follow the
 * main one: they are drawn again after each of its frames, the probe's
 * sphere seen from the direction the main camera looks in, so turning the
 * scene turns the sphere. They take no input of their own: with VTK 9.1, a
 * second vtkXRenderWindowInteractor makes the event loop crash when it ends.
 * When the main window renders off screen, so do they. Every window is
 * vtkLightFieldOffscreenWindow::NewRenderWindow()'s: without an X display they
 * draw off screen through EGL.
 */
#ifndef vtkLightFieldViewer_h
#define vtkLightFieldViewer_h

#include "vlfViewsLightFieldModule.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkRenderWindow.h" // for the windows' getters
#include "vtkSmartPointer.h"

class vtkActor;
class vtkAlgorithmOutput;
class vtkCallbackCommand;
class vtkCellPicker;
class vtkContextActor;
class vtkLightFieldEnergy;
class vtkLightFieldEnergyChart;
class vtkLightFieldInteractorStyle;
class vtkLightFieldProbe;
class vtkLightFieldStatusLine;
class vtkLightFieldToneMap;
class vtkPolyDataMapper;
class vtkRenderWindowInteractor;
class vtkRenderer;
class vtkTextActor;

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldViewer : public vtkObject
{
public:
  static vtkLightFieldViewer* New();
  vtkTypeMacro(vtkLightFieldViewer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The main window and its renderer.
   */
  vtkGetSmartPointerMacro(RenderWindow, vtkRenderWindow);
  vtkGetNewMacro(Renderer, vtkRenderer);

  /**
   * The element mesh to show, with its point array `radiance`.
   */
  void SetMeshConnection(vtkAlgorithmOutput* mesh);

  /**
   * The field (a vtkLightFieldDataObject) for the energy chart and the probe.
   */
  void SetFieldConnection(vtkAlgorithmOutput* field);

  ///@{
  /**
   * Exposure in stops (EV) of every window's colours (default 0).
   */
  void SetExposure(double exposure);
  double GetExposure() const { return this->Exposure; }
  void AdjustExposure(double stops) { this->SetExposure(this->Exposure + stops); }
  ///@}

  ///@{
  /**
   * Whether the status line (exposure, frame rate, keys) is drawn (default on).
   */
  void SetShowStatus(bool show);
  bool GetShowStatus() const { return this->ShowStatus; }
  ///@}

  /**
   * Drives the main window with `interactor` and the view's keys.
   */
  void SetupInteractor(vtkRenderWindowInteractor* interactor);

  /**
   * Renders every open window.
   */
  void Render();

  ///@{
  /**
   * Opens the energy chart of the field (or draws it again when open);
   * closes it; one or the other (the key `e`).
   */
  void ShowEnergy();
  void HideEnergy();
  void ToggleEnergy();
  ///@}

  /**
   * Probes just in front of the surface under display position (x, y) of
   * the main window; false when there is none.
   */
  bool ProbeAtDisplay(int x, int y);

  /**
   * Opens (or updates) the probe window at a point of the scene.
   */
  void ProbeAt(double x, double y, double z);

  ///@{
  /**
   * The parts, for scripts and tests; the windows are null until opened.
   */
  vtkGetNewMacro(ToneMap, vtkLightFieldToneMap);
  vtkGetNewMacro(Probe, vtkLightFieldProbe);
  vtkGetNewMacro(EnergyChart, vtkLightFieldEnergyChart);
  vtkGetSmartPointerMacro(EnergyWindow, vtkRenderWindow);
  vtkGetSmartPointerMacro(ProbeWindow, vtkRenderWindow);
  vtkGetNewMacro(StatusLine, vtkLightFieldStatusLine);
  ///@}

protected:
  vtkLightFieldViewer();
  ~vtkLightFieldViewer() override;

private:
  // Gives a window opened later the main window's rendering mode.
  void ShowSecondaryWindow(vtkRenderWindow* window);
  // Turns the probe's camera as the main one and draws the open windows.
  void FollowMainWindow();
  void UpdateStatus();

  double Exposure = 0.0;
  bool ShowStatus = true;
  vtkSmartPointer<vtkAlgorithmOutput> FieldConnection;

  vtkNew<vtkLightFieldToneMap> ToneMap;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> RenderWindow;
  vtkNew<vtkLightFieldStatusLine> StatusLine;
  vtkNew<vtkCallbackCommand> OnRendered;
  vtkNew<vtkCallbackCommand> OnFrame;
  vtkNew<vtkCallbackCommand> OnExit;
  vtkNew<vtkLightFieldInteractorStyle> Style;
  vtkNew<vtkCellPicker> Picker;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;

  vtkNew<vtkLightFieldEnergy> Energy;
  vtkNew<vtkLightFieldEnergyChart> EnergyChart;
  vtkSmartPointer<vtkContextActor> EnergyActor;
  vtkSmartPointer<vtkRenderer> EnergyRenderer;
  vtkSmartPointer<vtkRenderWindow> EnergyWindow;

  vtkNew<vtkLightFieldProbe> Probe;
  vtkNew<vtkLightFieldToneMap> ProbeToneMap;
  vtkNew<vtkPolyDataMapper> ProbeMapper;
  vtkNew<vtkActor> ProbeActor;
  vtkNew<vtkTextActor> ProbeLabel;
  vtkSmartPointer<vtkRenderer> ProbeRenderer;
  vtkSmartPointer<vtkRenderWindow> ProbeWindow;
};

#endif
