// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/AsfReader.h"

#include "Core/FileText.h"
#include "Core/ForwardKinematics.h"
#include "Core/RoleInference.h"
#include "Core/TextCursor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>

namespace mocap
{
namespace
{
constexpr double DegreesToRadians = M_PI / 180.0;

struct AsfBone
{
  std::string Name;
  std::size_t Line = 0;
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero();
  double Length = 0.0;
  std::array<double, 3> AxisAngles = { 0, 0, 0 }; // X, Y, Z
  std::array<int, 3> Order = { 2, 1, 0 };
  std::vector<Channel> Channels;
  std::vector<std::array<double, 2>> Limits;
};

bool IsSectionStart(TextCursor& cursor)
{
  cursor.SkipBlankAndCommentLines('#');
  const std::string_view word = cursor.PeekWord();
  return cursor.AtEnd() || (!word.empty() && word[0] == ':');
}

// "XYZ" -> multiplication order {Z, Y, X}: the axis written first is applied first.
bool ParseOrder(TextCursor& cursor, std::array<int, 3>& order)
{
  const std::string word = ToLower(cursor.Word());
  bool seen[3] = { false, false, false };
  if (word.size() == 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int axis = word[k] - 'x';
      if (axis < 0 || axis > 2 || seen[axis])
      {
        break;
      }
      seen[axis] = true;
      order[2 - k] = axis;
    }
  }
  if (!(seen[0] && seen[1] && seen[2]))
  {
    cursor.Fail("a rotation order such as XYZ", Quote(word));
    return false;
  }
  return true;
}

bool ParseVector(TextCursor& cursor, Eigen::Vector3d& v, std::string_view what)
{
  for (int k = 0; k < 3; ++k)
  {
    if (!cursor.Number(v[k], what))
    {
      return false;
    }
  }
  return true;
}

std::optional<Channel> ChannelFromDof(const std::string& dof)
{
  static const std::map<std::string, Channel> dofs = { { "tx", Channel::XPosition },
    { "ty", Channel::YPosition }, { "tz", Channel::ZPosition }, { "rx", Channel::XRotation },
    { "ry", Channel::YRotation }, { "rz", Channel::ZRotation } };
  const auto found = dofs.find(dof);
  return found == dofs.end() ? std::nullopt : std::optional<Channel>(found->second);
}

// Reads `count` "(min max)" pairs, which may share lines or spread over several.
bool ParseLimits(TextCursor& cursor, std::size_t count, double angleScale,
  const std::vector<Channel>& channels, std::vector<std::array<double, 2>>& limits)
{
  std::vector<double> values;
  while (values.size() < 2 * count)
  {
    if (cursor.AtLineEnd())
    {
      if (cursor.AtEnd())
      {
        cursor.Fail("a limit value", "end of file");
        return false;
      }
      cursor.NextLine();
      continue;
    }
    std::string_view word = cursor.Word();
    while (!word.empty() && word.front() == '(')
    {
      word.remove_prefix(1);
    }
    while (!word.empty() && word.back() == ')')
    {
      word.remove_suffix(1);
    }
    if (word.empty())
    {
      continue;
    }
    double value = 0;
    // Acclaim writes unbounded limits as "inf"; limits are the one place a file may.
    const std::string lower = ToLower(word);
    if (lower == "inf" || lower == "+inf" || lower == "-inf")
    {
      value = lower[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    }
    else if (!TextCursor::ParseNumber(word, value))
    {
      cursor.Fail("a limit value", TextCursor::QuoteNonNumber(word, cursor.AtEnd()));
      return false;
    }
    values.push_back(value);
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    const double scale = IsRotation(channels[i]) ? angleScale : 1.0;
    limits.push_back({ values[2 * i] * scale, values[2 * i + 1] * scale });
  }
  cursor.NextLine();
  return true;
}

class AsfParser
{
public:
  AsfParser(std::string_view text, std::string_view path, Diagnostics& diagnostics,
    const InputLimits& limits)
    : Cursor(text, path, diagnostics)
    , Path(path)
    , Limits(limits)
  {
  }

  bool Parse(Skeleton& skeleton);

private:
  bool ParseUnits(Skeleton& skeleton);
  bool ParseRoot();
  bool ParseBoneData();
  bool ParseBone();
  bool ParseHierarchy();
  bool Build(Skeleton& skeleton);
  void SkipSection()
  {
    this->Cursor.NextLine();
    while (!IsSectionStart(this->Cursor))
    {
      this->Cursor.NextLine();
    }
  }

  TextCursor Cursor;
  std::string_view Path;
  const InputLimits& Limits;
  double AngleScale = DegreesToRadians;
  bool SawUnits = false;
  bool SawRoot = false;
  bool SawHierarchy = false;
  AsfBone Root;
  Eigen::Vector3d RootPosition = Eigen::Vector3d::Zero();
  Eigen::Vector3d RootOrientation = Eigen::Vector3d::Zero(); // file angle units
  std::vector<AsfBone> Bones;
  std::map<std::string, std::vector<std::string>> Children;
  std::map<std::string, std::size_t> ChildLines;
  std::map<std::string, std::size_t> ParentLines;
};

bool AsfParser::Parse(Skeleton& skeleton)
{
  this->Root.Name = "root";
  while (IsSectionStart(this->Cursor) && !this->Cursor.AtEnd())
  {
    const std::size_t line = this->Cursor.Line();
    const std::string keyword = ToLower(this->Cursor.Word());
    bool ok = true;
    if (keyword == ":units")
    {
      ok = this->ParseUnits(skeleton);
    }
    else if (keyword == ":root")
    {
      ok = this->ParseRoot();
    }
    else if (keyword == ":bonedata")
    {
      ok = this->ParseBoneData();
    }
    else if (keyword == ":hierarchy")
    {
      ok = this->ParseHierarchy();
    }
    else if (keyword == ":name")
    {
      skeleton.Name = std::string(this->Cursor.RestOfLine());
    }
    else
    {
      if (keyword != ":version" && keyword != ":documentation")
      {
        this->Cursor.Report().Warning(
          this->Path, line, "unknown section " + Quote(keyword) + " skipped");
      }
      this->SkipSection();
    }
    if (!ok)
    {
      return false;
    }
  }
  if (!this->Cursor.AtEnd())
  {
    this->Cursor.FailAtWord("an ASF section keyword such as ':bonedata'");
    return false;
  }
  if (!this->SawRoot || !this->SawHierarchy)
  {
    this->Cursor.Report().Expected(this->Path, this->Cursor.Line(),
      !this->SawRoot ? "a ':root' section" : "a ':hierarchy' section", "end of file");
    return false;
  }
  return this->Build(skeleton);
}

bool AsfParser::ParseUnits(Skeleton& skeleton)
{
  this->SawUnits = true;
  this->Cursor.NextLine();
  while (!IsSectionStart(this->Cursor))
  {
    const std::string key = ToLower(this->Cursor.Word());
    if (key == "angle")
    {
      const std::string unit = ToLower(this->Cursor.Word());
      if (unit == "deg" || unit == "degree" || unit == "degrees")
      {
        this->AngleScale = DegreesToRadians;
      }
      else if (unit == "rad" || unit == "radian" || unit == "radians")
      {
        this->AngleScale = 1.0;
      }
      else
      {
        this->Cursor.Fail("angle unit 'deg' or 'rad'", Quote(unit));
        return false;
      }
    }
    else if (key == "length" || key == "mass")
    {
      double value = 0;
      if (!this->Cursor.Number(value, "a " + key + " unit multiplier"))
      {
        return false;
      }
      if (!(value > 0))
      {
        this->Cursor.Fail("a positive " + key + " unit multiplier", QuoteNumber(value));
        return false;
      }
      (key == "length" ? skeleton.LengthUnit : skeleton.MassUnit) = value;
    }
    else
    {
      this->Cursor.Fail("unit 'mass', 'length' or 'angle'", Quote(key));
      return false;
    }
    this->Cursor.NextLine();
  }
  return true;
}

bool AsfParser::ParseRoot()
{
  this->SawRoot = true;
  this->Cursor.NextLine();
  while (!IsSectionStart(this->Cursor))
  {
    const std::string key = ToLower(this->Cursor.Word());
    if (key == "order")
    {
      this->Root.Channels.clear();
      while (!this->Cursor.AtLineEnd())
      {
        const std::string dof = ToLower(this->Cursor.Word());
        const std::optional<Channel> channel = ChannelFromDof(dof);
        if (!channel)
        {
          this->Cursor.Fail("a root channel TX, TY, TZ, RX, RY or RZ", Quote(dof));
          return false;
        }
        this->Root.Channels.push_back(*channel);
      }
    }
    else if (key == "axis")
    {
      if (!ParseOrder(this->Cursor, this->Root.Order))
      {
        return false;
      }
    }
    else if (key == "position")
    {
      if (!ParseVector(this->Cursor, this->RootPosition, "a root position coordinate"))
      {
        return false;
      }
    }
    else if (key == "orientation")
    {
      if (!ParseVector(this->Cursor, this->RootOrientation, "a root orientation angle"))
      {
        return false;
      }
    }
    else
    {
      this->Cursor.Fail("'order', 'axis', 'position' or 'orientation'", Quote(key));
      return false;
    }
    this->Cursor.NextLine();
  }
  return true;
}

bool AsfParser::ParseBoneData()
{
  this->Cursor.NextLine();
  while (!IsSectionStart(this->Cursor))
  {
    // The root is a joint too.
    if (static_cast<std::int64_t>(this->Bones.size()) + 1 >= this->Limits.MaximumJoints)
    {
      this->Cursor.FailAtWord(
        this->Limits.Describe(this->Limits.MaximumJoints - 1, "bones", InputRanges::Joints));
      return false;
    }
    if (!this->Cursor.Keyword("begin") || !this->ParseBone())
    {
      return false;
    }
  }
  return true;
}

bool AsfParser::ParseBone()
{
  AsfBone bone;
  bone.Line = this->Cursor.Line();
  this->Cursor.NextLine();
  for (;;)
  {
    this->Cursor.SkipBlankAndCommentLines('#');
    if (this->Cursor.AtEnd())
    {
      this->Cursor.Fail(
        "'end' closing the bone begun on line " + std::to_string(bone.Line), "end of file");
      return false;
    }
    const std::string key = ToLower(this->Cursor.Word());
    bool ok = true;
    if (key == "end")
    {
      break;
    }
    if (key == "id")
    {
      double id = 0;
      ok = this->Cursor.Number(id, "a bone id");
    }
    else if (key == "name")
    {
      bone.Name = std::string(this->Cursor.Word());
      if (bone.Name.empty())
      {
        this->Cursor.Fail("a bone name", "end of line");
        return false;
      }
    }
    else if (key == "direction")
    {
      ok = ParseVector(this->Cursor, bone.Direction, "a direction component");
    }
    else if (key == "length")
    {
      ok = this->Cursor.Number(bone.Length, "a bone length");
      if (ok && bone.Length < 0)
      {
        this->Cursor.Fail("a bone length of 0 or more", QuoteNumber(bone.Length));
        return false;
      }
    }
    else if (key == "axis")
    {
      for (int k = 0; k < 3 && ok; ++k)
      {
        ok = this->Cursor.Number(bone.AxisAngles[k], "an axis angle");
      }
      ok = ok && ParseOrder(this->Cursor, bone.Order);
    }
    else if (key == "dof")
    {
      while (ok && !this->Cursor.AtLineEnd())
      {
        const std::string dof = ToLower(this->Cursor.Word());
        const std::optional<Channel> channel = ChannelFromDof(dof);
        if (!channel || !IsRotation(*channel))
        {
          this->Cursor.Fail("a bone dof rx, ry or rz (translation and length dofs are not "
                            "supported)",
            Quote(dof));
          return false;
        }
        if (std::find(bone.Channels.begin(), bone.Channels.end(), *channel) != bone.Channels.end())
        {
          this->Cursor.Fail("each of rx, ry and rz at most once in 'dof'", Quote(dof) + " again");
          return false;
        }
        bone.Channels.push_back(*channel);
      }
    }
    else if (key == "limits")
    {
      if (!ParseLimits(
            this->Cursor, bone.Channels.size(), this->AngleScale, bone.Channels, bone.Limits))
      {
        return false;
      }
      continue; // ParseLimits already moved past its last line
    }
    else if (key == "bodymass" || key == "cofmass")
    {
      // Dynamics properties: not needed for kinematics.
    }
    else
    {
      this->Cursor.Fail(
        "a bone property (id, name, direction, length, axis, dof, limits) or 'end'", Quote(key));
      return false;
    }
    if (!ok)
    {
      return false;
    }
    this->Cursor.NextLine();
  }
  this->Cursor.NextLine();
  if (bone.Name.empty())
  {
    this->Cursor.Report().Expected(
      this->Path, bone.Line, "a 'name' in the bone begun here", "none");
    return false;
  }
  if (bone.Length > 0 && bone.Direction.squaredNorm() == 0)
  {
    this->Cursor.Report().Expected(this->Path, bone.Line,
      "a nonzero 'direction' for bone " + Quote(bone.Name) + ", whose length is not 0",
      "direction 0 0 0");
    return false;
  }
  this->Bones.push_back(std::move(bone));
  return true;
}

bool AsfParser::ParseHierarchy()
{
  this->SawHierarchy = true;
  this->Cursor.NextLine();
  this->Cursor.SkipBlankAndCommentLines('#');
  if (!this->Cursor.Keyword("begin"))
  {
    return false;
  }
  this->Cursor.NextLine();
  for (;;)
  {
    this->Cursor.SkipBlankAndCommentLines('#');
    if (this->Cursor.AtEnd())
    {
      this->Cursor.Fail("'end' closing ':hierarchy'", "end of file");
      return false;
    }
    const std::size_t line = this->Cursor.Line();
    const std::string parent(this->Cursor.Word());
    if (ToLower(parent) == "end")
    {
      this->Cursor.NextLine();
      return true;
    }
    this->ParentLines.emplace(parent, line);
    std::vector<std::string>& children = this->Children[parent];
    while (!this->Cursor.AtLineEnd())
    {
      const std::string child(this->Cursor.Word());
      children.push_back(child);
      this->ChildLines[child] = line;
    }
    this->Cursor.NextLine();
  }
}

bool AsfParser::Build(Skeleton& skeleton)
{
  std::map<std::string, std::size_t> boneIndex;
  for (std::size_t i = 0; i < this->Bones.size(); ++i)
  {
    if (!boneIndex.emplace(this->Bones[i].Name, i).second)
    {
      this->Cursor.Report().Expected(
        this->Path, this->Bones[i].Line, "a bone name not used before", Quote(this->Bones[i].Name));
      return false;
    }
  }
  for (const auto& [parent, line] : this->ParentLines)
  {
    if (parent != "root" && !boneIndex.count(parent))
    {
      this->Cursor.Report().Expected(
        this->Path, line, "'root' or a bone defined in ':bonedata' as a parent", Quote(parent));
      return false;
    }
  }
  for (const auto& [child, line] : this->ChildLines)
  {
    if (!boneIndex.count(child))
    {
      this->Cursor.Report().Expected(
        this->Path, line, "a bone defined in ':bonedata'", Quote(child));
      return false;
    }
  }

  skeleton.Joints.clear();
  Joint root;
  root.Name = "root";
  root.Model = JointModel::AsfRoot;
  root.Offset = this->RootPosition;
  root.Channels = this->Root.Channels;
  root.RotationOrder = this->Root.Order;
  const Eigen::Vector3d orientation = this->RootOrientation * this->AngleScale;
  root.Axis = EulerRotation(root.RotationOrder,
    { orientation[root.RotationOrder[0]], orientation[root.RotationOrder[1]],
      orientation[root.RotationOrder[2]] });
  skeleton.Joints.push_back(root);

  // Depth-first from the root, so that parents precede children.
  std::vector<std::pair<std::string, int>> stack;
  const auto pushChildren = [&](const std::string& parent, int parentIndex)
  {
    const auto found = this->Children.find(parent);
    if (found == this->Children.end())
    {
      return;
    }
    for (auto child = found->second.rbegin(); child != found->second.rend(); ++child)
    {
      stack.emplace_back(*child, parentIndex);
    }
  };
  pushChildren("root", 0);
  std::vector<bool> placed(this->Bones.size(), false);
  while (!stack.empty())
  {
    const auto [name, parentIndex] = stack.back();
    stack.pop_back();
    const std::size_t index = boneIndex.at(name);
    if (placed[index])
    {
      this->Cursor.Report().Expected(this->Path, this->ChildLines[name],
        "each bone to have one parent in ':hierarchy'", Quote(name) + " twice or in a cycle");
      return false;
    }
    placed[index] = true;
    const AsfBone& bone = this->Bones[index];
    Joint joint;
    joint.Name = bone.Name;
    joint.Parent = parentIndex;
    joint.Model = JointModel::AsfBone;
    joint.Offset = bone.Direction * bone.Length;
    joint.Channels = bone.Channels;
    joint.RotationOrder = bone.Order;
    joint.Axis = EulerRotation(bone.Order,
      { bone.AxisAngles[bone.Order[0]] * this->AngleScale,
        bone.AxisAngles[bone.Order[1]] * this->AngleScale,
        bone.AxisAngles[bone.Order[2]] * this->AngleScale });
    joint.Limits = bone.Limits;
    skeleton.Joints.push_back(std::move(joint));
    pushChildren(name, skeleton.JointCount() - 1);
  }
  for (std::size_t i = 0; i < this->Bones.size(); ++i)
  {
    if (!placed[i])
    {
      this->Cursor.Report().Expected(this->Path, this->Bones[i].Line,
        "bone " + Quote(this->Bones[i].Name) + " to hang from the root in ':hierarchy'",
        "no path to it");
      return false;
    }
  }
  AssignRoles(skeleton);
  return true;
}
}

bool ParseAsfString(std::string_view text, std::string_view path, Skeleton& skeleton,
  Diagnostics& diagnostics, const InputLimits& limits)
{
  skeleton = Skeleton();
  skeleton.IsAcclaim = true;
  AsfParser parser(text, path, diagnostics, limits);
  return parser.Parse(skeleton);
}

bool ReadAsfFile(
  const std::string& path, Skeleton& skeleton, Diagnostics& diagnostics, const InputLimits& limits)
{
  std::string text;
  return ReadFileText(
           path, text, diagnostics, limits.MaximumFileBytes, limits.NameOf(InputRanges::FileMiB)) &&
    ParseAsfString(text, path, skeleton, diagnostics, limits);
}

} // namespace mocap
