/**
 * @class   vtkLightFieldEnergyChart
 * @brief   the energy ledger of a propagation as a chart, log scale
 *
 * Lines of the power emitted, absorbed, escaped and the absolute unshot power
 * per iteration on the left axis, and the relative residual on the right
 * one, both in log scale, from the table of vtkLightFieldEnergy; the legend
 * sits to the right of the plot area, never over a curve. Values that
 * are zero (nothing absorbed before the first bounce) are left out of their
 * line, since a log scale cannot show them.
 *
 * With the energy table of a vtkLightFieldDynamicObject in a field mode (its
 * port 2, which then has the coupled ledger), dashed level lines across the
 * iterations show where the field's power goes with the object in it:
 * emitted, absorbed by the scene, absorbed by the object, escaped.
 */
#ifndef vtkLightFieldEnergyChart_h
#define vtkLightFieldEnergyChart_h

#include "vlfViewsLightFieldModule.h"
#include "vtkChartXY.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldEnergyChart : public vtkChartXY
{
public:
  static vtkLightFieldEnergyChart* New();
  vtkTypeMacro(vtkLightFieldEnergyChart, vtkChartXY);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Shows `energy` (a table as vtkLightFieldEnergy makes it), replacing what
   * was shown.
   */
  void SetEnergyTable(vtkTable* energy);

  /**
   * The object's energy (a table as vtkLightFieldDynamicObject's port 2
   * makes it; its first row is read now): its coupled ledger, when it has
   * one, is drawn over the propagation's. nullptr, or a table without the
   * ledger, takes the lines away.
   */
  void SetObjectEnergyTable(vtkTable* objectEnergy);

  /**
   * Whether the coupled ledger is drawn.
   */
  bool GetShowsObjectLedger() const { return this->HasObjectLedger; }

protected:
  vtkLightFieldEnergyChart();
  ~vtkLightFieldEnergyChart() override = default;

private:
  // Draws the propagation's lines and the object's levels again.
  void Rebuild();

  vtkSmartPointer<vtkTable> Energy;
  // The coupled ledger: emitted, absorbed by scene, by object, escaped.
  bool HasObjectLedger = false;
  double ObjectLedger[4] = { 0.0, 0.0, 0.0, 0.0 };
  // What the lines show: the columns made positive or NaN.
  vtkNew<vtkTable> Shown;
};

#endif
