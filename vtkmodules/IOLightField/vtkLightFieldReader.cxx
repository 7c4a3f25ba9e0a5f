#include "vtkLightFieldReader.h"

#include "vtkObjectFactory.h"

#include "io/field_file.h"

#include <exception>
#include <stdexcept>

vtkStandardNewMacro(vtkLightFieldReader);

// From the file's metadata: a file that cannot be read is reported by
// RequestData, which reads it whole.
int vtkLightFieldReader::PlannedResolution()
{
  try
  {
    return vlf::readFieldFileInfo(this->FileName).parameters.resolution;
  }
  catch (const std::exception&)
  {
    return 0;
  }
}

vlf::LightField vtkLightFieldReader::MakeField(const vlf::Scene& scene)
{
  if (this->FileName.empty())
  {
    throw std::invalid_argument("no FileName to read");
  }
  return vlf::loadLightField(this->FileName, scene);
}

void vtkLightFieldReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
