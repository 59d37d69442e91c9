/*=========================================================================

  Program:   mocap
  Module:    vtkMocapGroundGrid.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapGroundGrid
 * @brief   a floor grid in round steps of the recording's units (not wrapped)
 *
 * What the 3D views (the trajectory view, the motion viewer) stand their motions on: light grey
 * lines every step over a rectangle of the floor, the step 1, 2 or 5 times a power of ten.
 */
#ifndef vtkMocapGroundGrid_h
#define vtkMocapGroundGrid_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkSmartPointer.h"      // For vtkSmartPointer

#include <string> // For std::string

class vtkActor;
class vtkFieldData;

class MOCAPRENDERING_EXPORT vtkMocapGroundGrid
{
public:
  /// The grid step for `bounds` (x0, x1, y0, y1, z0, z1): 1, 2 or 5 times a power of ten,
  /// about a sixth of the longer of the x and z spans; widens bounds in x and z to whole steps.
  static double Fit(double bounds[6]);
  /// A step as a caption writes it: 20, 0.5, 2e+03.
  static std::string Format(double step);
  /// " (1.13 m)": `step` file units in centimetres or metres when the sequence's field data says
  /// what a unit measures (`CentimetresPerUnit`, from an ASF); empty when it does not.
  static std::string InCentimetres(double step, vtkFieldData* fieldData);
  /// Lines every `step` over x in bounds[0..1] and z in bounds[4..5] at height `y`.
  static vtkSmartPointer<vtkActor> Actor(const double bounds[6], double y, double step);
};

#endif
