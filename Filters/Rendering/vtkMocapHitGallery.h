/*=========================================================================

  Program:   mocap
  Module:    vtkMocapHitGallery.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapHitGallery
 * @brief   renders query hits as rows of poses (the paper's Fig. 7/8), offscreen
 *
 * Input port 0: the hit table of vtkMocapQueryFilter (`Rank`, `Document`, `StartFrame`,
 * `EndFrame`, `Score`); the Index property opens each hit's document. Input port 1 (optional): the
 * query example as a skeleton sequence, drawn first and highlighted, over ExampleFirstFrame to
 * ExampleLastFrame. Each tile shows PosesPerHit poses sampled evenly across the frames, left to
 * right, as tubes with spheres at the joints, normalised so each pose's root stands at the
 * origin and the first pose faces the viewer turned by ViewAzimuth (heading from the hip axis),
 * on a ground line, with a label (rank,
 * document, frames, score). Fixed orthographic cameras: the output is deterministic.
 * Output: an RGB vtkImageData of Columns x rows tiles of TileSize pixels.
 */
#ifndef vtkMocapHitGallery_h
#define vtkMocapHitGallery_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkMocapRenderedImage.h"

#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::shared_ptr

class vtkMocapIndex;
class vtkRenderWindow;
class vtkPolyData;
class vtkTable;
namespace mocap
{
class Diagnostics;
struct ParameterRange;
}

class MOCAPRENDERING_EXPORT vtkMocapHitGallery : public vtkMocapRenderedImage
{
public:
  static vtkMocapHitGallery* New();
  vtkTypeMacro(vtkMocapHitGallery, vtkMocapRenderedImage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Not a 3D scene for vector output: with VectorFileName set the poses are drawn flat (2D
  /// lines and points through each tile's orthographic camera), so SVG and PDF keep them vector.
  bool IsScene3D() override { return false; }

  ///@{
  /**
   * The index the hits come from (to open their documents). Default: none (an error).
   */
  void SetIndex(vtkMocapIndex* index);
  vtkGetObjectMacro(Index, vtkMocapIndex);
  ///@}

  ///@{
  /**
   * Poses drawn per tile, sampled evenly from the first to the last frame, 1 to 64 (refused
   * outside when the gallery runs, as `mocap gallery --poses` is). Default: 6.
   */
  vtkSetMacro(PosesPerHit, int);
  vtkGetMacro(PosesPerHit, int);
  ///@}

  ///@{
  /**
   * Hits drawn: rows FirstHit .. FirstHit + MaximumHits - 1 of the table, a tile each, as many
   * as the table has (no blank tiles: the table's producer runs when the image's size is asked
   * for). Default: 0 and 8.
   */
  vtkSetClampMacro(FirstHit, int, 0, VTK_INT_MAX);
  vtkGetMacro(FirstHit, int);
  vtkSetClampMacro(MaximumHits, int, 0, 1000);
  vtkGetMacro(MaximumHits, int);
  ///@}

  ///@{
  /**
   * Tiles per row of the grid, 1 to 64 (refused outside when the gallery runs, as
   * `--columns` is), and the pixel size of a tile. Default: 1 column, 900 x 150.
   */
  vtkSetMacro(Columns, int);
  vtkGetMacro(Columns, int);
  vtkSetVector2Macro(TileSize, int);
  vtkGetVector2Macro(TileSize, int);
  ///@}

  ///@{
  /**
   * Degrees the poses turn about the vertical from facing the viewer, for a three-quarter view.
   * Default: 35.
   */
  vtkSetMacro(ViewAzimuth, double);
  vtkGetMacro(ViewAzimuth, double);
  ///@}

  ///@{
  /**
   * The example's frames (input port 1), inclusive; -1 is the last. Default: 0, -1.
   */
  vtkSetMacro(ExampleFirstFrame, int);
  vtkGetMacro(ExampleFirstFrame, int);
  vtkSetMacro(ExampleLastFrame, int);
  vtkGetMacro(ExampleLastFrame, int);
  ///@}

  ///@{
  /**
   * Colours of the hits' and the example's trunks and heads, and of the example's tile
   * background. Default: steel blue, dark grey, pale yellow.
   */
  vtkSetVector3Macro(HitColor, double);
  vtkGetVector3Macro(HitColor, double);
  vtkSetVector3Macro(ExampleColor, double);
  vtkGetVector3Macro(ExampleColor, double);
  vtkSetVector3Macro(ExampleBackground, double);
  vtkGetVector3Macro(ExampleBackground, double);
  ///@}

  ///@{
  /**
   * The colours of the left and the right limbs (the joints from a hip or shoulder down), as in
   * the paper's figures; HitColor and ExampleColor are the trunk's and head's. Defaults: Okabe
   * and Ito's bluish green (0, 0.62, 0.45) and vermillion (0.84, 0.37, 0).
   */
  vtkSetVector3Macro(LeftColor, double);
  vtkGetVector3Macro(LeftColor, double);
  vtkSetVector3Macro(RightColor, double);
  vtkGetVector3Macro(RightColor, double);
  ///@}

  ///@{
  /**
   * For an animation: with a time of 0 or more, each tile shows one pose, the frame that many
   * seconds after its first (its last once the time is past its end; each tile at its
   * recording's rate), its heading turned as its first pose's so that it turns as the actor
   * does. The recordings are read once for a run of times: only the poses are drawn again.
   * Default: -1 (PosesPerHit poses across each tile).
   */
  vtkSetMacro(AnimationTime, double);
  vtkGetMacro(AnimationTime, double);
  ///@}

  /**
   * Seconds the longest tile lasts (its frames over its rate), after an update: the length of
   * an animation of the tiles.
   */
  vtkGetMacro(AnimationDuration, double);

  /**
   * The image size the current properties give for `hits` hits (plus the example when given).
   */
  void GetImageSize(int hits, bool withExample, int size[2]);

  vtkMTimeType GetMTime() override;

#ifndef __VTK_WRAP__
  ///@{
  /**
   * The ranges of PosesPerHit and Columns, which `mocap gallery` checks as --poses and
   * --columns (C++ only).
   */
  static const mocap::ParameterRange PosesRange;
  static const mocap::ParameterRange ColumnsRange;
  ///@}
#endif

protected:
  vtkMocapHitGallery();
  ~vtkMocapHitGallery() override;

  // The tiles' rows and columns for `hits` hits (plus the example when given).
  void GetGrid(int hits, bool withExample, int& rows, int& columns);
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkMocapIndex* Index = nullptr;
  int PosesPerHit = 6;
  int FirstHit = 0;
  int MaximumHits = 8;
  int Columns = 1;
  int TileSize[2] = { 900, 150 };
  double ViewAzimuth = 35.0;
  int ExampleFirstFrame = 0;
  int ExampleLastFrame = -1;
  double HitColor[3] = { 0.27, 0.51, 0.71 };
  double ExampleColor[3] = { 0.3, 0.3, 0.3 };
  double LeftColor[3] = { 0.0, 0.62, 0.45 };
  double RightColor[3] = { 0.84, 0.37, 0.0 };
  double ExampleBackground[3] = { 1.0, 0.97, 0.86 };
  double AnimationTime = -1.0;
  double AnimationDuration = 0.0;

private:
  struct ReadHits;
  std::shared_ptr<ReadHits> Read; // the hits' recordings, kept while table and index stay
  /// Reads the hits' recordings (and converts the example, when given) unless Read holds them
  /// for this example, table, index and rows.
  bool UpdateReadHits(vtkTable* hits, vtkPolyData* exampleData, mocap::Diagnostics& diagnostics);
  vtkSmartPointer<vtkRenderWindow> Window;

  vtkMocapHitGallery(const vtkMocapHitGallery&) = delete;
  void operator=(const vtkMocapHitGallery&) = delete;
};

#endif
