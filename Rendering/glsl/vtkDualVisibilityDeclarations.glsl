//VTK::System::Dec
// DualVisibility: the SSBO extension must follow #version directly, before any declaration.
#extension GL_ARB_shader_storage_buffer_object : require

// Visibility histograms, DESIGN.md section 1. Two words per bin: the low and high 32 bits of
// a 64-bit fixed-point sum (units of 1/dvFixedPointScale), so totals are exact and the same
// run after run. Layout: [volume][bin][low, high]. No binding qualifier: block binding 0.
layout(std430) buffer DualVisibilityHistograms
{
  uint dvBins[];
};

int g_dvVolume = 0; // input (port) of the sample being composited
mat4 g_dvTexToBox;  // ray texture coordinates to the ROI cuboid's frame, set once per ray
