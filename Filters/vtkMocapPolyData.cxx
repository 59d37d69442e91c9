/*=========================================================================

  Program:   mocap
  Module:    vtkMocapPolyData.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapPolyData.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTypeUInt64Array.h"

#include <algorithm>
#include <sstream>

namespace
{
vtkNew<vtkStringArray> MakeStrings(const char* name, const std::vector<std::string>& values)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return array;
}

std::vector<std::string> SplitRoles(const std::string& text)
{
  std::vector<std::string> roles;
  std::stringstream stream(text);
  std::string role;
  while (std::getline(stream, role, ','))
  {
    if (!role.empty())
    {
      roles.push_back(role);
    }
  }
  return roles;
}
}

//------------------------------------------------------------------------------
void vtkMocapPolyData::FromMotion(
  const mocap::Motion& motion, vtkPolyData* output, int first, int last)
{
  output->Initialize();
  if (last < 0 || last >= motion.FrameCount)
  {
    last = motion.FrameCount - 1;
  }
  first = std::clamp(first, 0, std::max(0, last));
  const vtkIdType jointCount = motion.JointCount();
  const vtkIdType frameCount = motion.FrameCount > 0 ? last - first + 1 : 0;
  const vtkIdType pointCount = jointCount * frameCount;
  const double* positions = motion.Positions.data() + 3 * std::size_t(first) * jointCount;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount);
  vtkNew<vtkIntArray> frameIndex;
  frameIndex->SetName("FrameIndex");
  frameIndex->SetNumberOfValues(pointCount);
  vtkNew<vtkIntArray> jointIndex;
  jointIndex->SetName("JointIndex");
  jointIndex->SetNumberOfValues(pointCount);
  for (vtkIdType id = 0; id < pointCount; ++id)
  {
    points->SetPoint(id, positions + 3 * id);
    frameIndex->SetValue(id, first + static_cast<int>(id / jointCount));
    jointIndex->SetValue(id, static_cast<int>(id % jointCount));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(frameIndex);
  output->GetPointData()->AddArray(jointIndex);

  // One polyline per joint: offsets every frameCount ids, connectivity strided by jointCount.
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(jointCount + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(pointCount);
  for (vtkIdType joint = 0; joint <= jointCount; ++joint)
  {
    offsets->SetValue(joint, joint * frameCount);
  }
  for (vtkIdType joint = 0; joint < jointCount; ++joint)
  {
    for (vtkIdType frame = 0; frame < frameCount; ++frame)
    {
      connectivity->SetValue(joint * frameCount + frame, frame * jointCount + joint);
    }
  }
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetLines(lines);

  std::vector<std::string> names;
  vtkNew<vtkIntArray> parents;
  parents->SetName("JointParents");
  for (const mocap::Joint& joint : motion.Skel.Joints)
  {
    names.push_back(joint.Name);
    parents->InsertNextValue(joint.Parent);
  }
  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->AddArray(MakeStrings("JointNames", names));
  fieldData->AddArray(MakeStrings("JointRoles", motion.Skel.JointRoleNames()));
  fieldData->AddArray(parents);
  vtkNew<vtkDoubleArray> frameRate;
  frameRate->SetName("FrameRate");
  frameRate->InsertNextValue(motion.FrameRate);
  fieldData->AddArray(frameRate);
  fieldData->AddArray(MakeStrings("SourceFile", { motion.SourcePath }));
  if (motion.Skel.IsAcclaim && motion.Skel.LengthUnit > 0)
  {
    // What a file unit measures, where the format says (ASF: inches times `:units length`).
    vtkNew<vtkDoubleArray> unit;
    unit->SetName("CentimetresPerUnit");
    unit->InsertNextValue(2.54 / motion.Skel.LengthUnit);
    fieldData->AddArray(unit);
  }
}

//------------------------------------------------------------------------------
bool vtkMocapPolyData::ToMotion(
  vtkPolyData* input, mocap::Motion& motion, mocap::Diagnostics& diagnostics)
{
  const std::string what = "skeleton sequence";
  vtkFieldData* fieldData = input ? input->GetFieldData() : nullptr;
  auto* names =
    fieldData ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("JointNames")) : nullptr;
  auto* roles =
    fieldData ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("JointRoles")) : nullptr;
  auto* parents =
    fieldData ? vtkIntArray::SafeDownCast(fieldData->GetAbstractArray("JointParents")) : nullptr;
  auto* rate =
    fieldData ? vtkDoubleArray::SafeDownCast(fieldData->GetAbstractArray("FrameRate")) : nullptr;
  auto* source =
    fieldData ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("SourceFile")) : nullptr;
  if (!names || !roles || !parents || !rate || rate->GetNumberOfValues() < 1)
  {
    diagnostics.Expected(what, 0,
      "field data JointNames, JointRoles (string), JointParents (int) and FrameRate (double)",
      "some of them missing or of another type");
    return false;
  }
  const vtkIdType jointCount = names->GetNumberOfValues();
  if (jointCount == 0 || roles->GetNumberOfValues() != jointCount ||
    parents->GetNumberOfValues() != jointCount)
  {
    diagnostics.Expected(what, 0, "JointNames, JointRoles and JointParents of one nonzero length",
      std::to_string(jointCount) + ", " + std::to_string(roles->GetNumberOfValues()) + " and " +
        std::to_string(parents->GetNumberOfValues()) + " values");
    return false;
  }
  const vtkIdType pointCount = input->GetNumberOfPoints();
  if (pointCount % jointCount != 0)
  {
    diagnostics.Expected(what, 0,
      "a multiple of " + std::to_string(jointCount) + " points (frames x joints)",
      std::to_string(pointCount));
    return false;
  }

  motion = mocap::Motion();
  motion.FrameRate = rate->GetValue(0);
  motion.SourcePath = source && source->GetNumberOfValues() > 0 ? source->GetValue(0) : "";
  motion.FrameCount = static_cast<int>(pointCount / jointCount);
  motion.Skel.RoleConventionName = "polydata";
  for (vtkIdType j = 0; j < jointCount; ++j)
  {
    mocap::Joint joint;
    joint.Name = names->GetValue(j);
    joint.Parent = parents->GetValue(j);
    if (joint.Parent >= j)
    {
      diagnostics.Expected(what, 0, "JointParents with each parent before its child",
        "joint " + std::to_string(j) + " with parent " + std::to_string(joint.Parent));
      return false;
    }
    motion.Skel.Joints.push_back(joint);
    for (const std::string& roleName : SplitRoles(roles->GetValue(j)))
    {
      const std::optional<mocap::Role> role = mocap::RoleFromName(roleName);
      if (!role)
      {
        diagnostics.Expected(what, 0, "canonical role names in JointRoles", "'" + roleName + "'");
        return false;
      }
      motion.Skel.Roles[static_cast<int>(*role)] = static_cast<int>(j);
    }
  }
  motion.Positions.resize(3 * static_cast<std::size_t>(pointCount));
  for (vtkIdType id = 0; id < pointCount; ++id)
  {
    input->GetPoint(id, motion.Positions.data() + 3 * id);
  }
  // Rest vectors are not stored; frame 0's bone vectors stand in for them.
  for (int j = 0; j < motion.JointCount() && motion.FrameCount > 0; ++j)
  {
    mocap::Joint& joint = motion.Skel.Joints[j];
    joint.Offset = joint.Parent < 0
      ? Eigen::Vector3d(motion.Position(0, j))
      : Eigen::Vector3d(motion.Position(0, j) - motion.Position(0, joint.Parent));
  }
  return true;
}

//------------------------------------------------------------------------------
std::uint64_t vtkMocapPolyData::FeatureCode(vtkDataArray* codes, vtkIdType id)
{
  if (auto* exact = vtkTypeUInt64Array::FastDownCast(codes))
  {
    return exact->GetValue(id);
  }
  return static_cast<std::uint64_t>(codes->GetTuple1(id));
}

//------------------------------------------------------------------------------
int vtkMocapPolyData::FindJoint(vtkFieldData* fields, const std::string& roleOrName)
{
  auto* names =
    fields ? vtkStringArray::SafeDownCast(fields->GetAbstractArray("JointNames")) : nullptr;
  auto* roles =
    fields ? vtkStringArray::SafeDownCast(fields->GetAbstractArray("JointRoles")) : nullptr;
  for (vtkIdType j = 0; names && j < names->GetNumberOfValues(); ++j)
  {
    if (names->GetValue(j) == roleOrName)
    {
      return static_cast<int>(j);
    }
    std::stringstream playing(roles && j < roles->GetNumberOfValues() ? roles->GetValue(j) : "");
    for (std::string role; std::getline(playing, role, ',');)
    {
      if (role == roleOrName)
      {
        return static_cast<int>(j);
      }
    }
  }
  return -1;
}
