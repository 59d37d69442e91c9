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
 * both axes from 0 to 1. Write it with vtkPNGWriter.
 */
#ifndef vtkMocapPrecisionRecallPlot_h
#define vtkMocapPrecisionRecallPlot_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class MOCAPFILTERS_EXPORT vtkMocapPrecisionRecallPlot : public vtkImageAlgorithm
{
public:
  static vtkMocapPrecisionRecallPlot* New();
  vtkTypeMacro(vtkMocapPrecisionRecallPlot, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The plot title. Default: "Precision and recall".
   */
  vtkSetStringMacro(Title);
  vtkGetStringMacro(Title);
  ///@}

  ///@{
  /**
   * The curve drawn thick and black. Default: "overall".
   */
  vtkSetStringMacro(HighlightedCurve);
  vtkGetStringMacro(HighlightedCurve);
  ///@}

  ///@{
  /**
   * Image size in pixels. Default: 800 x 600.
   */
  vtkSetClampMacro(Width, int, 64, 8192);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 64, 8192);
  vtkGetMacro(Height, int);
  ///@}

protected:
  vtkMocapPrecisionRecallPlot();
  ~vtkMocapPrecisionRecallPlot() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* Title = nullptr;
  char* HighlightedCurve = nullptr;
  int Width = 800;
  int Height = 600;

private:
  vtkMocapPrecisionRecallPlot(const vtkMocapPrecisionRecallPlot&) = delete;
  void operator=(const vtkMocapPrecisionRecallPlot&) = delete;
};

#endif
