paraview_add_plugin(DualVisibility
  VERSION             "${PROJECT_VERSION}"
  # The help pages need Qt's xmlpatterns, which Debian ships separately; not worth a dependency.
  XML_DOCUMENTATION   OFF
  MODULES             DualVisibility::Filters
  SERVER_MANAGER_XML  "${PROJECT_SOURCE_DIR}/ServerManagerXML/DualVisibilityFilters.xml")
