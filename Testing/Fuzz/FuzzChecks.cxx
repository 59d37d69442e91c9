// SPDX-License-Identifier: BSD-3-Clause
#include "FuzzChecks.h"

#include "Core/ForwardKinematics.h"
#include "Core/Motion.h"
#include "Evaluation/NamePattern.h"
#include "Index/IndexFile.h"
#include "Query/MotionTemplate.h"
#include "Readers/AmcReader.h"
#include "Readers/AsfReader.h"
#include "Readers/BvhReader.h"
#include "Readers/SceneReader.h"

#include <cmath>
#include <cstring>
#include <regex>

namespace mocap
{
namespace fuzz
{
namespace
{
const char* const AmcSkeleton = ":version 1.10\n"
                                ":units\n  mass 1.0\n  length 0.45\n  angle deg\n"
                                ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n"
                                "  position 0 0 0\n  orientation 0 0 0\n"
                                ":bonedata\n"
                                "  begin\n    id 1\n    name lhipjoint\n"
                                "    direction 0.6 -0.7 0.3\n    length 2.4\n"
                                "    axis 0 0 0 XYZ\n  end\n"
                                "  begin\n    id 2\n    name lfemur\n    direction 0.34 -0.93 0\n"
                                "    length 7.1\n    axis 0 0 20 XYZ\n    dof rx ry rz\n"
                                "    limits (-160.0 20.0)\n           (-70.0 70.0)\n"
                                "           (-60.0 70.0)\n  end\n"
                                "  begin\n    id 3\n    name ltibia\n    direction 0.34 -0.93 0\n"
                                "    length 7.5\n    axis 0 0 20 XYZ\n    dof rx\n"
                                "    limits (-10.0 170.0)\n  end\n"
                                "  begin\n    id 4\n    name lfoot\n    direction 0 0 1\n"
                                "    length 2.0\n    axis -90 7 20 XYZ\n    dof rx rz\n"
                                "    limits (-45.0 90.0)\n           (-70.0 20.0)\n  end\n"
                                ":hierarchy\n  begin\n    root lhipjoint\n    lhipjoint lfemur\n"
                                "    lfemur ltibia\n    ltibia lfoot\n  end\n";

// The properties every motion parse keeps.
std::string CheckMotion(bool parsed, const Motion& motion, const Diagnostics& diagnostics)
{
  if (parsed == diagnostics.HasErrors() || parsed != diagnostics.FirstError().empty())
  {
    return "the result and the errors disagree";
  }
  if (parsed &&
    motion.Positions.size() !=
      3 * static_cast<std::size_t>(motion.FrameCount) * motion.Skel.JointCount())
  {
    return "positions missing for some frames";
  }
  if (parsed && !(std::isfinite(motion.FrameRate) && motion.FrameRate > 0))
  {
    return "a frame rate that is not a positive number";
  }
  for (const double value : parsed ? motion.Positions : std::vector<double>())
  {
    if (!std::isfinite(value))
    {
      return "a position that is not finite";
    }
  }
  return std::string();
}
}

MotionDatabase SeedDatabase()
{
  MotionDatabase database;
  Diagnostics diagnostics;
  database.Configure({ "A.kneeRightAngle,A.kneeLeftAngle", "A.handRightLift" }, 'A',
    QuirkVariant::Faithful, diagnostics);
  database.Append({ "walk.bvh", "", 90, 120.0 },
    { { { 0, 30, 0 }, { 30, 20, 3 }, { 50, 40, 1 } }, { { 0, 45, 1 }, { 45, 45, 0 } } });
  database.Append(
    { "07_01.amc", "07.asf", 12, 60.0 }, { { { 0, 12, 2 } }, { { 0, 5, 0 }, { 5, 7, 1 } } });
  return database;
}

InputLimits Limits()
{
  InputLimits limits;
  // Depth as high as joints: the BVH hierarchy is parsed without recursion, so any depth the
  // input can spell must be safe.
  limits.MaximumJoints = 100000;
  limits.MaximumNestingDepth = 100000;
  limits.MaximumFrames = 100000;
  limits.MaximumJointFrames = 2000000;
  return limits;
}

std::string CheckAsf(std::string_view input)
{
  Motion motion;
  Diagnostics diagnostics;
  const bool parsed = ParseAsfString(input, "fuzz.asf", motion.Skel, diagnostics, Limits());
  if (parsed)
  {
    motion.FrameCount = 1;
    motion.ChannelValues.assign(motion.Skel.ChannelCount(), 0.0);
    ComputePositions(motion);
  }
  return CheckMotion(parsed, motion, diagnostics);
}

std::string CheckAmc(std::string_view input)
{
  // Parsed once: every input reads against the same skeleton.
  static Diagnostics skeletonDiagnostics;
  static const Skeleton skeleton = []
  {
    Skeleton parsed;
    ParseAsfString(AmcSkeleton, "fuzz.asf", parsed, skeletonDiagnostics);
    return parsed;
  }();
  if (skeletonDiagnostics.HasErrors())
  {
    return "the fixed skeleton does not parse: " + skeletonDiagnostics.FirstError();
  }
  Motion motion;
  motion.Skel = skeleton;
  Diagnostics diagnostics;
  const bool parsed = ParseAmcString(input, "fuzz.amc", motion, diagnostics, 0.0, Limits());
  return CheckMotion(parsed, motion, diagnostics);
}

std::string CheckBvh(std::string_view input)
{
  Motion motion;
  Diagnostics diagnostics;
  const bool parsed = ParseBvhString(input, "fuzz.bvh", motion, diagnostics, 0.0, Limits());
  return CheckMotion(parsed, motion, diagnostics);
}

namespace
{
// A scene behind its mode byte, read in a child process (the production path) or in this one.
std::string CheckSceneRead(std::string_view input, bool isolated)
{
  if (input.empty())
  {
    return std::string();
  }
  constexpr const char* Names[4] = { "fuzz.glb", "fuzz.gltf", "fuzz.dae", "fuzz.fbx" };
  const std::string bytes(input.substr(1));
  const char* name = Names[input[0] & 3];
  Motion motion;
  Diagnostics diagnostics;
  const bool parsed = isolated
    ? ReadSceneMemory(bytes, name, motion, diagnostics, 0.0, Limits())
    : ReadSceneMemoryInThisProcess(bytes, name, motion, diagnostics, 0.0, Limits());
  return CheckMotion(parsed, motion, diagnostics);
}
}

std::string CheckScene(std::string_view input)
{
  return CheckSceneRead(input, true);
}

std::string CheckSceneInProcess(std::string_view input)
{
  return CheckSceneRead(input, false);
}

std::string CheckNamePattern(std::string_view input)
{
  const std::size_t split = input.find('\n');
  const std::string pattern(input.substr(0, split));
  const std::string name(split == std::string_view::npos ? "" : input.substr(split + 1));
  NamePattern parsed;
  Diagnostics diagnostics;
  if (!parsed.Parse(pattern, "fuzz", diagnostics))
  {
    return diagnostics.FirstError().empty() ? "a refused pattern without a message" : "";
  }
  std::vector<std::string> captures;
  const bool matched = parsed.Match(name, captures);
  if (matched ? captures.size() != parsed.PlaceholderCount() : !captures.empty())
  {
    return "captures that do not fit the placeholders";
  }
  // The pattern with its captures in place of the placeholders spells the name; the regular
  // expression is the reference on small cases (its backtracking is exponential in placeholders).
  std::string spelled, expression;
  for (std::size_t i = 0, p = 0; i < pattern.size(); ++i)
  {
    if (pattern[i] == '<')
    {
      i = pattern.find('>', i);
      spelled += matched ? captures[p++] : std::string();
      expression += "(.+?)";
      continue;
    }
    spelled += pattern[i];
    if (std::string("\\^$.|?*+()[]{}").find(pattern[i]) != std::string::npos)
    {
      expression += '\\';
    }
    expression += pattern[i];
  }
  if (matched && spelled != name)
  {
    return "captures that do not spell the name";
  }
  // The expression's '.' stops at line ends; file names hold none.
  if (pattern.size() > 32 || name.size() > 32 || parsed.PlaceholderCount() > 5 ||
    name.find_first_of("\r\n") != std::string::npos)
  {
    return std::string();
  }
  std::smatch match;
  const bool expected =
    std::regex_match(name, match, std::regex(expression, std::regex::ECMAScript));
  if (matched != expected)
  {
    return matched ? "a match the regular expression refuses" : "a match missed";
  }
  for (std::size_t p = 0; matched && p < captures.size(); ++p)
  {
    if (captures[p] != match[p + 1].str())
    {
      return "a capture unlike the regular expression's";
    }
  }
  return std::string();
}

std::string CheckIndex(std::string_view input)
{
  if (input.empty())
  {
    return std::string();
  }
  std::string bytes(input.substr(1));
  if ((input[0] & 1) == 0 && bytes.size() >= IndexHeaderBytes)
  {
    bytes = SealIndex(bytes); // all of it the payload, sealed: the values must hold their own
  }
  MotionDatabase database;
  Diagnostics diagnostics;
  const bool parsed = ParseDatabase(bytes, "fuzz.mocapidx", database, diagnostics);
  if (parsed != diagnostics.FirstError().empty())
  {
    return "the result and the errors disagree";
  }
  if (parsed && SerializeDatabase(database) != bytes)
  {
    return "the loaded index does not write back to the same bytes";
  }
  return std::string();
}

std::string CheckTemplate(std::string_view input)
{
  if (input.empty())
  {
    return std::string();
  }
  std::string text(input.substr(1));
  if ((input[0] & 1) == 0)
  {
    // Drop any checksum line, then append the right one.
    const std::size_t last = text.rfind("\nchecksum ");
    if (last != std::string::npos)
    {
      text.resize(last + 1);
    }
    if (text.empty() || text.back() != '\n')
    {
      text += '\n';
    }
    char line[40];
    std::snprintf(line, sizeof(line), "checksum %016llx\n",
      static_cast<unsigned long long>(IndexChecksum(text)));
    text += line;
  }
  MotionTemplate parsed;
  Diagnostics diagnostics;
  const bool ok = ParseTemplate(text, "fuzz.mocaptpl", parsed, diagnostics);
  if (ok != diagnostics.FirstError().empty())
  {
    return "the result and the errors disagree";
  }
  if (!ok)
  {
    return std::string();
  }
  MotionTemplate again;
  Diagnostics second;
  if (!ParseTemplate(SerializeTemplate(parsed), "again.mocaptpl", again, second))
  {
    return "a parsed template does not parse again: " + second.FirstError();
  }
  if (SerializeTemplate(again) != SerializeTemplate(parsed))
  {
    return "a parsed template does not write back alike";
  }
  return std::string();
}
}
}
