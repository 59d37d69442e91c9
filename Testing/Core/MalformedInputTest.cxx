// SPDX-License-Identifier: BSD-3-Clause
// Malformed input, written by the tests: each gives exactly one error naming the file, the line
// and what was expected; nothing crashes.
#include "Readers/AmcReader.h"
#include "Readers/AsfReader.h"
#include "Readers/BvhReader.h"

#include <gtest/gtest.h>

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
                            ":hierarchy\n"
                            "  begin\n"
                            "    root femur\n"
                            "  end\n";

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string BvhError(const std::string& text)
{
  Motion motion;
  Diagnostics diagnostics;
  EXPECT_FALSE(ParseBvhString(text, "bad.bvh", motion, diagnostics));
  return diagnostics.FirstError();
}

std::string AsfError(const std::string& text)
{
  Skeleton skeleton;
  Diagnostics diagnostics;
  EXPECT_FALSE(ParseAsfString(text, "bad.asf", skeleton, diagnostics));
  return diagnostics.FirstError();
}

std::string AmcError(const std::string& text)
{
  Motion motion;
  Diagnostics diagnostics;
  EXPECT_TRUE(ParseAsfString(GoodAsf, "good.asf", motion.Skel, diagnostics));
  EXPECT_FALSE(ParseAmcString(text, "bad.amc", motion, diagnostics));
  return diagnostics.FirstError();
}
}

TEST(MalformedInputTest, WellFormedFixturesParse)
{
  Motion motion;
  Diagnostics diagnostics;
  EXPECT_TRUE(ParseBvhString(GoodBvh, "good.bvh", motion, diagnostics)) << diagnostics.Report();
  EXPECT_TRUE(ParseAsfString(GoodAsf, "good.asf", motion.Skel, diagnostics));
  EXPECT_TRUE(ParseAmcString(":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\nfemur 1 2\n",
    "good.amc", motion, diagnostics))
    << diagnostics.Report();
}

TEST(MalformedInputTest, BvhTruncatedFrame)
{
  EXPECT_EQ(BvhError(Replace(GoodBvh, "1 20 0 0 0 0 90\n", "1 20 0\n")),
    "bad.bvh:20: expected 7 values in frame 1 (3 given), found end of line");
}

TEST(MalformedInputTest, BvhTooManyValues)
{
  EXPECT_EQ(BvhError(Replace(GoodBvh, "1 20 0 0 0 0 90\n", "1 20 0 0 0 0 90 5\n")),
    "bad.bvh:20: expected 7 values in frame 1 as the hierarchy's CHANNELS say, found '5'");
}

TEST(MalformedInputTest, BvhNonNumericToken)
{
  EXPECT_EQ(BvhError(Replace(GoodBvh, "1 20 0 0 0 0 90\n", "1 20 0 x 0 0 90\n")),
    "bad.bvh:20: expected 7 values in frame 1, found 'x'");
}

TEST(MalformedInputTest, BvhMissingMotion)
{
  std::string text = GoodBvh;
  text = text.substr(0, text.find("MOTION"));
  EXPECT_EQ(BvhError(text), "bad.bvh:16: expected 'MOTION', found end of file");
}

TEST(MalformedInputTest, BvhUnknownChannel)
{
  EXPECT_EQ(BvhError(Replace(GoodBvh, "CHANNELS 1 Xrotation", "CHANNELS 1 Xrotaton")),
    "bad.bvh:9: expected a channel name such as Xposition or Zrotation, found 'Xrotaton'");
}

TEST(MalformedInputTest, BvhUnclosedJoint)
{
  std::string text = GoodBvh;
  text = text.substr(0, text.find("  }\n}\nMOTION"));
  EXPECT_EQ(BvhError(text),
    "bad.bvh:14: expected 'JOINT', 'End Site' or '}' in joint 'Knee', "
    "found end of file");
}

TEST(MalformedInputTest, BvhNotABvh)
{
  EXPECT_EQ(BvhError("\x89PNG\r\n\x1a\n"), "bad.bvh:1: expected 'HIERARCHY', found '?PNG'");
  EXPECT_EQ(BvhError(""), "bad.bvh:1: expected 'HIERARCHY', found end of file");
}

TEST(MalformedInputTest, AsfUnknownUnits)
{
  EXPECT_EQ(AsfError(Replace(GoodAsf, "angle deg", "angle grad")),
    "bad.asf:6: expected angle unit 'deg' or 'rad', found 'grad'");
  EXPECT_EQ(AsfError(Replace(GoodAsf, "mass 1.0", "time 1.0")),
    "bad.asf:4: expected unit 'mass', 'length' or 'angle', found 'time'");
}

TEST(MalformedInputTest, AsfNonNumericToken)
{
  EXPECT_EQ(AsfError(Replace(GoodAsf, "length 10", "length ten")),
    "bad.asf:17: expected a bone length, found 'ten'");
}

TEST(MalformedInputTest, AsfUnknownBoneInHierarchy)
{
  EXPECT_EQ(AsfError(Replace(GoodAsf, "root femur", "root femur tibia")),
    "bad.asf:25: expected a bone defined in ':bonedata', found 'tibia'");
}

TEST(MalformedInputTest, AsfUnclosedBone)
{
  std::string text = GoodAsf;
  text = text.substr(0, text.find("  end\n:hierarchy"));
  EXPECT_EQ(AsfError(text),
    "bad.asf:22: expected 'end' closing the bone begun on line 13, found "
    "end of file");
}

TEST(MalformedInputTest, AmcUnknownBone)
{
  EXPECT_EQ(AmcError("1\nroot 0 0 0 0 0 0\ntibia 1\n"),
    "bad.amc:3: expected a bone of the skeleton, found 'tibia'");
}

TEST(MalformedInputTest, AmcWrongNumberOfValues)
{
  EXPECT_EQ(AmcError("1\nroot 0 0 0 0 0 0\nfemur 1\n"),
    "bad.amc:3: expected 2 numbers for bone 'femur' (1 given), found end of line");
  EXPECT_EQ(AmcError("1\nroot 0 0 0 0 0 0\nfemur 1 2 3\n"),
    "bad.amc:3: expected 2 numbers for bone 'femur' as its ASF dof list says, found '3'");
}

TEST(MalformedInputTest, AmcNonNumericToken)
{
  EXPECT_EQ(AmcError("1\nroot 0 0 0 0 0 0\nfemur 1 1e\n"),
    "bad.amc:3: expected 2 numbers for bone 'femur', found '1e'");
}

TEST(MalformedInputTest, AmcFrameNumbersMustCountUp)
{
  EXPECT_EQ(AmcError("1\nroot 0 0 0 0 0 0\n3\nroot 0 0 0 0 0 0\n"),
    "bad.amc:3: expected frame number 2, found '3'");
}

TEST(MalformedInputTest, AmcBoneBeforeFirstFrame)
{
  EXPECT_EQ(AmcError(":DEGREES\nroot 0 0 0 0 0 0\n"),
    "bad.amc:2: expected a frame number before the first bone line, found 'root'");
}

TEST(MalformedInputTest, AmcWithoutFrames)
{
  EXPECT_EQ(
    AmcError(":FULLY-SPECIFIED\n:DEGREES\n"), "bad.amc:3: expected at least one frame, found none");
}
}

namespace mocap
{
TEST(MalformedInputTest, BvhCorruptFrameCountsNeitherCrashNorAllocate)
{
  Motion motion;
  Diagnostics diagnostics;
  std::string huge = GoodBvh;
  huge.replace(huge.find("Frames: 2"), 9, "Frames: 900000000000000");
  ASSERT_TRUE(ParseBvhString(huge, "huge.bvh", motion, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(motion.FrameCount, 2);
  EXPECT_EQ(diagnostics.Entries().size(), 1u) << "one row-count warning";
  EXPECT_EQ(BvhError(Replace(GoodBvh, "Frames: 2", "Frames: -2")),
    "bad.bvh:17: expected a frame count of 0 or more, found '-2'");
}

TEST(MalformedInputTest, BvhAbsurdNestingIsAnErrorNotAStackOverflow)
{
  std::string text = "HIERARCHY\nROOT j\n";
  for (int i = 0; i < 5000; ++i)
  {
    text += "{\nOFFSET 0 0 0\nJOINT j\n";
  }
  EXPECT_NE(BvhError(text).find("expected joints nested at most 1000 deep"), std::string::npos);
}
}
