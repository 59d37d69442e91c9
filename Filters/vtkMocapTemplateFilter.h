/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTemplateFilter.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapTemplateFilter
 * @brief   a motion template: learnt from example skeleton sequences, or read from a file
 *
 * Learns a motion template (Müller and Röder, SCA 2006; mocap::LearnTemplate) from the skeleton
 * sequences on input 0, one connection per example (vtkMocapReader outputs), on the feature
 * groups of Index (set A's default groups without one); or, with FileName set and no input,
 * reads a `.mocaptpl` file (mocap template learn). Output 0 is the template as image data:
 * Columns x Features points (x: time at 10 Hz, spacing 0.1 s; y: feature), point arrays
 * `Value` (0 to 1) and `Reliable` (1, or 0 for a masked cell), field data `Features`, `Label`,
 * `SearchFeatures`. vtkMocapTemplateHeatMap draws it; SaveTemplate writes it for `mocap query
 * --template`.
 *
 * The template's size is known only once it is learnt, so it is learnt (the inputs updated)
 * when the pipeline asks for the outputs' extents.
 */
#ifndef vtkMocapTemplateFilter_h
#define vtkMocapTemplateFilter_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkMocapIndex;
namespace mocap
{
struct MotionTemplate;
struct TemplateOptions;
}

class MOCAPFILTERS_EXPORT vtkMocapTemplateFilter : public vtkImageAlgorithm
{
public:
  static vtkMocapTemplateFilter* New();
  vtkTypeMacro(vtkMocapTemplateFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The index whose feature groups the template is learnt on (a template matches indexes with
   * the same groups). Default: none (set A's lower, upper and mix groups).
   */
  void SetIndex(vtkMocapIndex* index);
  vtkGetObjectMacro(Index, vtkMocapIndex);
  ///@}

  ///@{
  /**
   * A template file to read instead of learning; used when input 0 has no connection.
   * Default: none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * What the template is of, stored with it. Default: none.
   */
  vtkSetStringMacro(Label);
  vtkGetStringMacro(Label);
  ///@}

  ///@{
  /**
   * The template's parameters are the core's (TemplateParameters in Source/Query/
   * QueryParameters.h), as `mocap template learn` has them: SetParameter sets one by the command
   * line's key ("mask-deviation", "0.3"), GetParameter reads one as text; a value out of range
   * is refused when set by key, and when the filter runs.
   */
  bool SetParameter(const char* key, const char* value);
  std::string GetParameter(const char* key);
  ///@}

  ///@{
  /**
   * A cell whose examples spread (standard deviation) by this much or more is masked, 0 to 1.
   * Default: 0.25.
   */
  void SetMaskDeviation(double deviation);
  double GetMaskDeviation();
  ///@}

  ///@{
  /**
   * The searches the template's candidates come from, 1 to 64, each on the next
   * MaximumAutomaticFeatures features (1 to 64) chosen from the examples. Defaults: 5 and 1.
   */
  void SetSearches(int searches);
  int GetSearches();
  void SetMaximumAutomaticFeatures(int features);
  int GetMaximumAutomaticFeatures();
  ///@}

  /**
   * Writes the template of the last update to a `.mocaptpl` file; 0 (with an error) when there
   * is none or the file cannot be written.
   */
  int SaveTemplate(const char* fileName);

  /**
   * The template of the last update, or nullptr (C++ only).
   */
  const mocap::MotionTemplate* GetTemplate() const;

  vtkMTimeType GetMTime() override;

protected:
  vtkMocapTemplateFilter();
  ~vtkMocapTemplateFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkMocapTemplateFilter(const vtkMocapTemplateFilter&) = delete;
  void operator=(const vtkMocapTemplateFilter&) = delete;

  /// Learns or reads the template into Template; false after vtkErrorMacro.
  bool MakeTemplate(vtkInformationVector* inputs);

  vtkMocapIndex* Index = nullptr;
  char* FileName = nullptr;
  char* Label = nullptr;
  std::unique_ptr<mocap::TemplateOptions> Options; // the core's, its defaults the table's
  std::unique_ptr<mocap::MotionTemplate> Template;
};

#endif
