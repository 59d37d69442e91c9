/*=========================================================================

  Program:   mocap
  Module:    vtkMocapGrowthPlot.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapGrowthPlot
 * @brief   renders how measures grow with a size, log-log, each relative to its first value
 *
 * Input: a vtkTable whose first column is the size (corpus copies, as `mocap bench growth`
 * writes it) and whose every other numeric column is a measure at those sizes (seconds, bytes,
 * ...). Each measure is drawn divided by its value at the first size, so measures of any unit
 * share one axis, beside a dashed line of slope 1 ("linear"): a measure along it grows as the
 * size, one below it slower. Both axes are logarithmic. Sizes and values must be positive.
 * Output: an RGB vtkImageData of an offscreen vtkChartXY; write it with vtkPNGWriter. Title,
 * Width and Height as for vtkMocapTableChart; the title defaults to "Growth with the corpus".
 */
#ifndef vtkMocapGrowthPlot_h
#define vtkMocapGrowthPlot_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkMocapTableChart.h"

class MOCAPRENDERING_EXPORT vtkMocapGrowthPlot : public vtkMocapTableChart
{
public:
  static vtkMocapGrowthPlot* New();
  vtkTypeMacro(vtkMocapGrowthPlot, vtkMocapTableChart);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The horizontal axis' title. Default: the first column's name.
   */
  vtkSetStringMacro(SizeTitle);
  vtkGetStringMacro(SizeTitle);
  ///@}

protected:
  vtkMocapGrowthPlot();
  ~vtkMocapGrowthPlot() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* SizeTitle = nullptr;

private:
  vtkMocapGrowthPlot(const vtkMocapGrowthPlot&) = delete;
  void operator=(const vtkMocapGrowthPlot&) = delete;
};

#endif
