// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/GalleryCommand.h"

#include "Common/AnimationOutput.h"
#include "Common/ImageOutput.h"
#include "Common/QueryPipeline.h"
#include "Common/VtkPipeline.h"
#include "Core/ParameterRange.h"

#include "vtkCallbackCommand.h"
#include "vtkMocapHitGallery.h"
#include "vtkMocapIndex.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <vector>

namespace mocap
{
namespace apps
{
std::string GalleryCommand::Summary() const
{
  return "query by example and render the hits as rows of poses to PNG, SVG or PDF";
}

std::string GalleryCommand::Usage() const
{
  return "mocap gallery DB.mocapidx --example FILE[:START-END] [--also FILE[:START-END]...]\n"
         "              [query options] [--top N] -o OUT.png\n\n"
         "The example comes first (highlighted), then one row per hit: poses sampled evenly over\n"
         "the hit's frames, each placed at the origin, the first facing the viewer. Renders\n"
         "offscreen (under xvfb-run on a machine without a display). Exit codes as for every "
         "command (mocap --help).\n\n"
         "Example: xvfb-run -a mocap gallery hdm05.mocapidx --example "
         "../shared/data/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc "
         "--features A.kneeRightAngle,A.kneeLeftAngle --top 8 -o squats.png";
}

void GalleryCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("index", po::value(&this->IndexPath), "the index file (mocap index -o)")(
    "output,o", po::value(&this->OutputPath),
    "image to write: .png, or .pdf, .eps or .ps: vector graphics (temporary name, then renamed)")(
    "poses", po::value(&this->Poses)->default_value(6), "poses per row")("view",
    po::value(&this->View)->default_value("three-quarter"),
    "every row's camera, the first pose's facing normalised: front, three-quarter (turned 35 "
    "degrees) or side (turned 90: sagittal motions, kicks, squats, walks)")("columns",
    po::value(&this->Columns)->default_value(1),
    "tiles per row of the grid")("tile-width", po::value(&this->TileWidth)->default_value(900),
    "tile width in pixels")("tile-height", po::value(&this->TileHeight)->default_value(150),
    "tile height in pixels")("animate", po::bool_switch(&this->Animate),
    "write the example and the hits playing side by side, one pose a tile: -o NAME.ogv (Ogg "
    "Theora) or NAME.png (NAME/0000.png, ...: a folder NAME of frames, replaced whole), at the "
    "example's rate (every n-th frame, about "
    "30 a second), as long as the longest tile; tiles 240 x 300, 4 a row unless --columns or "
    "--tile-* say [Default: off]")(
    "quiet,q", po::bool_switch(&this->Quiet), "no progress display [Default: off]");
  this->Query.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("index", 1);
}

void GalleryCommand::Validate(const po::variables_map& variables)
{
  // An animation shows one pose a tile: tiles side by side, upright, unless told otherwise.
  const auto defaulted = [&](const char* option)
  { return !variables.count(option) || variables[option].defaulted(); };
  if (this->Animate && defaulted("columns") && defaulted("tile-width") && defaulted("tile-height"))
  {
    this->Columns = 4;
    this->TileWidth = 240;
    this->TileHeight = 300;
  }
  if (this->IndexPath.empty() || this->OutputPath.empty())
  {
    throw UsageError("expected an index, --example FILE[:START-END] and -o OUT.png");
  }
  AnimationOutput::CheckOutput(this->Animate, this->OutputPath);
  this->Query.Validate();
  this->Input.Validate();
  RequireRange(vtkMocapHitGallery::PosesRange, this->Poses); // the gallery's, for Python too
  if (this->View != "front" && this->View != "three-quarter" && this->View != "side")
  {
    throw UsageError("--view: expected front, three-quarter or side, found '" + this->View + "'");
  }
  RequireRange(vtkMocapHitGallery::ColumnsRange, this->Columns);
  RequireRange("--tile-width", this->TileWidth, 64, MaximumTileSide);
  RequireRange("--tile-height", this->TileHeight, 64, MaximumTileSide);
  if (this->Query.Options.Top > 0)
  {
    this->CheckImageSize(this->Query.Options.Top);
  }
}

void GalleryCommand::CheckImageSize(long long hits) const
{
  // The example's tile and one per hit, in rows of --columns tiles: the whole image is held in
  // memory and encoded at once, so it is bounded too.
  const long long tiles = hits + 1;
  const long long rows = (tiles + this->Columns - 1) / this->Columns;
  const long long width = static_cast<long long>(this->Columns) * this->TileWidth;
  const long long height = rows * this->TileHeight;
  if (width > MaximumImageSide || height > MaximumImageSide)
  {
    throw UsageError("--columns, --tile-width, --tile-height and --top: expected an image of at "
                     "most " +
      std::to_string(MaximumImageSide) + " pixels a side, found " + std::to_string(width) + "x" +
      std::to_string(height) + " (" + std::to_string(rows) + " rows of " +
      std::to_string(this->Columns) + " tiles for " + Counted(hits, "hit") + " and the example)");
  }
}

void GalleryCommand::WriteAnimation(vtkMocapHitGallery* gallery, const QueryPipeline& pipeline,
  const std::vector<vtkAlgorithm*>& watched, std::ostream& err) const
{
  // The pace of the example's recording (about 30 frames a second); every tile plays at its own
  // recording's rate and holds its last pose once it ends.
  int step = 1;
  const double fps = AnimationOutput::FrameRate(pipeline.Reader->GetOutput(), step);
  gallery->SetAnimationTime(0);
  UpdatePipeline(gallery, watched, err);
  const long long frames =
    std::max(1LL, static_cast<long long>(std::ceil(gallery->GetAnimationDuration() * fps - 1e-6)));
  AnimationOutput animation(this->OutputPath, gallery, fps);
  const std::function<void(double)> show = this->Quiet
    ? std::function<void(double)>()
    : ProgressPercent(err, "animating " + Counted(frames, "frame"));
  for (long long k = 0; k < frames; ++k)
  {
    gallery->SetAnimationTime(k / fps);
    UpdatePipeline(gallery, watched, err);
    animation.WriteFrame();
    if (show)
    {
      show(static_cast<double>(k + 1) / frames);
    }
  }
  ReportWritten(err, this->OutputPath, animation.Finish());
}

int GalleryCommand::Execute(std::ostream& out, std::ostream& err)
{
  RequireDisplay(); // before the query
  Diagnostics diagnostics;
  vtkNew<vtkMocapIndex> index;
  if (!index->Load(this->IndexPath.c_str(), diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  const MotionDatabase& database = *index->GetDatabase();
  QueryPipeline pipeline(this->Query, this->Input, index);
  vtkMocapReader* reader = pipeline.Reader;
  vtkNew<vtkMocapHitGallery> gallery;
  gallery->SetInputData(0, pipeline.Hits);
  gallery->SetInputConnection(1, reader->GetOutputPort());
  gallery->SetIndex(index);
  gallery->SetPosesPerHit(this->Poses);
  gallery->SetViewAzimuth(this->View == "front" ? 0.0 : this->View == "side" ? 90.0 : 35.0);
  gallery->SetColumns(this->Columns);
  gallery->SetTileSize(this->TileWidth, this->TileHeight);
  // Refuses an output it cannot write, first.
  std::unique_ptr<ImageOutput> image =
    this->Animate ? nullptr : std::make_unique<ImageOutput>(gallery, this->OutputPath);
  std::vector<vtkAlgorithm*> watched = pipeline.Watched();
  watched.push_back(gallery);
  // The hits first: the image has a tile for each (--top 0: for every one) and the example's.
  const long long found = pipeline.Run(database, this->IndexPath, err);
  this->CheckImageSize(found);
  gallery->SetMaximumHits(static_cast<int>(found));
  gallery->SetExampleFirstFrame(pipeline.Found.First);
  gallery->SetExampleLastFrame(pipeline.Found.Last);
  if (this->Animate)
  {
    this->WriteAnimation(gallery, pipeline, watched, err);
  }
  vtkNew<vtkCallbackCommand> progress;
  std::function<void(double)> show;
  if (!this->Quiet && !this->Animate)
  {
    show = ProgressPercent(err, "drawing " + Counted(found, "hit"));
    progress->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
      { (*static_cast<std::function<void(double)>*>(client))(*static_cast<double*>(call)); });
    progress->SetClientData(&show);
    gallery->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  if (image)
  {
    UpdatePipeline(gallery, watched, err);
    image->Write();
  }
  out << this->OutputPath << ": the example and " << Counted(found, "hit") << ", matching on "
      << pipeline.MatchedText() << ", " << Counted(pipeline.Found.Result.Mismatches, "mismatch")
      << "\n";
  return 0;
}

} // namespace apps
} // namespace mocap
