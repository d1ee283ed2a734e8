//VTK::Matrices::Init
  // DualVisibility: the ROI cuboid test needs sample positions in the box frame.
  g_dvTexToBox = dvWorldToBox * in_volumeMatrix[0] * in_textureDatasetMatrix[0];
