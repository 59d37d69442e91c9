/*=========================================================================

  Program:   mocap
  Module:    vtkMocapSegmentationFilter.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapSegmentationFilter
 * @brief   splits a featured skeleton sequence into its adaptive feature segments
 *
 * Input: the output of vtkMocapFeatureFilter (point array `FeatureCode`, field data
 * `FeatureIds`, `JointNames`, `FrameRate`). F-segments are the maximal runs of frames with equal
 * feature codes.
 *
 * Output port 0: the same points, with each joint trajectory split into one polyline per segment
 * (joint-major: all segments of joint 0, then joint 1, ...). A segment's polyline runs from its
 * first frame to the first frame of the next segment, so the pieces join into the whole
 * trajectory. Cell data: `SegmentIndex`, `FeatureCode`, `StartFrame`, `EndFrame` (inclusive,
 * the segment's own last frame) and `JointIndex`, so a mapper colours trajectories by segment.
 * Output port 1: a vtkTable with one row per segment: `SegmentIndex`, `StartFrame`, `EndFrame`,
 * `Frames`, `StartTime`, `EndTime`, `FeatureCode` and one 0/1 column per feature.
 */
#ifndef vtkMocapSegmentationFilter_h
#define vtkMocapSegmentationFilter_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkTable;

class MOCAPFILTERS_EXPORT vtkMocapSegmentationFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkMocapSegmentationFilter* New();
  vtkTypeMacro(vtkMocapSegmentationFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The segment table (output port 1).
   */
  vtkTable* GetSegmentTable();

protected:
  vtkMocapSegmentationFilter();
  ~vtkMocapSegmentationFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkMocapSegmentationFilter(const vtkMocapSegmentationFilter&) = delete;
  void operator=(const vtkMocapSegmentationFilter&) = delete;
};

#endif
