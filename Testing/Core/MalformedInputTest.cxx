// SPDX-License-Identifier: BSD-3-Clause
// The malformed-input catalogue: each row is one damaged ASF, AMC, BVH or index file, written
// here, with the one error it must produce (file, line or byte, what was expected, what was
// found). Then properties over every truncation point, and the limits that keep huge headers
// and hostile nesting from allocating or recursing.
#include "FuzzChecks.h"

#include "Index/IndexFile.h"
#include "Readers/AmcReader.h"
#include "Readers/AsfReader.h"
#include "Readers/BvhReader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <regex>

namespace mocap
{
namespace
{
const char* const GoodBvh = "HIERARCHY\n"
                            "ROOT Hips\n"
                            "{\n"
                            "  OFFSET 0 0 0\n"
                            "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                            "Yrotation\n"
                            "  JOINT Knee\n"
                            "  {\n"
                            "    OFFSET 0 -10 0\n"
                            "    CHANNELS 1 Xrotation\n"
                            "    End Site\n"
                            "    {\n"
                            "      OFFSET 0 -10 0\n"
                            "    }\n"
                            "  }\n"
                            "}\n"
                            "MOTION\n"
                            "Frames: 2\n"
                            "Frame Time: 0.1\n"
                            "0 20 0 0 0 0 0\n"
                            "1 20 0 0 0 0 90\n";

const char* const GoodAsf = ":version 1.10\n"
                            ":name test\n"
                            ":units\n"
                            "  mass 1.0\n"
                            "  length 0.45\n"
                            "  angle deg\n"
                            ":root\n"
                            "   order TX TY TZ RX RY RZ\n"
                            "   axis XYZ\n"
                            "   position 0 0 0\n"
                            "   orientation 0 0 0\n"
                            ":bonedata\n"
                            "  begin\n"
                            "     id 1\n"
                            "     name femur\n"
                            "     direction 0 -1 0\n"
                            "     length 10\n"
                            "     axis 0 0 0 XYZ\n"
                            "    dof rx rz\n"
                            "    limits (-160.0 20.0)\n"
                            "           (-70.0 70.0)\n"
                            "  end\n"
                            "  begin\n"
                            "     id 2\n"
                            "     name tibia\n"
                            "     direction 0 -1 0\n"
                            "     length 10\n"
                            "     axis 0 0 0 XYZ\n"
                            "    dof rx\n"
                            "    limits (-inf inf)\n"
                            "  end\n"
                            ":hierarchy\n"
                            "  begin\n"
                            "    root femur\n"
                            "    femur tibia\n"
                            "  end\n";

const char* const GoodAmc = ":FULLY-SPECIFIED\n"
                            ":DEGREES\n"
                            "1\n"
                            "root 0 0 0 0 0 0\n"
                            "femur 1 2\n"
                            "tibia 3\n"
                            "2\n"
                            "root 0 0 0 0 0 0\n"
                            "femur 1 2\n"
                            "tibia 3\n";

enum class Format
{
  Asf,
  Amc,
  Bvh,
  Index
};

const char* Name(Format format)
{
  switch (format)
  {
    case Format::Asf:
      return "bad.asf";
    case Format::Amc:
      return "bad.amc";
    case Format::Bvh:
      return "bad.bvh";
    default:
      return "bad.mocapidx";
  }
}

// The first error of parsing `text`, or "" when it parses.
std::string FirstError(
  Format format, const std::string& text, const InputLimits& limits = InputLimits())
{
  Diagnostics diagnostics;
  Motion motion;
  bool parsed = false;
  switch (format)
  {
    case Format::Asf:
      parsed = ParseAsfString(text, Name(format), motion.Skel, diagnostics, limits);
      break;
    case Format::Amc:
      EXPECT_TRUE(ParseAsfString(GoodAsf, "good.asf", motion.Skel, diagnostics));
      parsed = ParseAmcString(text, Name(format), motion, diagnostics, 0.0, limits);
      break;
    case Format::Bvh:
      parsed = ParseBvhString(text, Name(format), motion, diagnostics, 0.0, limits);
      break;
    case Format::Index:
    {
      MotionDatabase database;
      parsed = ParseDatabase(text, Name(format), database, diagnostics);
      break;
    }
  }
  EXPECT_EQ(parsed, !diagnostics.HasErrors());
  return diagnostics.FirstError();
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string Cut(const std::string& text, const std::string& before)
{
  const std::size_t at = text.find(before);
  EXPECT_NE(at, std::string::npos) << before;
  return text.substr(0, at);
}

// A small valid index: its groups' feature definitions and no documents.
std::string GoodIndex()
{
  MotionDatabase database;
  Diagnostics diagnostics;
  EXPECT_TRUE(
    database.Configure({ "A.kneeRightAngle" }, 'A', QuirkVariant::BodyRelative, diagnostics));
  return SerializeDatabase(database);
}

// Index bytes with a field changed and the checksum sealed again, as a buggy writer would leave.
std::string Sealed(std::string bytes, std::size_t at, const std::string& value)
{
  bytes.replace(at, value.size(), value);
  return SealIndex(IndexHeaderAndPayload(bytes));
}

// Offset of a byte pattern (little-endian u32 values) in an index.
std::size_t Find(const std::string& bytes, const std::vector<std::uint32_t>& values)
{
  const std::string pattern(reinterpret_cast<const char*>(values.data()), 4 * values.size());
  const std::size_t at = bytes.find(pattern);
  EXPECT_NE(at, std::string::npos);
  return at;
}

std::string U32(std::uint32_t value)
{
  return std::string(reinterpret_cast<const char*>(&value), 4);
}

std::string Flipped(std::string bytes, std::size_t at)
{
  bytes[at] ^= 0x20;
  return bytes;
}

// "j0 { OFFSET ... JOINT j1 { ..." nested `depth` deep, never closed.
std::string NestedBvh(int depth)
{
  std::string text = "HIERARCHY\nROOT j0\n";
  for (int i = 0; i < depth; ++i)
  {
    text += "{\nOFFSET 0 1 0\nJOINT j" + std::to_string(i + 1) + "\n";
  }
  return text;
}

// A root with `count` sibling joints.
std::string WideBvh(int count)
{
  std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition "
                     "Zposition\n";
  for (int i = 0; i < count; ++i)
  {
    text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n}\n";
  }
  return text + "}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n";
}

// An ASF whose `count` bones hang in one chain, each from the one before.
std::string ChainAsf(int count)
{
  std::string text = ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n:bonedata\n";
  for (int i = 0; i < count; ++i)
  {
    text += "begin\nname b" + std::to_string(i) + "\ndirection 0 1 0\nlength 1\nend\n";
  }
  text += ":hierarchy\nbegin\nroot b0\n";
  for (int i = 1; i < count; ++i)
  {
    text += "b" + std::to_string(i - 1) + " b" + std::to_string(i) + "\n";
  }
  return text + "end\n";
}

struct MalformedCase
{
  const char* Label;
  Format Kind;
  std::string Text;
  std::string Error;
  InputLimits Limits = InputLimits();
};

// Test names and failure messages show the row's label, not its bytes.
void PrintTo(const MalformedCase& row, std::ostream* out)
{
  *out << row.Label;
}

InputLimits Limited(int joints, std::int64_t frames, std::int64_t jointFrames)
{
  InputLimits limits;
  limits.MaximumJoints = joints;
  limits.MaximumFrames = frames;
  limits.MaximumJointFrames = jointFrames;
  return limits;
}

InputLimits RateLimited(double hertz)
{
  InputLimits limits;
  limits.MaximumFrameRate = hertz;
  return limits;
}

// MaximumExpansion `factor` past `allowance` bytes, so that a small text reaches it.
InputLimits Expansion(int factor, std::int64_t allowance)
{
  InputLimits limits;
  limits.MaximumExpansion = factor;
  limits.ExpansionAllowance = allowance;
  return limits;
}

const std::string NumberRule = " (numbers must be finite and below 1e15 in magnitude)";

std::vector<MalformedCase> Catalogue()
{
  const std::string bvh = GoodBvh;
  const std::string asf = GoodAsf;
  const std::string amc = GoodAmc;
  const std::string index = GoodIndex();
  const std::string junk("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  const std::size_t payloadEnd = IndexHeaderAndPayload(index).size();
  const std::size_t blocks = (payloadEnd + IndexBlockBytes - 1) / IndexBlockBytes;
  const std::string damagedBlock = "bad.mocapidx: byte 0: expected bytes 0-" +
    std::to_string(std::min(payloadEnd, IndexBlockBytes) - 1) +
    " to match block 0's checksum, found other bytes (the file is damaged; rebuild the index)";
  const std::string seed = SerializeDatabase(fuzz::SeedDatabase());
  // Group 0: document starts {0, 3, 4}, then the start frames of its 4 segments {0, 30, 50, 0}.
  const std::size_t starts = Find(seed, { 0, 3, 4, 0, 30, 50, 0 });
  const std::size_t frames = starts + 12;
  return {
    // BVH
    { "BvhEmpty", Format::Bvh, "", "bad.bvh:1: expected 'HIERARCHY', found end of file" },
    { "BvhBinaryJunk", Format::Bvh, junk, "bad.bvh:1: expected 'HIERARCHY', found '?PNG'" },
    { "BvhTruncatedInJoint", Format::Bvh, Cut(bvh, "  }\n}\nMOTION"),
      "bad.bvh:14: expected 'JOINT', 'End Site' or '}' in joint 'Knee', found end of file" },
    { "BvhTruncatedBeforeMotion", Format::Bvh, Cut(bvh, "MOTION"),
      "bad.bvh:16: expected 'MOTION', found end of file" },
    { "BvhTruncatedInHeader", Format::Bvh, Cut(bvh, " 0.1\n"),
      "bad.bvh:18: expected the frame time in seconds after 'Frame Time:', found end of file" },
    { "BvhTruncatedFrame", Format::Bvh, Replace(bvh, "1 20 0 0 0 0 90\n", "1 20 0\n"),
      "bad.bvh:20: expected 7 values in frame 1 (3 given), found end of line" },
    { "BvhTooManyValues", Format::Bvh, Replace(bvh, "0 0 90\n", "0 0 90 5\n"),
      "bad.bvh:20: expected 7 values in frame 1 as the hierarchy's CHANNELS say, found '5'" },
    { "BvhNonNumericValue", Format::Bvh, Replace(bvh, "1 20 0 0", "1 20 0 x"),
      "bad.bvh:20: expected 7 values in frame 1, found 'x'" },
    { "BvhNaNValue", Format::Bvh, Replace(bvh, "1 20 0 0", "1 20 0 nan"),
      "bad.bvh:20: expected 7 values in frame 1, found 'nan'" + NumberRule },
    { "BvhInfiniteOffset", Format::Bvh, Replace(bvh, "OFFSET 0 -10 0", "OFFSET 0 -inf 0"),
      "bad.bvh:8: expected an OFFSET coordinate, found '-inf'" + NumberRule },
    { "BvhHugeValue", Format::Bvh, Replace(bvh, "1 20 0 0", "1 20 0 1e300"),
      "bad.bvh:20: expected 7 values in frame 1, found '1e300'" + NumberRule },
    { "BvhOverflowingOffset", Format::Bvh, Replace(bvh, "OFFSET 0 -10 0", "OFFSET 0 1e999 0"),
      "bad.bvh:8: expected an OFFSET coordinate, found '1e999'" + NumberRule },
    { "BvhFrameTimeGivingAbsurdRate", Format::Bvh,
      Replace(bvh, "Frame Time: 0.1", "Frame Time: 1e-300"),
      "bad.bvh:18: expected a frame time giving 1 to 10000 frames per second (raise the upper "
      "bound with max-rate), found '1e-300' s ('9.999999999999999e+299' Hz)" },
    { "BvhFrameTimeBelowOneHertz", Format::Bvh, Replace(bvh, "Frame Time: 0.1", "Frame Time: 2"),
      "bad.bvh:18: expected a frame time giving 1 to 10000 frames per second (raise the upper "
      "bound with max-rate), found '2' s ('0.5' Hz)" },
    { "BvhFrameRateAboveARaisedLimit", Format::Bvh,
      Replace(bvh, "Frame Time: 0.1", "Frame Time: 0.0001"),
      "bad.bvh:18: expected a frame time giving 1 to 1000 frames per second (raise the upper "
      "bound with max-rate), found '1e-04' s ('10000' Hz)",
      RateLimited(1000) },
    { "BvhRowsBeyondTheMemoryOfTheirBytes", Format::Bvh,
      Replace(bvh, "1 20 0 0 0 0 90\n", "1 20 0 0 0 0 90\n0 0 0 0 0 0 0\n"),
      "bad.bvh:21: expected at most 1 bytes of motion per byte of a 301-byte file, past the first "
      "0 MiB (128 bytes a frame) (raise with max-expansion), found frame 3",
      Expansion(1, 0) },
    { "AmcBareFramesBeyondTheMemoryOfTheirBytes", Format::Amc,
      std::string(":FULLY-SPECIFIED\n:DEGREES\n1\n2\n3\n4\n5\n6\n7\n8\n9\n"),
      "bad.amc:3: expected at most 1 bytes of motion per byte of a 44-byte file, past the first 0 "
      "MiB (144 bytes a frame) (raise with max-expansion), found frame 1",
      Expansion(1, 0) },
    { "BvhHeaderDeclares2To31Frames", Format::Bvh, Replace(bvh, "Frames: 2", "Frames: 2147483648"),
      "bad.bvh:17: expected a frame count of at most 10000000 frames (raise with max-frames), "
      "found '2147483648'" },
    { "BvhFrameCountOverflowsLong", Format::Bvh,
      Replace(bvh, "Frames: 2", "Frames: 99999999999999999999"),
      "bad.bvh:17: expected the frame count after 'Frames:', found '99999999999999999999'" },
    { "BvhNegativeFrameCount", Format::Bvh, Replace(bvh, "Frames: 2", "Frames: -2"),
      "bad.bvh:17: expected a frame count of 0 or more, found '-2'" },
    { "BvhZeroFrameTime", Format::Bvh, Replace(bvh, "Time: 0.1", "Time: 0"),
      "bad.bvh:18: expected a positive frame time, found '0'" },
    { "BvhChannelCountAboveSix", Format::Bvh,
      Replace(bvh, "CHANNELS 1 Xrotation", "CHANNELS 7 Xrotation"),
      "bad.bvh:9: expected a channel count from 0 to 6, found '7'" },
    { "BvhChannelListShorterThanItsCount", Format::Bvh,
      Replace(bvh, "CHANNELS 1 Xrotation", "CHANNELS 2 Xrotation"),
      "bad.bvh:10: expected a channel name such as Xposition or Zrotation, found 'End'" },
    { "BvhUnknownChannel", Format::Bvh, Replace(bvh, "CHANNELS 1 Xrotation", "CHANNELS 1 Xrotaton"),
      "bad.bvh:9: expected a channel name such as Xposition or Zrotation, found 'Xrotaton'" },
    { "BvhDuplicateJointName", Format::Bvh, Replace(bvh, "JOINT Knee", "JOINT Hips"),
      "bad.bvh:6: expected a joint name not used before, found 'Hips', named first on line 2" },
    { "BvhTwoRoots", Format::Bvh, Replace(bvh, "MOTION", "ROOT Other"),
      "bad.bvh:16: expected 'MOTION' (files with several ROOT hierarchies are not supported), "
      "found 'ROOT'" },
    { "BvhNonUtf8Keyword", Format::Bvh, Replace(bvh, "JOINT Knee", "J\xc3\x28INT Knee"),
      "bad.bvh:6: expected 'JOINT', 'End Site' or '}' in joint 'Hips', found 'J?(INT'" },
    { "BvhMixedLineEndingsCountLines", Format::Bvh,
      Replace(Replace(Replace(bvh, "ROOT Hips\n", "ROOT Hips\r\n"), "{\n", "{\r\n"), "1 20 0 0",
        "1 20 0 y"),
      "bad.bvh:20: expected 7 values in frame 1, found 'y'" },
    { "Bvh100000NestedJoints", Format::Bvh, NestedBvh(100000),
      "bad.bvh:3002: expected joints nested at most 1000 deep (raise with max-depth), found "
      "deeper nesting at joint 'j1000'" },
    { "Bvh100000SiblingJoints", Format::Bvh, WideBvh(100000),
      "bad.bvh:40002: expected at most 10000 joints (raise with max-joints), found a further "
      "joint 'j9999'" },
    { "BvhJointFramesOverLimit", Format::Bvh, bvh,
      "bad.bvh:20: expected at most 5 joint-frames (3 joints times the frames) (raise with "
      "max-joint-frames), found frame 2",
      Limited(10, 10, 5) },
    // ASF
    { "AsfEmpty", Format::Asf, "", "bad.asf:1: expected a ':root' section, found end of file" },
    { "AsfBinaryJunk", Format::Asf, junk,
      "bad.asf:1: expected an ASF section keyword such as ':bonedata', found '?PNG'" },
    { "AsfTruncatedInBone", Format::Asf, Cut(asf, "  end\n  begin\n     id 2"),
      "bad.asf:22: expected 'end' closing the bone begun on line 13, found end of file" },
    { "AsfTruncatedInLimits", Format::Asf, Cut(asf, "(-70.0 70.0)"),
      "bad.asf:21: expected a limit value, found end of file" },
    { "AsfTruncatedBeforeHierarchy", Format::Asf, Cut(asf, ":hierarchy"),
      "bad.asf:32: expected a ':hierarchy' section, found end of file" },
    { "AsfUnknownAngleUnit", Format::Asf, Replace(asf, "angle deg", "angle grad"),
      "bad.asf:6: expected angle unit 'deg' or 'rad', found 'grad'" },
    { "AsfUnknownUnit", Format::Asf, Replace(asf, "mass 1.0", "time 1.0"),
      "bad.asf:4: expected unit 'mass', 'length' or 'angle', found 'time'" },
    { "AsfZeroLengthUnit", Format::Asf, Replace(asf, "length 0.45", "length 0"),
      "bad.asf:5: expected a positive length unit multiplier, found '0'" },
    { "AsfNonNumericLength", Format::Asf, Replace(asf, "length 10", "length ten"),
      "bad.asf:17: expected a bone length, found 'ten'" },
    { "AsfNegativeLength", Format::Asf, Replace(asf, "length 10", "length -10"),
      "bad.asf:17: expected a bone length of 0 or more, found '-10'" },
    { "AsfNaNDirection", Format::Asf, Replace(asf, "direction 0 -1 0", "direction 0 NaN 0"),
      "bad.asf:16: expected a direction component, found 'NaN'" + NumberRule },
    { "AsfZeroLengthDirection", Format::Asf, Replace(asf, "direction 0 -1 0", "direction 0 0 0"),
      "bad.asf:13: expected a nonzero 'direction' for bone 'femur', whose length is not 0, found "
      "direction 0 0 0" },
    { "AsfRepeatedDof", Format::Asf, Replace(asf, "dof rx rz", "dof rx rx"),
      "bad.asf:19: expected each of rx, ry and rz at most once in 'dof', found 'rx' again" },
    { "AsfLimitsFewerThanDofs", Format::Asf, Replace(asf, "(-70.0 70.0)", "end"),
      "bad.asf:21: expected a limit value, found 'end'" },
    { "AsfDuplicateBoneName", Format::Asf, Replace(asf, "name tibia", "name femur"),
      "bad.asf:23: expected a bone name not used before, found 'femur'" },
    { "AsfUnknownBoneInHierarchy", Format::Asf, Replace(asf, "femur tibia\n", "femur tibia foot\n"),
      "bad.asf:35: expected a bone defined in ':bonedata', found 'foot'" },
    { "AsfDanglingParent", Format::Asf,
      Replace(asf, "femur tibia\n", "femur tibia\n    hand femur\n"),
      "bad.asf:36: expected 'root' or a bone defined in ':bonedata' as a parent, found 'hand'" },
    { "AsfCycleReachedFromRoot", Format::Asf,
      Replace(asf, "femur tibia\n", "femur tibia\n    tibia femur\n"),
      "bad.asf:36: expected each bone to have one parent in ':hierarchy', found 'femur' twice or "
      "in a cycle" },
    { "AsfCycleDetachedFromRoot", Format::Asf,
      Replace(asf, "root femur\n    femur tibia\n", "femur tibia\n    tibia femur\n"),
      "bad.asf:13: expected bone 'femur' to hang from the root in ':hierarchy', found no path to "
      "it" },
    { "AsfNonUtf8Section", Format::Asf, Replace(asf, ":hierarchy", ":hi\xe9rarchy"),
      "bad.asf:37: expected a ':hierarchy' section, found end of file" },
    { "AsfMixedLineEndingsCountLines", Format::Asf,
      Replace(Replace(asf, ":units\n", ":units\r\n"), "length 10", "length x\r"),
      "bad.asf:17: expected a bone length, found 'x'" },
    { "Asf100000NestedBones", Format::Asf, ChainAsf(100000),
      "bad.asf:50000: expected at most 9999 bones (raise with max-joints), found 'begin'" },
    // AMC (over GoodAsf)
    { "AmcEmpty", Format::Amc, "", "bad.amc:1: expected at least one frame, found none" },
    { "AmcBinaryJunk", Format::Amc, junk,
      "bad.amc:1: expected a frame number or a bone of the skeleton, found '?PNG'" },
    { "AmcTruncatedMidLine", Format::Amc, Cut(amc, " 2\ntibia 3\n2"),
      "bad.amc:5: expected 2 numbers for bone 'femur' (1 given), found end of file" },
    { "AmcUnknownBone", Format::Amc, Replace(amc, "tibia 3\n2", "foot 3\n2"),
      "bad.amc:6: expected a bone of the skeleton, found 'foot'" },
    { "AmcTooFewValues", Format::Amc, Replace(amc, "femur 1 2\ntibia 3\n2", "femur 1\ntibia 3\n2"),
      "bad.amc:5: expected 2 numbers for bone 'femur' (1 given), found end of line" },
    { "AmcTooManyValues", Format::Amc, Replace(amc, "tibia 3\n2", "tibia 3 4\n2"),
      "bad.amc:6: expected 1 numbers for bone 'tibia' as its ASF dof list says, found '4'" },
    { "AmcNonNumericValue", Format::Amc, Replace(amc, "femur 1 2", "femur 1 1e"),
      "bad.amc:5: expected 2 numbers for bone 'femur', found '1e'" },
    { "AmcInfiniteValue", Format::Amc, Replace(amc, "femur 1 2", "femur 1 inf"),
      "bad.amc:5: expected 2 numbers for bone 'femur', found 'inf'" + NumberRule },
    { "AmcFrameNumbersSkip", Format::Amc, Replace(amc, "\n2\n", "\n3\n"),
      "bad.amc:7: expected frame number 2, found '3'" },
    { "AmcHugeFrameNumber", Format::Amc, Replace(amc, "\n1\n", "\n9223372036854775807\n"),
      "bad.amc:3: expected a frame number from 0 to 2^62, found '9223372036854775807'" },
    { "AmcBoneBeforeFirstFrame", Format::Amc, ":DEGREES\nroot 0 0 0 0 0 0\n",
      "bad.amc:2: expected a frame number before the first bone line, found 'root'" },
    { "AmcBoneTwiceInAFrame", Format::Amc, Replace(amc, "tibia 3\n2", "tibia 3\ntibia 3\n2"),
      "bad.amc:7: expected each bone once per frame, found 'tibia' again in the frame of line 3" },
    { "AmcFramesOverLimit", Format::Amc, amc,
      "bad.amc:7: expected at most 1 frames (raise with max-frames), found frame 2",
      Limited(10, 1, 100) },
    { "AmcNonUtf8BoneName", Format::Amc, Replace(amc, "tibia 3\n2", "t\xffibia 3\n2"),
      "bad.amc:6: expected a bone of the skeleton, found 't?ibia'" },
    // Index
    { "IndexEmpty", Format::Index, "",
      "bad.mocapidx: byte 0: expected a mocap index (magic MOCAPIDX), found end of file" },
    { "IndexBinaryJunk", Format::Index, junk,
      "bad.mocapidx: byte 0: expected a mocap index (magic MOCAPIDX), found '?PNG?"
      "?"
      "?"
      "?'" },
    { "IndexTruncatedInHeader", Format::Index, index.substr(0, 14),
      "bad.mocapidx: byte 12: expected reserved bytes (4 bytes), found end of data after 2 bytes" },
    { "IndexTruncatedPayload", Format::Index, index.substr(0, index.size() - 9),
      "bad.mocapidx: byte 16: expected " + std::to_string(payloadEnd - 24) + " payload bytes, " +
        std::to_string(blocks) + " block checksum" + (blocks == 1 ? "" : "s") +
        " and a checksum, found " + std::to_string(index.size() - 33) +
        " bytes after the header (a truncated or padded file)" },
    { "IndexOtherVersion", Format::Index, Sealed(index, 8, std::string("\x01\0\0\0", 4)),
      "bad.mocapidx: byte 8: expected index format version 10 (rebuild the index with this "
      "mocap), found version 1" },
    { "IndexDamagedPayload", Format::Index, Flipped(index, 40), damagedBlock },
    { "IndexDamagedReserved", Format::Index, Flipped(index, 13), damagedBlock },
    { "IndexDamagedBlockTable", Format::Index, Flipped(index, payloadEnd + 3),
      "bad.mocapidx: byte " + std::to_string(index.size() - 8) +
        ": expected the checksum of the block checksums before it, found another (the file is "
        "damaged)" },
    { "IndexReservedNotZero", Format::Index, Sealed(index, 12, "\x05"),
      "bad.mocapidx: byte 12: expected reserved bytes 0, found 5" },
    { "IndexUnknownVariant", Format::Index, Sealed(index, 24, "\x07"),
      "bad.mocapidx: byte 24: expected quirk variant 0 or 1, found 7" },
    { "IndexHugeStringLength", Format::Index, Sealed(index, 25, "\xff\xff\xff\x7f"),
      "bad.mocapidx: byte 29: expected the feature definitions (2147483647 bytes), found end of "
      "data after " +
        std::to_string(payloadEnd - 29) + " bytes" },
    { "IndexDocumentStartPastTheSegments", Format::Index, Sealed(seed, starts + 4, U32(100)),
      "bad.mocapidx: byte " + std::to_string(starts + 8) +
        ": expected document starts that never decrease, giving segments to the documents with "
        "frames, found start 4 after 100 for document 1 of 12 frames" },
    { "IndexDocumentWithFramesButNoSegments", Format::Index,
      Sealed(Sealed(seed, starts + 4, U32(4)), frames, U32(0) + U32(30) + U32(50) + U32(70)),
      "bad.mocapidx: byte " + std::to_string(starts + 8) +
        ": expected document starts that never decrease, giving segments to the documents with "
        "frames, found start 4 after 4 for document 1 of 12 frames" },
    { "IndexSegmentStartsOutOfOrder", Format::Index, Sealed(seed, frames + 4, U32(60)),
      "bad.mocapidx: byte " + std::to_string(frames + 8) +
        ": expected segments of increasing start frames within the document and codes within "
        "range, neighbours differing, found segment 2" },
  };
}

class MalformedInputTest : public testing::TestWithParam<MalformedCase>
{
};

TEST_P(MalformedInputTest, GivesItsError)
{
  const MalformedCase& row = GetParam();
  EXPECT_EQ(FirstError(row.Kind, row.Text, row.Limits), row.Error);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, MalformedInputTest, testing::ValuesIn(Catalogue()),
  [](const testing::TestParamInfo<MalformedCase>& info) { return info.param.Label; });
}

// LF, CRLF and a lone CR read the same motion (a CR-only file once read as zero frames).
TEST(MalformedInputTest, EveryLineEndReadsAlike)
{
  const auto lineEnds = [](std::string text, const char* end)
  {
    std::string converted;
    for (char c : text)
    {
      converted += c == '\n' ? std::string(end) : std::string(1, c);
    }
    return converted;
  };
  Motion lf;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseBvhString(GoodBvh, "lf.bvh", lf, diagnostics));
  Motion asfAmc;
  ASSERT_TRUE(ParseAsfString(GoodAsf, "lf.asf", asfAmc.Skel, diagnostics));
  ASSERT_TRUE(ParseAmcString(GoodAmc, "lf.amc", asfAmc, diagnostics));
  for (const char* end : { "\r\n", "\r" })
  {
    Motion bvh;
    ASSERT_TRUE(ParseBvhString(lineEnds(GoodBvh, end), "x.bvh", bvh, diagnostics))
      << diagnostics.Report();
    EXPECT_EQ(bvh.FrameCount, 2);
    EXPECT_EQ(bvh.Positions, lf.Positions);
    Motion amc;
    ASSERT_TRUE(ParseAsfString(lineEnds(GoodAsf, end), "x.asf", amc.Skel, diagnostics))
      << diagnostics.Report();
    ASSERT_TRUE(ParseAmcString(lineEnds(GoodAmc, end), "x.amc", amc, diagnostics))
      << diagnostics.Report();
    EXPECT_EQ(amc.Positions, asfAmc.Positions);
  }
  EXPECT_FALSE(diagnostics.HasErrors());
  // Line numbers count a CR as a line, and CRLF once.
  for (const char* end : { "\r\n", "\r" })
  {
    EXPECT_EQ(FirstError(Format::Bvh, lineEnds(Replace(GoodBvh, "1 20 0 0", "1 20 0 x"), end)),
      "bad.bvh:20: expected 7 values in frame 1, found 'x'")
      << end;
  }
}

TEST(MalformedInputTest, WellFormedFixturesParse)
{
  EXPECT_EQ(FirstError(Format::Bvh, GoodBvh), "");
  EXPECT_EQ(FirstError(Format::Asf, GoodAsf), "");
  EXPECT_EQ(FirstError(Format::Amc, GoodAmc), "");
  EXPECT_EQ(FirstError(Format::Index, GoodIndex()), "");
  EXPECT_GE(Catalogue().size(), 30u);
}

// Every prefix of each fixture either parses or gives one error of the catalogue's form.
TEST(MalformedInputTest, EveryTruncationGivesALocatedError)
{
  const std::regex form("bad\\.(bvh|asf|amc):[0-9]+: expected .+, found .+");
  for (const auto& [format, text] : { std::pair<Format, std::string>{ Format::Bvh, GoodBvh },
         { Format::Asf, GoodAsf }, { Format::Amc, GoodAmc } })
  {
    int errors = 0;
    for (std::size_t size = 0; size < text.size(); ++size)
    {
      const std::string error = FirstError(format, text.substr(0, size));
      if (!error.empty())
      {
        ++errors;
        EXPECT_TRUE(std::regex_match(error, form))
          << Name(format) << " cut at " << size << ": " << error;
      }
    }
    EXPECT_GT(errors, static_cast<int>(text.size()) / 2) << Name(format);
  }
}

// The same hostile shapes parse when the limits are raised: the limits are the only bound, and
// no parser recurses or allocates per declared (rather than present) item.
TEST(MalformedInputTest, RaisedLimitsAdmitWhatDefaultsRefuse)
{
  InputLimits generous;
  generous.MaximumJoints = 200000;
  generous.MaximumNestingDepth = 5000;
  Motion motion;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseAsfString(ChainAsf(100000), "chain.asf", motion.Skel, diagnostics, generous))
    << diagnostics.Report();
  EXPECT_EQ(motion.Skel.JointCount(), 100001);
  EXPECT_EQ(motion.Skel.Joints.back().Name, "b99999");
  EXPECT_EQ(motion.Skel.Joints.back().Parent, 99999);
  ASSERT_TRUE(ParseBvhString(WideBvh(20000), "wide.bvh", motion, diagnostics, 0.0, generous))
    << diagnostics.Report();
  EXPECT_EQ(motion.Skel.JointCount(), 20001);
  EXPECT_EQ(motion.FrameCount, 1);
  // A corrupt frame count below the limit reserves no more than the text can hold.
  std::string lying = Replace(GoodBvh, "Frames: 2", "Frames: 9000000");
  ASSERT_TRUE(ParseBvhString(lying, "lying.bvh", motion, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(motion.FrameCount, 2);
  EXPECT_LT(motion.ChannelValues.capacity(), lying.size());
  EXPECT_NE(diagnostics.Report().find("'Frames:' declares 9000000 frames, found 2 rows"),
    std::string::npos);
}
}
