#include "vtkLightFieldToneMap.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"

#include "io/image.h"

vtkStandardNewMacro(vtkLightFieldToneMap);

vtkLightFieldToneMap::vtkLightFieldToneMap()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "radiance");
}

int vtkLightFieldToneMap::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkLightFieldToneMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  output->ShallowCopy(input);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* radiance = this->GetInputArrayToProcess(0, inputVector, association);
  if (!radiance)
  {
    vtkErrorMacro("no radiance array to tone-map (the input has no array of the name set with "
                  "SetInputArrayToProcess; the default is the point array 'radiance')");
    return 0;
  }
  const int components = radiance->GetNumberOfComponents();
  if (components != 1 && components != 3)
  {
    vtkErrorMacro("array '" << (radiance->GetName() ? radiance->GetName() : "") << "' has " << components
                            << " components; a radiance has 3 (or 1 for grey)");
    return 0;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("only point or cell arrays can be tone-mapped");
    return 0;
  }
  vtkDataSetAttributes* attributes = output->GetAttributes(
    association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? vtkDataObject::CELL : vtkDataObject::POINT);

  const vtkIdType tuples = radiance->GetNumberOfTuples();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName(this->OutputArrayName.c_str());
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(tuples);
  for (vtkIdType i = 0; i < tuples; ++i)
  {
    for (int channel = 0; channel < 3; ++channel)
    {
      const double linear = radiance->GetComponent(i, components == 3 ? channel : 0);
      // vlf::Image stores floats: round as the PNG writer does.
      colours->SetTypedComponent(i, channel, vlf::toSrgb8(static_cast<float>(linear), this->Exposure));
    }
  }
  attributes->AddArray(colours);
  attributes->SetActiveScalars(this->OutputArrayName.c_str());
  return 1;
}

void vtkLightFieldToneMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
}
