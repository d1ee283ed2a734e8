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
  SERVER_MANAGER_XML  "${PROJECT_SOURCE_DIR}/ServerManagerXML/DualVisibilityFilters.xml"
                      "${PROJECT_SOURCE_DIR}/ServerManagerXML/DualVisibilityRepresentation.xml"
                      "${PROJECT_SOURCE_DIR}/ServerManagerXML/DualVisibilityIO.xml")
