/*=========================================================================

  Program:   mocap
  Module:    vtkMocapOffscreenImage.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapOffscreenImage
 * @brief   what the image sources that render offscreen share (not wrapped)
 *
 * The image sources of Mocap::Rendering (the hit gallery, the table charts, the trajectory view)
 * publish a fixed image size before any data exists and fill it by rendering a window offscreen
 * and reading its pixels back.
 */
#ifndef vtkMocapOffscreenImage_h
#define vtkMocapOffscreenImage_h

#include "MocapRenderingModule.h" // For export macro

class vtkChartXY;
class vtkContextView;
class vtkImageData;
class vtkInformation;
class vtkRenderWindow;

class MOCAPRENDERING_EXPORT vtkMocapOffscreenImage
{
public:
  /// Publishes a width x height RGB image as the output's whole extent.
  static void SetOutputInformation(vtkInformation* outInfo, int width, int height);

  /// Renders `window` (set to render offscreen before its first render) and copies its RGB
  /// pixels into `output`; false, rendering nothing, without an X display.
  static bool Capture(vtkRenderWindow* window, vtkImageData* output);

  /// True when an X display answers (the one connection every capture shares). Debian's VTK
  /// renders offscreen through X and aborts without one: callers ask first.
  static bool HasDisplay();
  /// Opens `window` on that shared connection (else VTK opens one of its own, and aborts the
  /// process when that fails).
  static void UseSharedDisplay(vtkRenderWindow* window);
  /// What a rendering algorithm or command reports without a display.
  static constexpr const char* NoDisplay = "no X display: run under xvfb-run -a";

  /// Sets up `view` as a white offscreen window of width x height showing `chart`, titled
  /// `title` (16 pt), as the chart images share.
  static void SetUpChart(
    vtkContextView* view, vtkChartXY* chart, int width, int height, const char* title);
};

#endif
