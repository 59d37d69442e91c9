/*=========================================================================

  Program:   mocap
  Module:    vtkMocapCodeColors.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapCodeColors.h"

#include "vtkMath.h"

#include <cmath>

//------------------------------------------------------------------------------
void vtkMocapCodeColors::Color(std::uint64_t code, double rgb[3])
{
  if (code == 0)
  {
    rgb[0] = rgb[1] = rgb[2] = 0.62;
    return;
  }
  // The code's fraction of a turn, exact for any 64-bit code: (c x 0.618034) mod 1.
  const double hue = std::fmod(static_cast<double>(code % 1000003) * 0.6180339887498949, 1.0);
  vtkMath::HSVToRGB(hue, 0.75, 0.8, rgb, rgb + 1, rgb + 2);
}

//------------------------------------------------------------------------------
std::string vtkMocapCodeColors::Name(std::uint64_t code, const std::vector<std::string>& featureIds)
{
  std::string name;
  int named = 0, more = 0;
  for (std::size_t bit = 0; bit < featureIds.size() && bit < 64; ++bit)
  {
    if ((code >> bit) & 1u)
    {
      if (named == 2) // a legend line stays readable
      {
        ++more;
        continue;
      }
      const std::string& id = featureIds[bit];
      const std::size_t dot = id.find('.');
      name += (name.empty() ? "" : " + ") + (dot == std::string::npos ? id : id.substr(dot + 1));
      ++named;
    }
  }
  if (more > 0)
  {
    name += " + " + std::to_string(more) + " more";
  }
  return name.empty() ? "none on" : name;
}
