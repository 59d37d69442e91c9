/*=========================================================================

  Program:   mocap
  Module:    vtkMocapRenderedImage.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapRenderedImage
 * @brief   an image source that renders a scene offscreen, and can write it as vector graphics
 *
 * The base of the hit gallery, the charts and the trajectory view. Each renders its scene into
 * an offscreen window and outputs the window's pixels as an RGB vtkImageData. With
 * VectorFileName set, the same scene is also written, when the pixels are, as vector graphics
 * through VTK's GL2PS exporter: lines, polygons and text stay sharp at any zoom, and text stays
 * text in SVG (a journal's figure, or a poster's).
 */
#ifndef vtkMocapRenderedImage_h
#define vtkMocapRenderedImage_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For VectorFileProblem

class vtkRenderWindow;

class MOCAPRENDERING_EXPORT vtkMocapRenderedImage : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkMocapRenderedImage, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A file to write the rendered scene to as vector graphics each time the image is rendered,
   * its format by its extension: .svg, .pdf, .eps or .ps. Default: none (pixels only).
   */
  vtkSetFilePathMacro(VectorFileName);
  vtkGetFilePathMacro(VectorFileName);
  ///@}

  /// True when `fileName` ends in an extension VectorFileName takes (.svg, .pdf, .eps, .ps).
  static bool IsVectorFileName(const char* fileName);

  /// True for a 3D scene (the trajectory view); false for a chart, and for the gallery, which
  /// draws flat for vector output. VTK's OpenGL2 backend exports 3D geometry as a raster image
  /// under the vector text, which Debian's GL2PS (built without PNG) embeds in PDF, EPS and PS
  /// but not in SVG: a 3D scene refuses SVG.
  virtual bool IsScene3D() { return false; }

  /// Why `fileName` cannot hold this image's vector graphics, or empty when it can.
  std::string VectorFileProblem(const char* fileName);

protected:
  vtkMocapRenderedImage();
  ~vtkMocapRenderedImage() override;

  /// Renders `window` offscreen into `output` and, with VectorFileName, writes the vector file;
  /// reports what failed (no X display, an unwritable file) with vtkErrorMacro and returns false.
  bool Capture(vtkRenderWindow* window, vtkImageData* output);

  char* VectorFileName = nullptr;

private:
  vtkMocapRenderedImage(const vtkMocapRenderedImage&) = delete;
  void operator=(const vtkMocapRenderedImage&) = delete;
};

#endif
