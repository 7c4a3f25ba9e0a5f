#pragma once
// Observers for tests of VTK objects: what they report and how often.
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <string>
#include <vector>

// Counts the events of one kind an object invokes; for StartEvent, that is
// how many times its RequestData ran.
class EventCounter
{
public:
  EventCounter(vtkObject* object, unsigned long event)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<EventCounter*>(self)->Count; });
    object->AddObserver(event, this->Callback);
  }
  int Count = 0;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

// Records the error messages of an object instead of printing them.
class ErrorRecorder
{
public:
  explicit ErrorRecorder(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* message)
      { static_cast<ErrorRecorder*>(self)->Messages.emplace_back(static_cast<const char*>(message)); });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
  std::vector<std::string> Messages;

private:
  vtkNew<vtkCallbackCommand> Callback;
};
