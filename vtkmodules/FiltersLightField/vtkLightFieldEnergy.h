/**
 * @class   vtkLightFieldEnergy
 * @brief   the energy ledger of a field's propagation, as a table
 *
 * Input port 0: a vtkLightFieldDataObject. Output: a vtkTable with one row
 * per iteration of the propagation (the first for the emission alone) and
 * the columns `iteration`, `emitted`, `absorbed`, `escaped`, `unshot`,
 * `quadrature` (power, summed over the colour channels; unshot is the signed
 * residual power and quadrature the direct light's discretisation error,
 * vlf::LedgerEntry, so emitted = absorbed + escaped + unshot + quadrature)
 * and `residual` (the largest over the
 * channels of the absolute residual power relative to the emitted power).
 */
#ifndef vtkLightFieldEnergy_h
#define vtkLightFieldEnergy_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkLightFieldAlgorithm.h"
#include "vtkTable.h" // for the output getters

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldEnergy : public vtkLightFieldAlgorithm
{
public:
  static vtkLightFieldEnergy* New();
  vtkTypeMacro(vtkLightFieldEnergy, vtkLightFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkTable* GetOutput() { return vtkTable::SafeDownCast(this->GetOutputDataObject(0)); }

protected:
  vtkLightFieldEnergy();
  ~vtkLightFieldEnergy() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
