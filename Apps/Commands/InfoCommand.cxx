// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/InfoCommand.h"

#include "Common/Json.h"
#include "Common/MotionBatch.h"
#include "Core/Diagnostics.h"
#include "Core/FileText.h"

#include <cstdio>
#include <filesystem>
#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
struct MotionSummary
{
  std::string Path;
  std::string Format;
  int Joints = 0;
  int EndSites = 0;
  int Channels = 0;
  std::string Convention;
  std::vector<std::string> MappedRoles;
  std::vector<std::string> UnmappedRoles;
  /// Per role, the joint playing it ("" when none) and how it was chosen.
  std::array<std::string, RoleCount> RoleJoints;
  std::array<std::string, RoleCount> RoleRules;
  int Frames = 0;
  double FrameRate = 0;
  double Duration = 0;
  std::array<double, 6> Bounds{}; ///< in file units
  /// How long a file unit is, where the format says (ASF: inches times its length unit); 0
  /// where it does not (BVH, scenes).
  double CentimetresPerUnit = 0;
  /// The frames of a clip the path named (FILE:START-END), inclusive; none: -1.
  int ClipFirst = -1;
  int ClipLast = -1;
};

std::string FormatName(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  return extension == ".bvh" ? "BVH"
    : extension == ".amc"    ? "ASF/AMC"
    : extension == ".fbx"    ? "FBX"
    : extension == ".dae"    ? "Collada"
                             : "glTF";
}

MotionSummary Summarize(const Motion& motion)
{
  MotionSummary summary;
  summary.Path = motion.SourcePath;
  summary.Format = FormatName(motion.SourcePath);
  summary.Joints = motion.JointCount();
  for (const Joint& joint : motion.Skel.Joints)
  {
    summary.EndSites += joint.IsEndSite ? 1 : 0;
  }
  summary.Channels = motion.Skel.ChannelCount();
  summary.Convention = motion.Skel.RoleConventionName;
  summary.RoleRules = motion.Skel.RoleRules;
  for (Role role : AllRoles())
  {
    const int joint = motion.Skel.RoleJoint(role);
    (joint >= 0 ? summary.MappedRoles : summary.UnmappedRoles)
      .push_back(std::string(RoleName(role)));
    summary.RoleJoints[static_cast<int>(role)] = joint >= 0 ? motion.Skel.Joints[joint].Name : "";
  }
  summary.Frames = motion.FrameCount;
  summary.FrameRate = motion.FrameRate;
  summary.Duration = motion.Duration();
  summary.Bounds = motion.Bounds();
  if (motion.Skel.IsAcclaim && motion.Skel.LengthUnit > 0)
  {
    summary.CentimetresPerUnit = 2.54 / motion.Skel.LengthUnit;
  }
  return summary;
}

std::string Join(const std::vector<std::string>& items)
{
  std::string text;
  for (const std::string& item : items)
  {
    text += (text.empty() ? "" : ", ") + item;
  }
  return text;
}

void PrintText(const MotionSummary& s, bool roleTable, std::ostream& out)
{
  out << s.Path << '\n';
  out << "  format    " << s.Format << ", " << s.Joints << " joints";
  if (s.EndSites > 0)
  {
    out << " (" << s.EndSites << " end sites)";
  }
  out << ", " << s.Channels << " channels\n";
  out << "  roles     " << s.MappedRoles.size() << "/" << RoleCount << " mapped (" << s.Convention
      << ")";
  if (!s.UnmappedRoles.empty())
  {
    out << "; unmapped: " << Join(s.UnmappedRoles);
  }
  out << '\n';
  for (int role = 0; roleTable && role < RoleCount; ++role)
  {
    char line[80];
    std::snprintf(line, sizeof(line), "    %-10s %-24s ", RoleName(static_cast<Role>(role)).data(),
      s.RoleJoints[role].empty() ? "-" : s.RoleJoints[role].c_str());
    out << line << s.RoleRules[role] << '\n';
  }
  out << "  frames    " << s.Frames << " at " << FormatNumber("%.2f", s.FrameRate) << " Hz, "
      << FormatNumber("%.3f", s.Duration) << " s\n";
  if (s.ClipFirst >= 0)
  {
    out << "  clip      frames " << s.ClipFirst << "-" << s.ClipLast << " ("
        << FormatNumber("%.3f", s.ClipFirst / s.FrameRate) << "-"
        << FormatNumber("%.3f", s.ClipLast / s.FrameRate) << " s), " << s.ClipLast - s.ClipFirst + 1
        << " frames\n";
  }
  out << "  bounds    x [" << FormatNumber("%.3f", s.Bounds[0]) << ", "
      << FormatNumber("%.3f", s.Bounds[1]) << "]  y [" << FormatNumber("%.3f", s.Bounds[2]) << ", "
      << FormatNumber("%.3f", s.Bounds[3]) << "]  z [" << FormatNumber("%.3f", s.Bounds[4]) << ", "
      << FormatNumber("%.3f", s.Bounds[5]) << "] file units"
      << (s.CentimetresPerUnit > 0
             ? " (" + FormatNumber("%.3g", s.CentimetresPerUnit) + " cm each, from the ASF)"
             : std::string(" (the format does not say how long)"))
      << "\n";
}

std::string JsonStrings(const std::vector<std::string>& items)
{
  std::string text = "[";
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    text += (i ? ", " : "") + JsonString(items[i]);
  }
  return text + "]";
}

void PrintJson(const MotionSummary& s, std::ostream& out)
{
  out << "{\"file\": " << JsonString(s.Path) << ", \"format\": " << JsonString(s.Format)
      << ", \"joints\": " << s.Joints << ", \"endSites\": " << s.EndSites
      << ", \"channels\": " << s.Channels << ", \"roleConvention\": " << JsonString(s.Convention)
      << ", \"mappedRoles\": " << JsonStrings(s.MappedRoles)
      << ", \"unmappedRoles\": " << JsonStrings(s.UnmappedRoles) << ", \"roles\": {";
  for (int role = 0; role < RoleCount; ++role)
  {
    out << (role ? ", " : "") << JsonString(std::string(RoleName(static_cast<Role>(role))))
        << ": {\"joint\": "
        << (s.RoleJoints[role].empty() ? std::string("null") : JsonString(s.RoleJoints[role]))
        << ", \"rule\": " << JsonString(s.RoleRules[role]) << "}";
  }
  out << "}, \"frames\": " << s.Frames << ", \"clip\": "
      << (s.ClipFirst >= 0 ? "{\"first\": " + std::to_string(s.ClipFirst) +
               ", \"last\": " + std::to_string(s.ClipLast) + "}"
                           : std::string("null"))
      << ", \"frameRate\": " << JsonNumber(s.FrameRate)
      << ", \"duration\": " << JsonNumber(s.Duration) << ", \"bounds\": [";
  for (int i = 0; i < 6; ++i)
  {
    out << (i ? ", " : "") << JsonNumber(s.Bounds[i]);
  }
  out << "], \"centimetresPerUnit\": "
      << (s.CentimetresPerUnit > 0 ? JsonNumber(s.CentimetresPerUnit) : std::string("null")) << "}";
}
}

std::string InfoCommand::Summary() const
{
  return "describe motion files: skeleton, roles, frames, rate, duration, bounds";
}

std::string InfoCommand::Usage() const
{
  return "mocap info [PATH...] [--json] [--roles] [--skeleton ASF]\n\n"
         "Folders are walked recursively for .bvh, .amc, .fbx, .glb, .gltf and .dae files. With\n"
         "no PATH, reads the\n"
         "default corpus (Debian's assimp-testmodels BVH folder and the shared data folder).\n"
         "An AMC found in a folder without a matching ASF is skipped with a warning; named\n"
         "directly, it is an error.\n\n"
         "Example: mocap info ../shared/data/hdm05 --json";
}

void InfoCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("path", po::value(&this->Paths)->multitoken(),
    "motion files or folders [Default: the default corpus]")("json", po::bool_switch(&this->Json),
    "print a JSON object per file, in a JSON array [Default: off, text]")("roles",
    po::bool_switch(&this->RoleTable),
    "list each role's joint and the convention or rule that chose it [Default: off; JSON "
    "always has them]");
  this->Input.AddOptions(options);
  positional.add("path", -1);
}

int InfoCommand::Execute(std::ostream& out, std::ostream& err)
{
  const std::vector<std::string> paths = this->Paths.empty() ? DefaultCorpus() : this->Paths;
  if (paths.empty())
  {
    throw CommandError("no path given and no default corpus found (install assimp-testmodels "
                       "or pass a motion file or folder)");
  }
  Diagnostics collectDiagnostics;
  // A clip, FILE:START-END, describes its recording and its frames.
  const std::vector<NamedRecording> recordings = CollectRecordings(paths, collectDiagnostics);
  PrintWarnings(collectDiagnostics, err);
  ThrowIfErrors(collectDiagnostics);

  int read = 0, failed = 0, skipped = 0;
  long totalFrames = 0;
  double totalSeconds = 0;
  if (this->Json)
  {
    out << "[";
  }
  for (const NamedRecording& recording : recordings)
  {
    const MotionFileEntry& file = recording.File;
    Diagnostics diagnostics;
    LoadOptions options;
    Motion motion;
    if (!this->Input.MakeLoadOptions(file.Path, options, diagnostics) && file.FoundInFolder)
    {
      err << "warning: skipped " << diagnostics.FirstError() << '\n';
      ++skipped;
      continue;
    }
    if (!diagnostics.HasErrors())
    {
      LoadMotion(options, motion, diagnostics);
    }
    PrintWarnings(diagnostics, err);
    if (diagnostics.HasErrors())
    {
      err << "error: " << diagnostics.FirstError() << '\n';
      ++failed;
      continue;
    }
    MotionSummary summary = Summarize(motion);
    if (recording.IsClip())
    {
      try
      {
        const FrameSpan span = FramesNamed(recording.NamedAs, motion);
        summary.ClipFirst = span.First;
        summary.ClipLast = span.Last;
      }
      catch (const CommandError& beyond)
      {
        err << "error: " << beyond.what() << '\n';
        ++failed;
        continue;
      }
    }
    if (this->Json)
    {
      out << (read ? ",\n " : "\n ");
      PrintJson(summary, out);
    }
    else
    {
      PrintText(summary, this->RoleTable, out);
    }
    ++read;
    totalFrames += motion.FrameCount;
    totalSeconds += motion.Duration();
  }
  if (this->Json)
  {
    out << "\n]\n";
  }
  err << Counted(read, "motion") << " read (" << Counted(totalFrames, "frame") << ", "
      << FormatNumber("%.1f", totalSeconds / 60.0) << " min)";
  if (skipped)
  {
    err << ", " << skipped << " skipped";
  }
  if (failed)
  {
    err << ", " << failed << " failed";
  }
  err << '\n';
  if (failed)
  {
    throw CommandError(std::to_string(failed) + " of " + std::to_string(recordings.size()) +
      " files could not be read (see above)");
  }
  return 0;
}

} // namespace apps
} // namespace mocap
