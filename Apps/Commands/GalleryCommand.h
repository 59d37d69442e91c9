// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GalleryCommand.h
 * @brief `mocap gallery`: runs a query by example and renders the hits as rows of poses.
 */
#ifndef mocap_apps_GalleryCommand_h
#define mocap_apps_GalleryCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"

namespace mocap
{
namespace apps
{

class GalleryCommand : public Command
{
public:
  GalleryCommand() { this->Query.TakesMoreExamples = true; }
  std::string Name() const override { return "gallery"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;

private:
  std::string IndexPath;
  std::string OutputPath;
  int Poses = 6;
  int Columns = 1;
  int TileWidth = 900;
  int TileHeight = 150;
  QueryArguments Query;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
