/**
 * @class   vtkLightFieldBuilder
 * @brief   builds the virtual light field of a static scene
 *
 * Ports as every vtkLightFieldProducer's: the scene in, the element mesh and
 * the field out.
 *
 * The parameters start from a Quality preset scaled to the scene; any
 * parameter set above 0 overrides its preset value.
 *
 * ProgressEvent follows the tracing of the subfields, which is most of the
 * work, over [0, 0.9]; the transport assembly and propagation that follow
 * report nothing until the pipeline's final 1. The events are invoked from a
 * TBB worker thread (see vtkLightFieldAlgorithm::MakeProgressObserver).
 * Setting AbortExecute from a ProgressEvent observer stops the build and
 * leaves both outputs empty.
 */
#ifndef vtkLightFieldBuilder_h
#define vtkLightFieldBuilder_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkLightFieldProducer.h"

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldBuilder : public vtkLightFieldProducer
{
public:
  static vtkLightFieldBuilder* New();
  vtkTypeMacro(vtkLightFieldBuilder, vtkLightFieldProducer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The preset the parameters start from (default: DEFAULT).
   */
  enum QualityPreset { DRAFT = 0, DEFAULT = 1, HIGH = 2 };
  vtkSetClampMacro(Quality, int, DRAFT, HIGH);
  vtkGetMacro(Quality, int);
  void SetQualityToDraft() { this->SetQuality(DRAFT); }
  void SetQualityToDefault() { this->SetQuality(DEFAULT); }
  void SetQualityToHigh() { this->SetQuality(HIGH); }
  const char* GetQualityAsString() const;
  ///@}

  ///@{
  /**
   * Number of directions (rounded to a HEALPix count 12 nside^2); 0: preset.
   */
  vtkSetClampMacro(Directions, int, 0, VTK_INT_MAX);
  vtkGetMacro(Directions, int);
  ///@}

  ///@{
  /**
   * Rays per side of each parallel subfield; 0: preset.
   */
  vtkSetClampMacro(Resolution, int, 0, VTK_INT_MAX);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Size of the surface elements, in scene units; 0: preset.
   */
  vtkSetClampMacro(ElementSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ElementSize, double);
  ///@}

  ///@{
  /**
   * Stop propagating when the residual power is below this fraction of the
   * emitted power; 0: preset.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Shadow rays per element side for the light straight from the emitters
   * (0: the field carries it too); -1 (the default): preset.
   */
  vtkSetClampMacro(DirectSamples, int, -1, VTK_INT_MAX);
  vtkGetMacro(DirectSamples, int);
  ///@}

  ///@{
  /**
   * Refuse to build a field estimated above this many bytes; 0 (the
   * default): the memory available.
   */
  vtkSetMacro(MemoryLimit, vtkTypeUInt64);
  vtkGetMacro(MemoryLimit, vtkTypeUInt64);
  ///@}

  ///@{
  /**
   * Also show the core's progress bar on the terminal (default: off).
   */
  vtkSetMacro(PrintProgress, bool);
  vtkGetMacro(PrintProgress, bool);
  vtkBooleanMacro(PrintProgress, bool);
  ///@}

protected:
  vtkLightFieldBuilder() = default;
  ~vtkLightFieldBuilder() override = default;

  vlf::LightField MakeField(const vlf::Scene& scene) override;
  int PlannedResolution() override;

  int Quality = DEFAULT;
  int Directions = 0;
  int Resolution = 0;
  double ElementSize = 0.0;
  double Tolerance = 0.0;
  int DirectSamples = -1;
  vtkTypeUInt64 MemoryLimit = 0;
  bool PrintProgress = false;
};

#endif
