#include "vtkLightFieldEnergy.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLightFieldDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include "field/light_field.h"

vtkStandardNewMacro(vtkLightFieldEnergy);

vtkLightFieldEnergy::vtkLightFieldEnergy()
{
  this->SetPortTypes({ "vtkLightFieldDataObject" }, { "vtkTable" });
}

int vtkLightFieldEnergy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* table = vtkTable::GetData(outputVector);
  return this->FillOutputs(outputVector,
    [&]
    {
      const std::vector<vlf::LedgerEntry>& ledger = this->InputField(inputVector).GetField()->solution.ledger;
      const auto rows = static_cast<vtkIdType>(ledger.size());

      auto iteration = vtkSmartPointer<vtkIntArray>::New();
      iteration->SetName("iteration");
      iteration->SetNumberOfTuples(rows);
      table->AddColumn(iteration);
      auto column = [&](const char* name)
      {
        auto array = vtkSmartPointer<vtkDoubleArray>::New();
        array->SetName(name);
        array->SetNumberOfTuples(rows);
        table->AddColumn(array);
        return array;
      };
      auto emitted = column("emitted");
      auto absorbed = column("absorbed");
      auto escaped = column("escaped");
      auto unshot = column("unshot");
      auto quadrature = column("quadrature");
      auto residual = column("residual");
      auto channelSum = [](const glm::dvec3& v) { return v.x + v.y + v.z; };
      for (vtkIdType row = 0; row < rows; ++row)
      {
        const vlf::LedgerEntry& entry = ledger[static_cast<std::size_t>(row)];
        iteration->SetValue(row, entry.iteration);
        emitted->SetValue(row, channelSum(entry.emitted));
        absorbed->SetValue(row, channelSum(entry.absorbed));
        escaped->SetValue(row, channelSum(entry.escaped));
        unshot->SetValue(row, channelSum(entry.unshot));
        quadrature->SetValue(row, channelSum(entry.quadrature));
        residual->SetValue(row, entry.residual);
      }
    });
}

void vtkLightFieldEnergy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
