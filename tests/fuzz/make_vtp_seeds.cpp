// Writes the seeds of the vtp_scene fuzz target: each OBJ scene given,
// converted as the VTK layer converts scenes (polyDataFromScene), in VTK's
// three XML data modes. Usage: make_vtp_seeds OUT_FOLDER SCENE.obj...
// (tests/fuzz/README.md).
#include "geometry/obj_loader.h"
#include "vtkVLFSceneConversion.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: make_vtp_seeds OUT_FOLDER SCENE.obj...\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  for (int a = 2; a < argc; ++a) {
    const std::filesystem::path obj = argv[a];
    const vtkSmartPointer<vtkPolyData> polyData = vlf::polyDataFromScene(vlf::loadObj(obj, true));
    // Text numbers, base64 inline, and zlib-compressed appended raw bytes
    // (VTK's default): each mode is a different parser of the reader.
    for (const char* mode : {"ascii", "binary", "appended"}) {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(polyData);
      const std::string m = mode;
      if (m == "ascii") writer->SetDataModeToAscii();
      if (m == "binary") {
        writer->SetDataModeToBinary();
        writer->SetCompressorTypeToNone();
      }
      if (m == "appended") writer->SetDataModeToAppended();
      const std::filesystem::path file = out / (obj.stem().string() + "-" + m + ".vtp");
      writer->SetFileName(file.c_str());
      if (writer->Write() != 1) {
        std::cerr << "make_vtp_seeds: cannot write " << file << "\n";
        return 1;
      }
      std::cout << file.string() << "\n";
    }
  }
  return 0;
}
