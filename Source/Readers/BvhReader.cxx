// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/BvhReader.h"

#include "Core/FileText.h"
#include "Core/ForwardKinematics.h"
#include "Core/RoleInference.h"
#include "Core/TextCursor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <unordered_map>

namespace mocap
{
namespace
{
std::optional<Channel> ChannelFromName(std::string_view name)
{
  const std::string lower = ToLower(name);
  const char* names[] = { "xposition", "yposition", "zposition", "xrotation", "yrotation",
    "zrotation" };
  for (int i = 0; i < 6; ++i)
  {
    if (lower == names[i])
    {
      return static_cast<Channel>(i);
    }
  }
  return std::nullopt;
}

class BvhParser
{
public:
  BvhParser(std::string_view text, std::string_view path, Diagnostics& diagnostics,
    const InputLimits& limits)
    : Cursor(text, path, diagnostics)
    , Path(path)
    , TextSize(text.size())
    , Limits(limits)
  {
  }

  bool Parse(Motion& motion, double frameRate);

private:
  // The next word, crossing line breaks.
  std::string_view Token()
  {
    this->Cursor.SkipWhitespace();
    return this->Cursor.Word();
  }
  bool Expect(std::string_view keyword)
  {
    this->Cursor.SkipWhitespace();
    return this->Cursor.Keyword(keyword);
  }
  // The hierarchy is parsed with an explicit stack of open joints, not recursion, so no nesting
  // depth can overflow the call stack.
  bool ParseHierarchy(Skeleton& skeleton, std::string rootName);
  // A joint's name checks, '{', OFFSET and CHANNELS; its index, or -1 after an error.
  int ParseJointHeader(Skeleton& skeleton, std::string name, int parent, bool endSite, int depth);
  std::size_t RemainingBytes() const { return this->TextSize - this->Cursor.Offset(); }
  bool ParseMotion(Motion& motion, double frameRate);
  // A row value the fast path could not take: unusual blanks, or an error to report.
  bool SlowNumber(double& value, int valuesPerFrame, int row, int column)
  {
    const std::string_view token = this->Cursor.Word();
    if (TextCursor::ParseNumber(token, value))
    {
      return true;
    }
    this->Cursor.Fail(std::to_string(valuesPerFrame) + " values in frame " + std::to_string(row) +
        (token.empty() ? " (" + std::to_string(column) + " given)" : ""),
      TextCursor::QuoteNonNumber(token, this->Cursor.AtEnd()));
    return false;
  }

  TextCursor Cursor;
  std::string_view Path;
  std::size_t TextSize;
  const InputLimits& Limits;
  // Line of each joint name's first use: names must be unique, roles and AMC-style lookups key
  // on them.
  std::unordered_map<std::string, std::size_t> NameLines;
};

bool BvhParser::Parse(Motion& motion, double frameRate)
{
  motion = Motion();
  motion.SourcePath = std::string(this->Path);
  if (!this->Expect("HIERARCHY") || !this->Expect("ROOT"))
  {
    return false;
  }
  const std::string_view rootName = this->Cursor.Word();
  if (rootName.empty())
  {
    this->Cursor.Fail("a root joint name after ROOT", "end of line");
    return false;
  }
  if (!this->ParseHierarchy(motion.Skel, std::string(rootName)))
  {
    return false;
  }
  this->Cursor.SkipWhitespace();
  if (this->Cursor.PeekWord() == "ROOT")
  {
    this->Cursor.Fail("'MOTION' (files with several ROOT hierarchies are not supported)", "'ROOT'");
    return false;
  }
  if (!this->Expect("MOTION"))
  {
    return false;
  }
  return this->ParseMotion(motion, frameRate);
}

int BvhParser::ParseJointHeader(
  Skeleton& skeleton, std::string name, int parent, bool endSite, int depth)
{
  // Real skeletons nest a few dozen levels; deeper ones are corrupt or hostile.
  if (depth >= this->Limits.MaximumNestingDepth)
  {
    this->Cursor.Fail("joints nested " +
        this->Limits.Describe(this->Limits.MaximumNestingDepth, "deep", InputRanges::Depth),
      "deeper nesting at joint " + Quote(name));
    return -1;
  }
  if (skeleton.JointCount() >= this->Limits.MaximumJoints)
  {
    this->Cursor.Fail(
      this->Limits.Describe(this->Limits.MaximumJoints, "joints", InputRanges::Joints),
      "a further joint " + Quote(name));
    return -1;
  }
  const auto [previous, isNew] = this->NameLines.emplace(name, this->Cursor.Line());
  if (!isNew)
  {
    this->Cursor.Fail("a joint name not used before",
      Quote(name) + ", named first on line " + std::to_string(previous->second));
    return -1;
  }
  if (!this->Expect("{"))
  {
    return -1;
  }
  const int index = skeleton.JointCount();
  Joint joint;
  joint.Name = std::move(name);
  joint.Parent = parent;
  joint.IsEndSite = endSite;
  joint.Model = JointModel::Bvh;
  if (!this->Expect("OFFSET"))
  {
    return -1;
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Cursor.SkipWhitespace();
    if (!this->Cursor.Number(joint.Offset[k], "an OFFSET coordinate"))
    {
      return -1;
    }
  }
  this->Cursor.SkipWhitespace();
  if (!endSite && this->Cursor.PeekWord() == "CHANNELS")
  {
    this->Cursor.Word();
    long count = 0;
    this->Cursor.SkipWhitespace();
    if (!this->Cursor.Integer(count, "a channel count"))
    {
      return -1;
    }
    if (count < 0 || count > 6)
    {
      this->Cursor.Fail("a channel count from 0 to 6", Quote(std::to_string(count)));
      return -1;
    }
    int rotations = 0;
    bool usedAxis[3] = { false, false, false };
    for (long c = 0; c < count; ++c)
    {
      const std::string_view word = this->Token();
      const std::optional<Channel> channel = ChannelFromName(word);
      if (!channel)
      {
        this->Cursor.Fail("a channel name such as Xposition or Zrotation", Quote(word));
        return -1;
      }
      joint.Channels.push_back(*channel);
      const int value = static_cast<int>(*channel);
      if (value >= 3 && rotations < 3 && !usedAxis[value - 3])
      {
        usedAxis[value - 3] = true;
        joint.RotationOrder[rotations++] = value - 3;
      }
    }
    for (int axis = 0; axis < 3 && rotations < 3; ++axis)
    {
      if (!usedAxis[axis])
      {
        joint.RotationOrder[rotations++] = axis;
      }
    }
  }
  skeleton.Joints.push_back(std::move(joint));
  return index;
}

bool BvhParser::ParseHierarchy(Skeleton& skeleton, std::string rootName)
{
  struct OpenJoint
  {
    int Index;
    int EndSites;
  };
  const int root = this->ParseJointHeader(skeleton, std::move(rootName), -1, false, 0);
  if (root < 0)
  {
    return false;
  }
  std::vector<OpenJoint> open{ { root, 0 } };
  while (!open.empty())
  {
    const std::string_view word = this->Token();
    if (word == "}")
    {
      open.pop_back();
      continue;
    }
    const int parent = open.back().Index;
    const int depth = static_cast<int>(open.size());
    int child = -1;
    if (word == "JOINT")
    {
      const std::string_view childName = this->Cursor.Word();
      if (childName.empty())
      {
        this->Cursor.Fail("a joint name after JOINT", "end of line");
        return false;
      }
      child = this->ParseJointHeader(skeleton, std::string(childName), parent, false, depth);
    }
    else if (word == "End")
    {
      if (!this->Cursor.Keyword("Site"))
      {
        return false;
      }
      std::string nubName = skeleton.Joints[parent].Name + "_Nub";
      if (open.back().EndSites++ > 0)
      {
        nubName += std::to_string(open.back().EndSites);
      }
      child = this->ParseJointHeader(skeleton, nubName, parent, true, depth);
    }
    else
    {
      this->Cursor.Fail(
        "'JOINT', 'End Site' or '}' in joint " + Quote(skeleton.Joints[parent].Name),
        Quote(word, this->Cursor.AtEnd()));
      return false;
    }
    if (child < 0)
    {
      return false;
    }
    open.push_back({ child, 0 });
  }
  return true;
}

bool BvhParser::ParseMotion(Motion& motion, double frameRate)
{
  TextCursor& cursor = this->Cursor;
  cursor.SkipWhitespace();
  if (!cursor.Keyword("Frames:"))
  {
    return false;
  }
  const std::size_t framesLine = cursor.Line();
  long declaredFrames = 0;
  if (!cursor.Integer(declaredFrames, "the frame count after 'Frames:'"))
  {
    return false;
  }
  if (declaredFrames < 0)
  {
    cursor.Fail("a frame count of 0 or more", Quote(std::to_string(declaredFrames)));
    return false;
  }
  if (declaredFrames > this->Limits.MaximumFrames)
  {
    cursor.Fail("a frame count of " +
        this->Limits.Describe(this->Limits.MaximumFrames, "frames", InputRanges::Frames),
      Quote(std::to_string(declaredFrames)));
    return false;
  }
  cursor.SkipWhitespace();
  if (!cursor.Keyword("Frame") || !cursor.Keyword("Time:"))
  {
    return false;
  }
  double frameTime = 0;
  if (!cursor.Number(frameTime, "the frame time in seconds after 'Frame Time:'"))
  {
    return false;
  }
  if (!(frameTime > 0))
  {
    cursor.Fail("a positive frame time", QuoteNumber(frameTime));
    return false;
  }
  motion.FrameRate = frameRate > 0 ? frameRate : FrameRateFromFrameTime(frameTime);
  const std::string badRate = this->Limits.CheckFrameRate(
    motion.FrameRate, frameRate > 0 ? "a frame rate override" : "a frame time");
  if (!badRate.empty())
  {
    cursor.Fail(badRate,
      frameRate > 0 ? QuoteNumber(frameRate) + " Hz"
                    : QuoteNumber(frameTime) + " s (" + QuoteNumber(motion.FrameRate) + " Hz)");
    return false;
  }
  cursor.NextLine();

  const int valuesPerFrame = motion.Skel.ChannelCount();
  // Reserve for the declared rows, but never more than the text can hold (two bytes a value), so
  // a corrupt count cannot ask for terabytes.
  const std::size_t plausibleValues = this->RemainingBytes() / 2 + 1;
  motion.ChannelValues.reserve(
    std::min(static_cast<std::size_t>(declaredFrames) * valuesPerFrame, plausibleValues));
  const std::size_t firstRowLine = cursor.Line();
  constexpr double degrees = M_PI / 180.0;
  std::vector<double> scale;
  for (const Joint& joint : motion.Skel.Joints)
  {
    for (Channel channel : joint.Channels)
    {
      scale.push_back(IsRotation(channel) ? degrees : 1.0);
    }
  }
  int rows = 0;
  for (;;)
  {
    if (cursor.AtLineEnd())
    {
      if (cursor.AtEnd())
      {
        break;
      }
      cursor.NextLine();
      continue;
    }
    const std::string exceeded = this->Limits.CheckFrames(rows + 1, motion.Skel.JointCount(),
      InputLimits::FrameBytes(motion.Skel.JointCount(), valuesPerFrame), this->TextSize);
    if (!exceeded.empty())
    {
      cursor.Fail(exceeded, "frame " + std::to_string(rows + 1));
      return false;
    }
    motion.ChannelValues.resize(motion.ChannelValues.size() + valuesPerFrame);
    double* row = motion.ChannelValues.data() + motion.ChannelValues.size() - valuesPerFrame;
    for (int c = 0; c < valuesPerFrame; ++c)
    {
      if (!cursor.NextNumber(row[c]) && !this->SlowNumber(row[c], valuesPerFrame, rows, c))
      {
        return false;
      }
      row[c] *= scale[c];
    }
    if (!cursor.AtLineEnd())
    {
      cursor.FailAtWord(std::to_string(valuesPerFrame) + " values in frame " +
        std::to_string(rows) + " as the hierarchy's CHANNELS say");
      return false;
    }
    ++rows;
    cursor.NextLine();
  }
  if (rows != declaredFrames)
  {
    cursor.Report().Warning(this->Path, framesLine,
      "'Frames:' declares " + std::to_string(declaredFrames) + " frames, found " +
        std::to_string(rows) + " rows from line " + std::to_string(firstRowLine) +
        "; reading the " + std::to_string(rows) + " rows present");
  }
  motion.FrameCount = rows;
  ComputePositions(motion);
  // The first frame tells left from right where the rest pose cannot (Bandai's offsets lie
  // along each joint's own axis).
  AssignRoles(motion.Skel, rows > 0 ? motion.Positions.data() : nullptr);
  return true;
}
}

double FrameRateFromFrameTime(double frameTime)
{
  const double rate = 1.0 / frameTime;
  const double nearest = std::round(rate);
  return nearest > 0 && std::abs(rate - nearest) <= 5e-4 * nearest ? nearest : rate;
}

bool ParseBvhString(std::string_view text, std::string_view path, Motion& motion,
  Diagnostics& diagnostics, double frameRate, const InputLimits& limits)
{
  BvhParser parser(text, path, diagnostics, limits);
  return parser.Parse(motion, frameRate);
}

bool ReadBvhFile(const std::string& path, Motion& motion, Diagnostics& diagnostics,
  double frameRate, const InputLimits& limits)
{
  std::string text;
  return ReadFileText(
           path, text, diagnostics, limits.MaximumFileBytes, limits.NameOf(InputRanges::FileMiB)) &&
    ParseBvhString(text, path, motion, diagnostics, frameRate, limits);
}

} // namespace mocap
