# Mocap::Rendering: the algorithms that draw (offscreen, through X under xvfb-run on Debian).
set(classes
  vtkMocapGrowthPlot
  vtkMocapHitGallery
  vtkMocapMotionViewer
  vtkMocapPrecisionRecallPlot
  vtkMocapRenderedImage
  vtkMocapSegmentPlot
  vtkMocapTableChart
  vtkMocapTemplateHeatMap
  vtkMocapTrajectoryView
  )
set(nowrap_classes
  vtkMocapCodeColors
  vtkMocapFlatPoses
  vtkMocapGroundGrid
  vtkMocapOffscreenImage
  )
vtk_module_add_module(Mocap::Rendering
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
# Offscreen images share one X connection opened with retries (vtkMocapOffscreenImage.cxx).
find_package(X11 REQUIRED)
vtk_module_link(Mocap::Rendering PRIVATE X11::X11)
# vtk_module_add_module registers the implementations the module depends on (OpenGL, context,
# fonts, GL2PS) for the module's own objects: its vtk.module lists them.
