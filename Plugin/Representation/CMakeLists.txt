set(classes
  vtkDualVisibilityVolumeRepresentation
  vtkSMDualVisibilityRepresentationProxy
  vtkVisibilityHistogramSource)

vtk_module_add_module(DualVisibility::Representation
  CLASSES         ${classes}
  SOURCES         dualvisHistogramRegistry.cxx
  PRIVATE_HEADERS dualvisHistogramRegistry.h)
vtk_module_compile_options(DualVisibility::Representation
  PRIVATE ${DUALVISIBILITY_WARNINGS})
