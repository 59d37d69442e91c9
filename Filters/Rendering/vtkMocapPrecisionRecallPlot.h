/*=========================================================================

  Program:   mocap
  Module:    vtkMocapPrecisionRecallPlot.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapPrecisionRecallPlot
 * @brief   renders precision/recall curves of a retrieval evaluation
 *
 * Input: a vtkTable whose first column, `Recall`, holds the recall levels and whose every other
 * numeric column is one curve of precisions at those levels (as `mocap eval --plot` writes:
 * `overall`, then one column per class). Output: an RGB vtkImageData of an offscreen vtkChartXY,
 * one line per curve with a legend, the column named by HighlightedCurve drawn thick and black,
 * both axes from 0 to 1. Write it with vtkPNGWriter. Title, Width and Height as for
 * vtkMocapTableChart; the title defaults to "Precision and recall".
 */
#ifndef vtkMocapPrecisionRecallPlot_h
#define vtkMocapPrecisionRecallPlot_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkMocapTableChart.h"

class MOCAPRENDERING_EXPORT vtkMocapPrecisionRecallPlot : public vtkMocapTableChart
{
public:
  static vtkMocapPrecisionRecallPlot* New();
  vtkTypeMacro(vtkMocapPrecisionRecallPlot, vtkMocapTableChart);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The curve drawn thick and black. Default: "overall".
   */
  vtkSetStringMacro(HighlightedCurve);
  vtkGetStringMacro(HighlightedCurve);
  ///@}

protected:
  vtkMocapPrecisionRecallPlot();
  ~vtkMocapPrecisionRecallPlot() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* HighlightedCurve = nullptr;

private:
  vtkMocapPrecisionRecallPlot(const vtkMocapPrecisionRecallPlot&) = delete;
  void operator=(const vtkMocapPrecisionRecallPlot&) = delete;
};

#endif
