# Mocap::Filters, the data module: reading, features, segmentation, index and queries as VTK
# algorithms on skeleton-sequence polydata. No rendering and no X11: a batch job that only
# computes links this (the drawing algorithms are Mocap::Rendering, Filters/Rendering).
set(classes
  vtkMocapFeatureFilter
  vtkMocapHitSequences
  vtkMocapIndex
  vtkMocapQueryFilter
  vtkMocapReader
  vtkMocapSegmentationFilter
  vtkMocapTemplateFilter
  )
set(nowrap_classes
  vtkMocapPolyData
  vtkMocapTimeSteps
  )
vtk_module_add_module(Mocap::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(Mocap::Filters PUBLIC Mocap::Core)
