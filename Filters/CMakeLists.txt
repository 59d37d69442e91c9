set(classes
  vtkMocapFeatureFilter
  vtkMocapReader
  vtkMocapSegmentationFilter
  )
set(nowrap_classes
  vtkMocapPolyData
  )
vtk_module_add_module(Mocap::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(Mocap::Filters PUBLIC Mocap::Core)
