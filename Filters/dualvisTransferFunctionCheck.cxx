// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvisTransferFunctionCheck.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <sstream>

namespace
{

std::string Describe(const std::string& modality, const char* function, double scalar)
{
  std::ostringstream text;
  text << "the " << modality << " " << function << " transfer function has a point at scalar "
       << scalar;
  return text.str();
}

// Node layout: x, y, midpoint, sharpness.
std::string Check(vtkPiecewiseFunction* function, const std::string& modality, const char* name)
{
  if (!function)
  {
    return {};
  }
  double node[4];
  for (int i = 0; i < function->GetSize(); ++i)
  {
    function->GetNodeValue(i, node);
    if (!std::isfinite(node[0]) || !std::isfinite(node[1]))
    {
      return Describe(modality, name, node[0]) +
        (std::isfinite(node[1]) ? "" : " with a value that is not finite");
    }
  }
  return {};
}

// Node layout: x, r, g, b, midpoint, sharpness.
std::string Check(vtkColorTransferFunction* function, const std::string& modality)
{
  if (!function)
  {
    return {};
  }
  double node[6];
  for (int i = 0; i < function->GetSize(); ++i)
  {
    function->GetNodeValue(i, node);
    for (int c = 0; c < 4; ++c)
    {
      if (!std::isfinite(node[c]))
      {
        return Describe(modality, "colour", node[0]) +
          (c == 0 ? "" : " with a colour that is not finite");
      }
    }
  }
  return {};
}

} // namespace

namespace dualvis
{

std::string FindNonFiniteTransferFunctionPoint(
  vtkVolumeProperty* property, const std::string& modality)
{
  if (!property)
  {
    return {};
  }
  std::string problem = Check(property->GetScalarOpacity(0), modality, "scalar opacity");
  if (problem.empty())
  {
    problem = property->GetColorChannels(0) == 1
      ? Check(property->GetGrayTransferFunction(0), modality, "gray")
      : Check(property->GetRGBTransferFunction(0), modality);
  }
  if (problem.empty() && property->HasGradientOpacity(0))
  {
    problem = Check(property->GetGradientOpacity(0), modality, "gradient opacity");
  }
  return problem;
}

} // namespace dualvis
