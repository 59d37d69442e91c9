// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ExportCommand.h
 * @brief `mocap export`: joint world positions as CSV (`file,frame,joint,x,y,z`).
 */
#ifndef mocap_apps_ExportCommand_h
#define mocap_apps_ExportCommand_h

#include "Common/Command.h"
#include "Common/MotionBatch.h"
#include "Common/MotionInput.h"

#include <utility>
#include <vector>

namespace mocap
{
namespace apps
{

class ExportCommand : public Command
{
public:
  std::string Name() const override { return "export"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override
  {
    return this->Input.With(ClipFiles(this->Paths)); // a clip FILE:START-END reads FILE
  }
  std::vector<NamedOutput> OutputPaths() const override { return { { "-o", this->OutputPath } }; }

  /// Parses "0,99,200-210" into sorted unique frame indices; throws UsageError.
  static std::vector<int> ParseFrameList(const std::string& text);
  /// The same as (first, last) ranges, not expanded, for checking before expanding.
  static std::vector<std::pair<int, int>> ParseFrameRanges(const std::string& text);
  /// The sorted unique frames of ranges.
  static std::vector<int> Expand(const std::vector<std::pair<int, int>>& ranges);

private:
  std::vector<std::string> Paths;
  int Threads = 0;
  std::string Frames;
  std::string OutputPath;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
