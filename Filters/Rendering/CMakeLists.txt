# Mocap::Rendering: the algorithms that draw (offscreen, through X under xvfb-run on Debian).
set(classes
  vtkMocapGrowthPlot
  vtkMocapHitGallery
  vtkMocapPrecisionRecallPlot
  vtkMocapSegmentPlot
  vtkMocapTableChart
  vtkMocapTemplateHeatMap
  vtkMocapTrajectoryView
  )
set(nowrap_classes
  vtkMocapCodeColors
  vtkMocapOffscreenImage
  )
vtk_module_add_module(Mocap::Rendering
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
# Offscreen images share one X connection opened with retries (vtkMocapOffscreenImage.cxx).
find_package(X11 REQUIRED)
vtk_module_link(Mocap::Rendering PRIVATE X11::X11)
# The plots render offscreen: register the OpenGL, context and font implementations.
vtk_module_autoinit(
  TARGETS Rendering
  MODULES VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)
