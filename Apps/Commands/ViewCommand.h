// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ViewCommand.h
 * @brief `mocap view`: an interactive window playing a recording, or a query's example and hits.
 */
#ifndef mocap_apps_ViewCommand_h
#define mocap_apps_ViewCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"

namespace mocap
{
namespace apps
{

class ViewCommand : public Command
{
public:
  ViewCommand()
  {
    this->Query.TakesMoreExamples = true;
    this->Query.WritesHits = true;
  }
  std::string Name() const override { return "view"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override
  {
    // Without --example, FILE may be a clip, FILE:START-END.
    const std::string path = this->Query.Example.empty()
      ? ExampleCut::Parse(this->Path, "FILE", UsageExit).Path
      : this->Path;
    return this->Input.With(this->Query.ExamplePaths({ path }));
  }
  std::vector<NamedOutput> OutputPaths() const override
  {
    return { { "--screenshot", this->ScreenshotPath }, { "--hits", this->Query.HitsPath } };
  }

private:
  std::string Path;
  std::string Keys;
  std::string ScreenshotPath;
  int Width = 960;
  int Height = 600;
  QueryArguments Query;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
