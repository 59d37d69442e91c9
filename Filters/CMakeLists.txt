set(classes
  vtkMocapFeatureFilter
  vtkMocapGrowthPlot
  vtkMocapHitGallery
  vtkMocapIndex
  vtkMocapPrecisionRecallPlot
  vtkMocapQueryFilter
  vtkMocapReader
  vtkMocapSegmentPlot
  vtkMocapSegmentationFilter
  vtkMocapTableChart
  vtkMocapTemplateFilter
  vtkMocapTemplateHeatMap
  vtkMocapTrajectoryView
  )
set(nowrap_classes
  vtkMocapOffscreenImage
  vtkMocapPolyData
  vtkMocapTimeSteps
  )
vtk_module_add_module(Mocap::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(Mocap::Filters PUBLIC Mocap::Core)
# Offscreen images share one X connection opened with retries (vtkMocapOffscreenImage.cxx).
find_package(X11 REQUIRED)
vtk_module_link(Mocap::Filters PRIVATE X11::X11)
# The plots render offscreen: register the OpenGL, context and font implementations.
vtk_module_autoinit(
  TARGETS Filters
  MODULES VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)
