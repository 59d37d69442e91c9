// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PlotCommand.h
 * @brief `mocap plot`: a segmentation plot (binary strips over time) and a 3D view of chosen
 * joints' trajectories coloured by segment, rendered offscreen to one PNG.
 */
#ifndef mocap_apps_PlotCommand_h
#define mocap_apps_PlotCommand_h

#include "Common/AnimationOutput.h"
#include "Common/Command.h"
#include "Common/ExampleCut.h"
#include "Common/FeatureOptions.h"
#include "Common/MotionInput.h"

class vtkPolyData;

namespace mocap
{
namespace apps
{

class PlotCommand : public Command
{
public:
  /// `mocap plot` (strips and trajectories), or under another name with another default view:
  /// `mocap render` is the trajectory view alone.
  explicit PlotCommand(std::string name = "plot", std::string defaultView = "both")
    : CommandName(std::move(name))
    , DefaultView(std::move(defaultView))
  {
  }
  std::string Name() const override { return this->CommandName; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override
  {
    return this->Input.With({ ExampleCut::Parse(this->Path, "FILE", UsageExit).Path });
  }
  std::vector<NamedOutput> OutputPaths() const override
  {
    return { AnimationOutput::Output(this->Animate, this->OutputPath) };
  }

private:
  std::string CommandName;
  std::string DefaultView;
  std::string Path;
  std::string OutputPath;
  std::string Joints;
  std::string View;
  std::string Title;
  int Width = 800;
  bool Animate = false;

  /// --animate: the featured sequence playing, frame after frame, to the output.
  void WriteAnimation(vtkPolyData* featured, const std::string& title, std::ostream& err) const;
  FeatureOptions Selection;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
