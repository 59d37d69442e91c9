/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTableChart.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapTableChart
 * @brief   abstract: renders a vtkTable as an offscreen chart image
 *
 * What the chart filters share: one vtkTable input, an RGB vtkImageData output of Width x
 * Height pixels (known before the data, so downstream writers can be set up), and a Title.
 * Subclasses draw the chart in RequestData (vtkMocapPrecisionRecallPlot, vtkMocapGrowthPlot).
 */
#ifndef vtkMocapTableChart_h
#define vtkMocapTableChart_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkMocapRenderedImage.h"

class MOCAPRENDERING_EXPORT vtkMocapTableChart : public vtkMocapRenderedImage
{
public:
  vtkTypeMacro(vtkMocapTableChart, vtkMocapRenderedImage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The chart's title.
   */
  vtkSetStringMacro(Title);
  vtkGetStringMacro(Title);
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
  vtkMocapTableChart();
  ~vtkMocapTableChart() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* Title = nullptr;
  int Width = 800;
  int Height = 600;

private:
  vtkMocapTableChart(const vtkMocapTableChart&) = delete;
  void operator=(const vtkMocapTableChart&) = delete;
};

#endif
