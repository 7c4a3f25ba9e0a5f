#include "vtkLightFieldAlgorithm.h"

#include "vtkDataObjectTypes.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightFieldDataObject.h"
#include "vtkSmartPointer.h"

#include "util/error.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

vtkLightFieldAlgorithm::vtkLightFieldAlgorithm()
{
  this->SetPortTypes({ "vtkLightFieldDataObject" }, { "" });
}

void vtkLightFieldAlgorithm::SetPortTypes(std::vector<std::string> inputs, std::vector<std::string> outputs)
{
  this->InputTypes = std::move(inputs);
  this->OutputTypes = std::move(outputs);
  this->SetNumberOfInputPorts(static_cast<int>(this->InputTypes.size()));
  this->SetNumberOfOutputPorts(static_cast<int>(this->OutputTypes.size()));
}

vtkTypeBool vtkLightFieldAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkLightFieldAlgorithm::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    const char* type = this->GetOutputPortInformation(port)->Get(vtkDataObject::DATA_TYPE_NAME());
    vtkInformation* info = outputVector->GetInformationObject(port);
    vtkDataObject* output = info->Get(vtkDataObject::DATA_OBJECT());
    if (!type || (output && output->IsA(type)))
    {
      continue;
    }
    vtkSmartPointer<vtkDataObject> created;
    if (std::string(type) == "vtkLightFieldDataObject")
    {
      created = vtkSmartPointer<vtkLightFieldDataObject>::New();
    }
    else
    {
      created.TakeReference(vtkDataObjectTypes::NewDataObject(type));
    }
    if (!created)
    {
      vtkErrorMacro("cannot create an output of type " << type << " for port " << port);
      return 0;
    }
    info->Set(vtkDataObject::DATA_OBJECT(), created);
  }
  return 1;
}

int vtkLightFieldAlgorithm::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

int vtkLightFieldAlgorithm::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

int vtkLightFieldAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), this->InputTypes[static_cast<std::size_t>(port)].c_str());
  return 1;
}

int vtkLightFieldAlgorithm::FillOutputPortInformation(int port, vtkInformation* info)
{
  const std::string& type = this->OutputTypes[static_cast<std::size_t>(port)];
  if (!type.empty())
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), type.c_str());
  }
  return 1;
}

vtkLightFieldDataObject& vtkLightFieldAlgorithm::InputField(vtkInformationVector** inputVector)
{
  vtkLightFieldDataObject* input = vtkLightFieldDataObject::GetData(inputVector[0]);
  if (!input || !input->HasField())
  {
    throw std::invalid_argument("the input holds no light field (connect output port 1 of a vtkLightFieldBuilder "
                                "or vtkLightFieldReader that succeeded)");
  }
  return *input;
}

std::function<void(double)> vtkLightFieldAlgorithm::MakeProgressObserver(double from, double to)
{
  // Shared by the copies each phase of the core makes of the observer.
  auto reported = std::make_shared<double>(from);
  return [this, from, to, reported](double fraction)
  {
    if (this->GetAbortExecute())
    {
      if (fraction < 1.0)
      {
        throw Aborted{};
      }
      return;
    }
    // Several phases of the core may each report 0..1: never go backwards.
    *reported = std::max(*reported, from + (to - from) * std::clamp(fraction, 0.0, 1.0));
    this->UpdateProgress(*reported);
  };
}

int vtkLightFieldAlgorithm::RunCore(const std::function<void()>& work)
{
  try
  {
    work();
  }
  catch (const Aborted&)
  {
    return 1;
  }
  catch (const vlf::ParameterError& e)
  {
    vtkErrorMacro(<< e.namedAs(this->PropertyOf(e.parameter())));
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

int vtkLightFieldAlgorithm::FillOutputs(vtkInformationVector* outputVector, const std::function<void()>& work)
{
  auto empty = [&]
  {
    for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    {
      if (vtkDataObject* output = outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
      {
        output->Initialize();
      }
    }
  };
  empty();
  const int done = this->RunCore(work);
  if (!done)
  {
    empty();
  }
  return done;
}

std::string vtkLightFieldAlgorithm::PropertyOf(const std::string& parameter) const
{
  std::string property = parameter;
  if (!property.empty())
  {
    property[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(property[0])));
  }
  return property;
}

void vtkLightFieldAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
