#include "vtkLightFieldEnergyChart.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkDoubleArray.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkPlot.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkLightFieldEnergyChart);

vtkLightFieldEnergyChart::vtkLightFieldEnergyChart()
{
  // The legend beside the plot area, which the chart shrinks to make room,
  // so that it never covers a curve.
  this->SetShowLegend(true);
  this->GetLegend()->SetInline(false);
  this->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  this->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  this->SetTitle("Energy ledger of the propagation");
  this->GetAxis(vtkAxis::BOTTOM)->SetTitle("iteration");
  this->GetAxis(vtkAxis::LEFT)->SetTitle("power (radiance x sr x scene unit^2, summed over channels)");
  this->GetAxis(vtkAxis::RIGHT)->SetTitle("residual / emitted");
  for (int axis : { vtkAxis::LEFT, vtkAxis::RIGHT })
  {
    this->GetAxis(axis)->SetLogScale(true);
  }
}

void vtkLightFieldEnergyChart::SetEnergyTable(vtkTable* energy)
{
  this->Energy = energy;
  this->Rebuild();
}

void vtkLightFieldEnergyChart::SetObjectEnergyTable(vtkTable* objectEnergy)
{
  const char* names[4] = { "emitted", "absorbed_by_scene", "absorbed_by_object", "escaped" };
  double ledger[4] = { 0.0, 0.0, 0.0, 0.0 };
  bool has = objectEnergy && objectEnergy->GetNumberOfRows() > 0;
  for (int k = 0; has && k < 4; ++k)
  {
    vtkAbstractArray* column = objectEnergy->GetColumnByName(names[k]);
    has = column != nullptr;
    ledger[k] = has ? column->GetVariantValue(0).ToDouble() : 0.0;
  }
  if (has == this->HasObjectLedger && std::equal(ledger, ledger + 4, this->ObjectLedger))
  {
    return;
  }
  this->HasObjectLedger = has;
  std::copy(ledger, ledger + 4, this->ObjectLedger);
  if (this->Energy)
  {
    this->Rebuild();
  }
}

void vtkLightFieldEnergyChart::Rebuild()
{
  this->ClearPlots();
  this->Shown->Initialize();
  vtkTable* energy = this->Energy;
  vtkAbstractArray* iteration = energy ? energy->GetColumnByName("iteration") : nullptr;
  if (!iteration)
  {
    vtkErrorMacro("the table has no 'iteration' column: it must come from vtkLightFieldEnergy");
    return;
  }
  const vtkIdType rows = energy->GetNumberOfRows();
  auto column = [&](const char* name)
  {
    vtkNew<vtkDoubleArray> shown;
    shown->SetName(name);
    shown->SetNumberOfTuples(rows);
    this->Shown->AddColumn(shown);
    return shown.Get();
  };
  vtkDoubleArray* x = column("iteration");
  for (vtkIdType row = 0; row < rows; ++row)
  {
    x->SetValue(row, energy->GetValue(row, 0).ToDouble());
  }

  struct Line
  {
    const char* column;
    const char* label;
    unsigned char r, g, b;
    int corner;
    int level; // -1: the column per iteration; k: ObjectLedger[k] at every iteration
  };
  const Line lines[] = { { "emitted", "emitted", 230, 160, 30, 0, -1 },
    { "absorbed", "absorbed", 200, 60, 50, 0, -1 }, { "escaped", "escaped", 60, 130, 200, 0, -1 },
    { "unshot", "|unshot|", 120, 120, 120, 0, -1 }, { "residual", "residual (right)", 40, 160, 70, 1, -1 },
    { nullptr, "with object: emitted", 230, 160, 30, 0, 0 },
    { nullptr, "with object: absorbed by scene", 200, 60, 50, 0, 1 },
    { nullptr, "with object: absorbed by object", 150, 70, 190, 0, 2 },
    { nullptr, "with object: escaped", 60, 130, 200, 0, 3 } };
  for (const Line& line : lines)
  {
    vtkAbstractArray* source = line.column ? energy->GetColumnByName(line.column) : nullptr;
    if (line.level < 0 ? !source : !this->HasObjectLedger)
    {
      continue;
    }
    vtkDoubleArray* y = column(line.label);
    for (vtkIdType row = 0; row < rows; ++row)
    {
      const double value =
        std::abs(line.level < 0 ? source->GetVariantValue(row).ToDouble() : this->ObjectLedger[line.level]);
      y->SetValue(row, value > 0.0 ? value : std::numeric_limits<double>::quiet_NaN());
    }
    vtkPlot* plot = this->AddPlot(vtkChart::LINE);
    plot->SetInputData(this->Shown, "iteration", line.label);
    plot->SetColor(line.r, line.g, line.b, 255);
    plot->SetWidth(line.level < 0 ? 2.0 : 1.5);
    if (line.level >= 0)
    {
      plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    this->SetPlotCorner(plot, line.corner);
  }
  this->SetTitle(this->HasObjectLedger ? "Energy ledger of the propagation (dashed: with the object in the field)"
                                       : "Energy ledger of the propagation");
  this->RecalculateBounds();
  this->Modified();
}

void vtkLightFieldEnergyChart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rows shown: " << this->Shown->GetNumberOfRows() << "\n";
  os << indent << "Object ledger: " << (this->HasObjectLedger ? "shown" : "none") << "\n";
}
