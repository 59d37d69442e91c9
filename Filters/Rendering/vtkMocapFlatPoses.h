/*=========================================================================

  Program:   mocap
  Module:    vtkMocapFlatPoses.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapFlatPoses
 * @brief   skeleton poses drawn as 2D lines and dots, so vector graphics keep them (not wrapped)
 *
 * A vtkContextItem for one tile of the hit gallery: bones as coloured line segments, in the
 * tile's pixels, painted in the order added (far bones first), over the tile's background. VTK's
 * GL2PS exporter keeps 2D context items as vector shapes (as it does the charts) where it hands 3D
 * geometry over as a raster image, so a gallery written as SVG or PDF draws its poses with these.
 */
#ifndef vtkMocapFlatPoses_h
#define vtkMocapFlatPoses_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkContextItem.h"

#include <array>  // For std::array
#include <vector> // For std::vector

class MOCAPRENDERING_EXPORT vtkMocapFlatPoses : public vtkContextItem
{
public:
  static vtkMocapFlatPoses* New();
  vtkTypeMacro(vtkMocapFlatPoses, vtkContextItem);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A bone from (x0, y0) to (x1, y1), in pixels of the tile, coloured RGB in [0, 1].
  void AddBone(double x0, double y0, double x1, double y1, const double rgb[3]);
  /// Fills the tile (`width` x `height` pixels) with `rgb` under the bones.
  void SetBackground(int width, int height, const double rgb[3]);

  ///@{
  /**
   * Bone width in pixels. Default: 3.
   */
  vtkSetMacro(LineWidth, double);
  vtkGetMacro(LineWidth, double);
  ///@}

  bool Paint(vtkContext2D* painter) override;

protected:
  vtkMocapFlatPoses();
  ~vtkMocapFlatPoses() override;

  double LineWidth = 3.0;

private:
  vtkMocapFlatPoses(const vtkMocapFlatPoses&) = delete;
  void operator=(const vtkMocapFlatPoses&) = delete;

  struct Bone
  {
    std::array<float, 4> At; // x0, y0, x1, y1
    std::array<unsigned char, 3> Color;
  };
  std::vector<Bone> Bones;
  std::array<float, 2> BackgroundSize{ { 0.0f, 0.0f } };
  std::array<unsigned char, 3> BackgroundColor{ { 255, 255, 255 } };
};

#endif
