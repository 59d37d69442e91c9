/*=========================================================================

  Program:   mocap
  Module:    vtkMocapSegmentPlot.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapSegmentPlot
 * @brief   renders a feature segmentation as binary strips over time (the paper, Fig. 4/5)
 *
 * Input: a per-frame feature table (vtkMocapFeatureFilter's output port 1: `Time`, one 0/1
 * column per feature, `FeatureCode`, field data `FeatureIds`). Output: an RGB vtkImageData of an
 * offscreen vtkChartXY: one strip per feature (filled where the feature is 1, the first feature
 * on top), under them a `segments` band coloured by each frame's `FeatureCode` as the trajectory
 * view colours it (vtkMocapCodeColors), thin vertical lines at the segment boundaries (frames
 * where the code of the plotted features changes), time in seconds along the bottom, a title. Write
 * it with vtkPNGWriter. Title, Width and Height as for vtkMocapTableChart; the title defaults to
 * "Feature segmentation" and the height to 300. The pipeline needs the image size before the table
 * exists, so the height is not derived from the number of strips; RecommendedHeight gives one
 * that fits.
 */
#ifndef vtkMocapSegmentPlot_h
#define vtkMocapSegmentPlot_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkMocapTableChart.h"

class MOCAPRENDERING_EXPORT vtkMocapSegmentPlot : public vtkMocapTableChart
{
public:
  static vtkMocapSegmentPlot* New();
  vtkTypeMacro(vtkMocapSegmentPlot, vtkMocapTableChart);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Comma-separated feature identifiers to plot, top to bottom. Default: none (every feature of
   * the table, in code order).
   */
  vtkSetStringMacro(FeatureNames);
  vtkGetStringMacro(FeatureNames);
  ///@}

  /**
   * A height that fits `features` strips: 90 + 34 per feature.
   */
  static int RecommendedHeight(int features) { return 90 + 34 * (features + 1); }

protected:
  vtkMocapSegmentPlot();
  ~vtkMocapSegmentPlot() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FeatureNames = nullptr;

private:
  vtkMocapSegmentPlot(const vtkMocapSegmentPlot&) = delete;
  void operator=(const vtkMocapSegmentPlot&) = delete;
};

#endif
