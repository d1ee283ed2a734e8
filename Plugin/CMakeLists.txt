paraview_add_plugin(DualVisibility
  VERSION             "${PROJECT_VERSION}"
  # The help pages need Qt's xmlpatterns, which Debian ships separately; not worth a dependency.
  XML_DOCUMENTATION   OFF
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  MODULES             DualVisibility::Filters
                      DualVisibility::Rendering
                      DualVisibility::Representation
                      DualVisibility::IO
                      DualVisibility::Preprocessing
  SERVER_MANAGER_XML  "${PROJECT_SOURCE_DIR}/ServerManagerXML/PETCTPhantomSource.xml"
                      "${PROJECT_SOURCE_DIR}/ServerManagerXML/PETCTReaders.xml"
                      "${PROJECT_SOURCE_DIR}/ServerManagerXML/PETCTPreprocessing.xml"
                      "${PROJECT_SOURCE_DIR}/ServerManagerXML/DualVisibilityVolumeRepresentation.xml"
                      "${PROJECT_SOURCE_DIR}/ServerManagerXML/VisibilityHistogramsSource.xml")
