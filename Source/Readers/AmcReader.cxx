// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/AmcReader.h"

#include "Core/FileText.h"
#include "Core/ForwardKinematics.h"
#include "Core/TextCursor.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>

namespace mocap
{
namespace
{
bool IsFrameNumber(std::string_view word, long& number)
{
  // from_chars takes nothing but a digit or '-' first: bone names, far more frequent than frame
  // numbers, skip the call.
  if (word.empty() || !((word[0] >= '0' && word[0] <= '9') || word[0] == '-'))
  {
    return false;
  }
  const auto result = std::from_chars(word.data(), word.data() + word.size(), number);
  return result.ec == std::errc() && result.ptr == word.data() + word.size();
}

}

bool ParseAmcString(std::string_view text, std::string_view path, Motion& motion,
  Diagnostics& diagnostics, double frameRate, const InputLimits& limits)
{
  const Skeleton& skeleton = motion.Skel;
  const std::vector<int> starts = skeleton.ChannelStarts();
  const int valuesPerFrame = skeleton.ChannelCount();
  std::unordered_map<std::string_view, int> jointByName;
  std::vector<std::string_view> names;
  for (int j = 0; j < skeleton.JointCount(); ++j)
  {
    jointByName.emplace(skeleton.Joints[j].Name, j);
    names.emplace_back(skeleton.Joints[j].Name);
  }

  motion.SourcePath = std::string(path);
  motion.FrameRate = frameRate > 0 ? frameRate : DefaultAmcFrameRate;
  motion.FrameCount = 0;
  motion.ChannelValues.clear();

  TextCursor cursor(text, path, diagnostics);
  const std::string badRate = limits.CheckFrameRate(motion.FrameRate, "a frame rate override");
  if (!badRate.empty())
  {
    diagnostics.Expected(path, 0, badRate, QuoteNumber(motion.FrameRate) + " Hz");
    return false;
  }
  double angleScale = M_PI / 180.0;
  // Each channel's factor to radians (or 1), set again when a keyword changes the unit.
  std::vector<double> channelScale;
  const auto scaleChannels = [&]
  {
    channelScale.clear();
    for (const Joint& joint : skeleton.Joints)
    {
      for (Channel channel : joint.Channels)
      {
        channelScale.push_back(IsRotation(channel) ? angleScale : 1.0);
      }
    }
  };
  scaleChannels();
  std::size_t firstFrameOffset = 0;
  long expectedFrame = -1;
  std::vector<std::size_t> seenInFrame(skeleton.JointCount(), 0);
  std::size_t frameLine = 0;
  // Frames list their bones in one order: the first frame's, followed, names the next bone with
  // one comparison instead of a hash lookup (9 % of reading HDM05 went to the lookups).
  std::vector<int> firstFrameOrder;
  std::size_t boneInFrame = 0;
  for (cursor.SkipBlankAndCommentLines('#'); !cursor.AtEnd(); cursor.SkipBlankAndCommentLines('#'))
  {
    // The bone the first frame had here, matched in place. Its name passed as a bone's when the
    // first frame was read, so it cannot be a keyword or a frame number.
    int joint = -1;
    std::string_view word;
    if (boneInFrame < firstFrameOrder.size() &&
      cursor.SkipWord(names[firstFrameOrder[boneInFrame]]))
    {
      joint = firstFrameOrder[boneInFrame];
      word = names[joint];
    }
    else
    {
      word = cursor.Word();
      if (word[0] == ':')
      {
        if (word == ":DEGREES")
        {
          angleScale = M_PI / 180.0;
        }
        else if (word == ":RADIANS")
        {
          angleScale = 1.0;
        }
        else if (word != ":FULLY-SPECIFIED")
        {
          diagnostics.Warning(path, cursor.Line(), "unknown keyword " + Quote(word) + " ignored");
        }
        scaleChannels();
        cursor.NextLine();
        continue;
      }
      long frameNumber = 0;
      if (IsFrameNumber(word, frameNumber))
      {
        if (frameNumber < 0 || frameNumber >= (long(1) << 62))
        {
          cursor.Fail("a frame number from 0 to 2^62", Quote(word));
          return false;
        }
        if (expectedFrame >= 0 && frameNumber != expectedFrame)
        {
          cursor.Fail("frame number " + std::to_string(expectedFrame), Quote(word));
          return false;
        }
        if (!cursor.AtLineEnd())
        {
          cursor.FailAtWord("end of line after frame number " + std::string(word));
          return false;
        }
        const std::string exceeded =
          limits.CheckFrames(motion.FrameCount + 1, skeleton.JointCount(),
            InputLimits::FrameBytes(skeleton.JointCount(), valuesPerFrame), text.size());
        if (!exceeded.empty())
        {
          cursor.Fail(exceeded, "frame " + std::to_string(motion.FrameCount + 1));
          return false;
        }
        expectedFrame = frameNumber + 1;
        ++motion.FrameCount;
        if (motion.FrameCount == 1)
        {
          firstFrameOffset = cursor.Offset();
        }
        else if (motion.FrameCount == 2)
        {
          // Frames take about as many bytes as the first: reserve for the rest of the text, but
          // never more than two bytes a value, so a tiny first frame cannot ask for gigabytes.
          const std::size_t frameBytes =
            std::max<std::size_t>(cursor.Offset() - firstFrameOffset, 1);
          motion.ChannelValues.reserve(
            std::min((text.size() / frameBytes + 2) * static_cast<std::size_t>(valuesPerFrame),
              text.size() / 2 + 1));
        }
        motion.ChannelValues.resize(
          static_cast<std::size_t>(motion.FrameCount) * valuesPerFrame, 0.0);
        frameLine = cursor.Line();
        boneInFrame = 0;
        cursor.NextLine();
        continue;
      }
      const auto found = jointByName.find(word);
      if (found == jointByName.end())
      {
        cursor.Fail(motion.FrameCount == 0 ? "a frame number or a bone of the skeleton"
                                           : "a bone of the skeleton",
          Quote(word));
        return false;
      }
      if (motion.FrameCount == 0)
      {
        cursor.Fail("a frame number before the first bone line", Quote(word));
        return false;
      }
      joint = found->second;
    }
    if (motion.FrameCount == 1)
    {
      firstFrameOrder.push_back(joint);
    }
    ++boneInFrame;
    if (seenInFrame[joint] == frameLine)
    {
      cursor.Fail("each bone once per frame",
        Quote(word) + " again in the frame of line " + std::to_string(frameLine));
      return false;
    }
    seenInFrame[joint] = frameLine;
    const std::vector<Channel>& channels = skeleton.Joints[joint].Channels;
    const std::size_t firstChannel = static_cast<std::size_t>(starts[joint]);
    double* values = motion.ChannelValues.data() +
      static_cast<std::size_t>(motion.FrameCount - 1) * valuesPerFrame + firstChannel;
    const double* scales = channelScale.data() + firstChannel;
    for (std::size_t c = 0; c < channels.size(); ++c)
    {
      double value = 0;
      if (!cursor.NextNumber(value))
      {
        const std::string_view token = cursor.Word();
        if (!TextCursor::ParseNumber(token, value))
        {
          cursor.Fail(std::to_string(channels.size()) + " numbers for bone " + Quote(word) +
              (token.empty() ? " (" + std::to_string(c) + " given)" : ""),
            TextCursor::QuoteNonNumber(token, cursor.AtEnd()));
          return false;
        }
      }
      values[c] = value * scales[c];
    }
    if (cursor.SkipLineBreak())
    {
      continue;
    }
    if (!cursor.AtLineEnd())
    {
      cursor.FailAtWord(std::to_string(channels.size()) + " numbers for bone " + Quote(word) +
        " as its ASF dof list says");
      return false;
    }
    cursor.NextLine();
  }
  if (motion.FrameCount == 0)
  {
    diagnostics.Expected(path, cursor.Line(), "at least one frame", "none");
    return false;
  }
  ComputePositions(motion);
  return true;
}

bool ReadAmcFile(const std::string& path, Motion& motion, Diagnostics& diagnostics,
  double frameRate, const InputLimits& limits)
{
  std::string text;
  return ReadFileText(
           path, text, diagnostics, limits.MaximumFileBytes, limits.NameOf(InputRanges::FileMiB)) &&
    ParseAmcString(text, path, motion, diagnostics, frameRate, limits);
}

} // namespace mocap
