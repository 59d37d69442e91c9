/*=========================================================================

  Program:   mocap
  Module:    vtkMocapCodeColors.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapCodeColors
 * @brief   a segment code's colour and name, the same in every figure (not wrapped)
 *
 * The colour is a function of the code alone, so that one code has one colour in the strip plot,
 * the trajectory view and any two figures: code 0 (no feature on) is grey (0.62); any other code
 * c has the hue frac(c x 0.618034) (the golden ratio's conjugate spreads neighbouring codes
 * around the colour wheel), saturation 0.75 and value 0.8. A code's name lists the features that
 * are on in it. The trajectory view's legend names up to twelve codes; past twelve, the eleven
 * covering the most frames and a line counting the rest.
 */
#ifndef vtkMocapCodeColors_h
#define vtkMocapCodeColors_h

#include "MocapRenderingModule.h" // For export macro

#include <cstdint> // For std::uint64_t
#include <string>  // For std::string
#include <vector>  // For std::vector

class MOCAPRENDERING_EXPORT vtkMocapCodeColors
{
public:
  /// The colour of `code`, RGB in [0, 1].
  static void Color(std::uint64_t code, double rgb[3]);
  /// The features on in `code`, by the identifiers of bit 0, 1, ... without their set prefix
  /// ("footRightBack + footLeftBack"; past two, "a + b + 4 more"), or "none on".
  static std::string Name(std::uint64_t code, const std::vector<std::string>& featureIds);
};

#endif
