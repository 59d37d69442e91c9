/*=========================================================================

  Program:   mocap
  Module:    vtkMocapFlatPoses.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapFlatPoses.h"

#include "vtkBrush.h"
#include "vtkContext2D.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"

vtkStandardNewMacro(vtkMocapFlatPoses);

namespace
{
std::array<unsigned char, 3> Bytes(const double rgb[3])
{
  return { static_cast<unsigned char>(255 * rgb[0]), static_cast<unsigned char>(255 * rgb[1]),
    static_cast<unsigned char>(255 * rgb[2]) };
}
}

//------------------------------------------------------------------------------
vtkMocapFlatPoses::vtkMocapFlatPoses() = default;

//------------------------------------------------------------------------------
vtkMocapFlatPoses::~vtkMocapFlatPoses() = default;

//------------------------------------------------------------------------------
void vtkMocapFlatPoses::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bones: " << this->Bones.size() << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
}

//------------------------------------------------------------------------------
void vtkMocapFlatPoses::AddBone(double x0, double y0, double x1, double y1, const double rgb[3])
{
  this->Bones.push_back({ { static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(x1),
                            static_cast<float>(y1) },
    Bytes(rgb) });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMocapFlatPoses::SetBackground(int width, int height, const double rgb[3])
{
  this->BackgroundSize = { static_cast<float>(width), static_cast<float>(height) };
  this->BackgroundColor = Bytes(rgb);
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkMocapFlatPoses::Paint(vtkContext2D* painter)
{
  if (this->BackgroundSize[0] > 0)
  {
    painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    painter->GetBrush()->SetColor(
      this->BackgroundColor[0], this->BackgroundColor[1], this->BackgroundColor[2]);
    painter->DrawRect(0.0f, 0.0f, this->BackgroundSize[0], this->BackgroundSize[1]);
  }
  painter->GetPen()->SetWidth(static_cast<float>(this->LineWidth));
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  for (const Bone& bone : this->Bones)
  {
    painter->GetPen()->SetColor(bone.Color[0], bone.Color[1], bone.Color[2]);
    painter->DrawLine(bone.At[0], bone.At[1], bone.At[2], bone.At[3]);
  }
  return true;
}
