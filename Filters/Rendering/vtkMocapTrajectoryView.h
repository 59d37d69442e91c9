/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTrajectoryView.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapTrajectoryView
 * @brief   renders chosen joints' trajectories in 3D, coloured by feature segment
 *
 * Input: vtkMocapSegmentationFilter's output port 0 (one polyline per joint and segment, cell
 * data `FeatureCode`, `JointIndex`, field data `JointNames`, `JointRoles`). Output: an RGB
 * vtkImageData rendered offscreen: the chosen joints' trajectories as lines coloured by the
 * segment's feature code with a categorical lookup table (one colour per distinct code, legend
 * with the codes), seen from an explicit camera around the trajectories' centre with +Y up.
 */
#ifndef vtkMocapTrajectoryView_h
#define vtkMocapTrajectoryView_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkMocapRenderedImage.h"

class MOCAPRENDERING_EXPORT vtkMocapTrajectoryView : public vtkMocapRenderedImage
{
public:
  static vtkMocapTrajectoryView* New();
  vtkTypeMacro(vtkMocapTrajectoryView, vtkMocapRenderedImage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A 3D scene: vector output as PDF, EPS or PS (see vtkMocapRenderedImage).
  bool IsScene3D() override { return true; }

  ///@{
  /**
   * Comma-separated joints to draw, by canonical role (rankle) or joint name (RightFoot).
   * Default: "rankle,lankle".
   */
  vtkSetStringMacro(Joints);
  vtkGetStringMacro(Joints);
  ///@}

  ///@{
  /**
   * The view title. Default: "Trajectories by feature segment".
   */
  vtkSetStringMacro(Title);
  vtkGetStringMacro(Title);
  ///@}

  ///@{
  /**
   * Image size in pixels. Default: 640 x 480.
   */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /**
   * Camera azimuth and elevation in degrees around the trajectories' centre, from the +Z side.
   * Default: 30 and 20.
   */
  vtkSetMacro(Azimuth, double);
  vtkGetMacro(Azimuth, double);
  vtkSetMacro(Elevation, double);
  vtkGetMacro(Elevation, double);
  ///@}

protected:
  vtkMocapTrajectoryView();
  ~vtkMocapTrajectoryView() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* Joints = nullptr;
  char* Title = nullptr;
  int Size[2] = { 640, 480 };
  double Azimuth = 30.0;
  double Elevation = 20.0;

private:
  vtkMocapTrajectoryView(const vtkMocapTrajectoryView&) = delete;
  void operator=(const vtkMocapTrajectoryView&) = delete;
};

#endif
