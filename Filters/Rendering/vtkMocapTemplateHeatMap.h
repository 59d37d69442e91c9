/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTemplateHeatMap.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapTemplateHeatMap
 * @brief   a motion template drawn as in the paper's figures: features by time
 *
 * Input: vtkMocapTemplateFilter's image (point arrays `Value` and `Reliable`, one point per
 * column and feature). Output: an RGB image, a CellSize square per cell, the first feature on
 * top and time to the right, white (0) to dark blue (1), masked cells pale red. Write it with
 * vtkPNGWriter.
 */
#ifndef vtkMocapTemplateHeatMap_h
#define vtkMocapTemplateHeatMap_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class MOCAPRENDERING_EXPORT vtkMocapTemplateHeatMap : public vtkImageAlgorithm
{
public:
  static vtkMocapTemplateHeatMap* New();
  vtkTypeMacro(vtkMocapTemplateHeatMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Pixels per cell side. Default: 8.
   */
  vtkSetClampMacro(CellSize, int, 1, 64);
  vtkGetMacro(CellSize, int);
  ///@}

protected:
  vtkMocapTemplateHeatMap() = default;
  ~vtkMocapTemplateHeatMap() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkMocapTemplateHeatMap(const vtkMocapTemplateHeatMap&) = delete;
  void operator=(const vtkMocapTemplateHeatMap&) = delete;

  int CellSize = 8;
};

#endif
