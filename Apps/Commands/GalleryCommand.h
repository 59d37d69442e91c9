// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GalleryCommand.h
 * @brief `mocap gallery`: runs a query by example and renders the hits as rows of poses.
 */
#ifndef mocap_apps_GalleryCommand_h
#define mocap_apps_GalleryCommand_h

#include "Common/AnimationOutput.h"
#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"

class vtkAlgorithm;
class vtkMocapHitGallery;

namespace mocap
{
namespace apps
{

class QueryPipeline;

class GalleryCommand : public Command
{
public:
  GalleryCommand()
  {
    this->Query.TakesMoreExamples = true;
    this->Query.WritesHits = true;
  }
  std::string Name() const override { return "gallery"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override
  {
    return this->Input.With(this->Query.ExamplePaths({ this->IndexPath }));
  }
  std::vector<NamedOutput> OutputPaths() const override
  {
    return { AnimationOutput::Output(this->Animate, this->OutputPath),
      { "--hits", this->Query.HitsPath } };
  }

private:
  std::string IndexPath;
  std::string OutputPath;
  /// Bounds on the tiles and the whole image, in pixels.
  static constexpr int MaximumTileSide = 4096;
  static constexpr int MaximumImageSide = 16384;

  /// Throws UsageError when the image of `hits` and the example would be too large.
  void CheckImageSize(long long hits) const;
  /// --animate: the tiles playing, frame after frame, to the output.
  void WriteAnimation(vtkMocapHitGallery* gallery, const QueryPipeline& pipeline,
    const std::vector<vtkAlgorithm*>& watched, std::ostream& err) const;

  int Poses = 6;
  std::string View = "three-quarter";
  bool Quiet = false;
  bool Animate = false;
  int Columns = 1;
  int TileWidth = 900;
  int TileHeight = 150;
  QueryArguments Query;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
