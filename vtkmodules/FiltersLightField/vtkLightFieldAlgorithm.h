/**
 * @class   vtkLightFieldAlgorithm
 * @brief   superclass of the algorithms that produce or consume a light field
 *
 * Dispatches the pipeline requests to RequestDataObject, RequestInformation
 * and RequestData. RequestDataObject creates each output of the type its port
 * declares (vtkDataObject::DATA_TYPE_NAME), vtkLightFieldDataObject included,
 * which vtkDataObjectTypes cannot make. Each filter declares the types of its
 * ports in its constructor (SetPortTypes); by default there is one input
 * port, which takes a vtkLightFieldDataObject, and one output port, of no
 * declared type.
 *
 * RequestData runs the core through FillOutputs, which reports its errors;
 * long work reports progress and can be aborted through MakeProgressObserver.
 */
#ifndef vtkLightFieldAlgorithm_h
#define vtkLightFieldAlgorithm_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkAlgorithm.h"

#include <functional>
#include <string>
#include <vector>

class vtkLightFieldDataObject;

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldAlgorithm : public vtkAlgorithm
{
public:
  vtkTypeMacro(vtkLightFieldAlgorithm, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The data object on output port `port`.
   */
  vtkDataObject* GetOutput() { return this->GetOutput(0); }
  vtkDataObject* GetOutput(int port) { return this->GetOutputDataObject(port); }
  ///@}

  /**
   * Connects a data object to input port 0 without a pipeline upstream.
   */
  void SetInputData(vtkDataObject* input) { this->SetInputDataInternal(0, input); }

protected:
  vtkLightFieldAlgorithm();
  ~vtkLightFieldAlgorithm() override = default;

  virtual int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  virtual int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  virtual int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  /**
   * The data type each input port requires and each output port makes,
   * which also set how many ports there are; an empty output type declares
   * none.
   */
  void SetPortTypes(std::vector<std::string> inputs, std::vector<std::string> outputs);

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  /**
   * The field on input port 0; throws std::invalid_argument, which
   * FillOutputs reports, when there is none.
   */
  vtkLightFieldDataObject& InputField(vtkInformationVector** inputVector);

  /**
   * Thrown by the observer of MakeProgressObserver when AbortExecute is set;
   * RequestData catches it and leaves its outputs empty.
   */
  struct Aborted
  {
  };

  /**
   * A vlf::Progress observer that maps the fraction done of the core's work
   * onto [from, to] of this algorithm's progress. The core calls it from a TBB
   * worker thread, never two at once and never going backwards, so the
   * ProgressEvent observers of this algorithm run on that thread too: they
   * must not touch rendering or other thread-bound state (set AbortExecute,
   * record the value, or post to the main thread). When AbortExecute is set,
   * the next call throws Aborted, which stops the work; the final call at
   * 1.0 never throws, because the core makes it from a destructor.
   */
  std::function<void(double)> MakeProgressObserver(double from, double to);

  /**
   * Runs `work`, the part of RequestData that calls vlf's core, and returns
   * 1; when the core throws, reports its message with vtkErrorMacro and
   * returns 0 (Aborted returns 1, the outputs as `work` left them). A bad
   * parameter (vlf::ParameterError) is named as this filter's property
   * (PropertyOf).
   */
  int RunCore(const std::function<void()>& work);

  /**
   * RequestData's frame: empties every output, runs `work`, which fills
   * them, through RunCore, and empties them again when it fails, so that a
   * failed execution leaves no partial output.
   */
  int FillOutputs(vtkInformationVector* outputVector, const std::function<void()>& work);

  /**
   * The property a parameter of the core is set through. The core's names
   * are the properties' with a small first letter ("elementSize" is
   * ElementSize); a filter whose properties are named otherwise says so.
   */
  virtual std::string PropertyOf(const std::string& parameter) const;

private:
  std::vector<std::string> InputTypes, OutputTypes;
};

#endif
