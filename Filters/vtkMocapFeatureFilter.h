/*=========================================================================

  Program:   mocap
  Module:    vtkMocapFeatureFilter.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapFeatureFilter
 * @brief   evaluates boolean relational features on a skeleton sequence
 *
 * Input: a skeleton sequence (vtkMocapReader's output, see vtkMocapPolyData). The selected
 * features of Müller and Röder (set A: 31 features of the 2005 papers; set B: 39 motion-template
 * features) are evaluated per frame with body-relative thresholds and hysteresis.
 *
 * Output port 0: the input polydata with point arrays `FeatureCode` (the frame's code,
 * sum of 2^i b_i, a vtkTypeUInt64Array: exact for up to 64 features, and any mapper colours by
 * it; read it with vtkMocapPolyData::FeatureCode) and one unsigned char array per feature
 * named by its identifier (e.g. `A.kneeRightAngle`); every point carries its frame's values.
 * Field data `FeatureIds` lists the features in code order.
 * Output port 1: a vtkTable with one row per frame: `Frame`, `Time`, one column per feature,
 * `FeatureCode`.
 */
#ifndef vtkMocapFeatureFilter_h
#define vtkMocapFeatureFilter_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkNew.h"             // For vtkNew
#include "vtkPolyData.h"        // For the featured sequence kept
#include "vtkPolyDataAlgorithm.h"
#include "vtkTable.h" // For the frame table kept

class vtkTable;
namespace mocap
{
struct FeatureSelectionOptions;
}

class MOCAPFILTERS_EXPORT vtkMocapFeatureFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkMocapFeatureFilter* New();
  vtkTypeMacro(vtkMocapFeatureFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The feature set: "A" or "B". Used alone it selects the whole set. Default: "A".
   */
  vtkSetStringMacro(FeatureSet);
  vtkGetStringMacro(FeatureSet);
  ///@}

  ///@{
  /**
   * A feature group of the set: A.lower, A.upper, A.mix, B.upper, B.lower, B.mix. Ignored when
   * FeatureNames is set. Default: none (the whole set).
   */
  vtkSetStringMacro(FeatureGroup);
  vtkGetStringMacro(FeatureGroup);
  ///@}

  ///@{
  /**
   * Comma-separated feature identifiers (A.kneeRightAngle,...; names without a set prefix are
   * taken from FeatureSet), in code order. Default: none (use the group or set).
   */
  vtkSetStringMacro(FeatureNames);
  vtkGetStringMacro(FeatureNames);
  ///@}

  enum QuirkVariants
  {
    BODY_RELATIVE = 0,
    FAITHFUL = 1
  };

  ///@{
  /**
   * How the quirk features A10, A11 and A27 are computed: BODY_RELATIVE (intended hysteresis,
   * body-relative root threshold) or FAITHFUL (as the authors' toolbox code computes them).
   * Default: BODY_RELATIVE.
   */
  vtkSetClampMacro(QuirkVariant, int, BODY_RELATIVE, FAITHFUL);
  vtkGetMacro(QuirkVariant, int);
  void SetQuirkVariantToBodyRelative() { this->SetQuirkVariant(BODY_RELATIVE); }
  void SetQuirkVariantToFaithful() { this->SetQuirkVariant(FAITHFUL); }
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The selection these properties name, as the core takes it (C++ only; their names and
   * defaults are FeatureSelectionParameters.h's).
   */
  mocap::FeatureSelectionOptions GetSelectionOptions() const;
#endif

  ///@{
  /**
   * When on, port 0 outputs the whole featured sequence at any requested time, and no time
   * steps are published. Default: off: asked for a time step, port 0 outputs that frame's pose
   * (vtkMocapTimeSteps) with its feature arrays, computed over the whole sequence, which the
   * filter always asks its input for; port 1 is always the whole table.
   */
  vtkSetMacro(WholeSequence, bool);
  vtkGetMacro(WholeSequence, bool);
  vtkBooleanMacro(WholeSequence, bool);
  ///@}

  /**
   * The per-frame table (output port 1).
   */
  vtkTable* GetFrameTable();

protected:
  vtkMocapFeatureFilter();
  ~vtkMocapFeatureFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FeatureSet = nullptr;
  char* FeatureGroup = nullptr;
  char* FeatureNames = nullptr;
  int QuirkVariant = BODY_RELATIVE;
  bool WholeSequence = false;
  // The featured sequence and frame table computed last, kept while the input and the properties
  // stay as they were (the time steps of an animation).
  bool ComputeFeatures(vtkPolyData* input);
  vtkNew<vtkPolyData> Featured;
  vtkNew<vtkTable> Frames;
  vtkTimeStamp FeaturedTime;

private:
  vtkMocapFeatureFilter(const vtkMocapFeatureFilter&) = delete;
  void operator=(const vtkMocapFeatureFilter&) = delete;
};

#endif
