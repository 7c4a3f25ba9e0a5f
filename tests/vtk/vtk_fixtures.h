#pragma once
// Set-up the VTK tests share: the draft Cornell box built once per suite,
// the camera they look at it with, and the vlf command run as a child.
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldDataObject.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkSmartPointer.h"
#include "vtkVLFSceneReader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

inline const std::string cornellBoxPath = VLF_DATA_DIR "/scenes/cornell-box.obj";

// The draft Cornell box, read and built once for a suite whose tests only
// read it.
class DraftCornellBox : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    reader = vtkVLFSceneReader::New();
    reader->SetFileName(cornellBoxPath.c_str());
    builder = vtkLightFieldBuilder::New();
    builder->SetInputConnection(reader->GetOutputPort());
    builder->SetQualityToDraft();
    builder->Update();
  }
  static void TearDownTestSuite()
  {
    builder->Delete();
    reader->Delete();
  }
  static const vlf::Scene& scene() { return *builder->GetField()->GetScene(); }
  static const vlf::LightField& field() { return *builder->GetField()->GetField(); }

  static inline vtkVLFSceneReader* reader = nullptr;
  static inline vtkLightFieldBuilder* builder = nullptr;
};

// Looks from `eye` at `at`, y up, with a vertical field of view of
// `degrees`.
inline void aim(vtkCamera* camera, const double (&eye)[3], const double (&at)[3], double degrees)
{
  camera->SetPosition(eye[0], eye[1], eye[2]);
  camera->SetFocalPoint(at[0], at[1], at[2]);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(degrees);
}

#ifdef VLF_EXECUTABLE
struct Outcome
{
  int status;         // the exit status, -1 when it did not exit
  std::string output; // stdout and stderr
};

// Runs `vlf arguments` and waits for it.
inline Outcome runVlf(const std::string& arguments)
{
  const auto log = std::filesystem::temp_directory_path() / ("vlf_test_run_" + std::to_string(::getpid()) + ".log");
  const std::string command = std::string(VLF_EXECUTABLE) + " " + arguments + " > " + log.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  return { WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str() };
}
#endif

inline vtkSmartPointer<vtkImageData> readPng(const std::filesystem::path& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}
