// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/PlotCommand.h"

#include "Common/AnimationOutput.h"
#include "Common/ImageOutput.h"
#include "Common/VtkPipeline.h"

#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapMotionViewer.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkMocapReader.h"
#include "vtkMocapSegmentPlot.h"
#include "vtkMocapSegmentationFilter.h"
#include "vtkMocapTrajectoryView.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <filesystem>
#include <ostream>

namespace mocap
{
namespace apps
{

std::string PlotCommand::Summary() const
{
  return this->DefaultView == "trajectories"
    ? "render chosen joints' trajectories coloured by feature segment to PNG, SVG or PDF"
    : "render a segmentation plot and trajectories by segment to PNG, SVG or PDF";
}

std::string PlotCommand::Usage() const
{
  const std::string usage = "mocap " + this->CommandName +
    " FILE [--features a,b,... | --group NAME] [--joints rankle,lankle] -o OUT.png\n\n"
    "Renders offscreen (Debian's VTK needs an X display: run under xvfb-run on a server).\n";
  if (this->DefaultView == "trajectories")
  {
    return usage +
      "Draws the chosen joints' trajectories in 3D, coloured by the segment code of the chosen\n"
      "features (a colour per code, with a legend); --view both adds the strips of `mocap "
      "plot`.\n\n"
      "Example: xvfb-run -a mocap render ../shared/data/cmu-amc/amc/07_01-walk.amc --features "
      "A.footRightBack,A.footLeftBack --joints rankle,lankle,root -o walk.png";
  }
  return usage +
    "The strips show each feature over time, the first on top, with the segment boundaries;\n"
    "the 3D view below them the chosen joints' trajectories coloured by segment code.\n\n"
    "Example: xvfb-run -a mocap plot "
    "../shared/data/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc --features "
    "A.kneeRightAngle,A.kneeLeftAngle -o squat.png";
}

void PlotCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("file", po::value(&this->Path), "the motion file (.bvh or .amc)")(
    "output,o", po::value(&this->OutputPath),
    "image to write: .png, or .svg, .pdf, .eps or .ps: vector graphics (temporary name, then "
    "renamed; --view both: .png)")("joints",
    po::value(&this->Joints)->default_value("rankle,lankle"),
    "joints of the 3D view, by canonical role or joint name")("view",
    po::value(&this->View)->default_value(this->DefaultView),
    "what to draw: strips, trajectories, or both (strips above the 3D view)")(
    "title", po::value(&this->Title), "plot title [Default: the file name]")(
    "width", po::value(&this->Width)->default_value(800), "image width in pixels")("animate",
    po::bool_switch(&this->Animate),
    "write the recording playing instead (the skeleton coloured by segment, the root's path, the "
    "features on; as `mocap view` shows it): -o NAME.ogv (Ogg Theora) or NAME.png "
    "(NAME/0000.png, ...: a folder NAME of frames, replaced whole), width x 3/5 width, at the "
    "recording's rate (every n-th frame, about "
    "30 a second) and length [Default: off]");
  this->Selection.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("file", 1);
}

void PlotCommand::Validate(const po::variables_map& variables)
{
  if (!variables.count("file") || this->OutputPath.empty())
  {
    throw UsageError("expected a motion FILE and -o OUT.png");
  }
  ExampleCut::Parse(this->Path, "FILE", UsageExit); // a clip FILE:START-END must be well formed
  if (this->View != "strips" && this->View != "trajectories" && this->View != "both")
  {
    throw UsageError("--view: expected strips, trajectories or both, found '" + this->View + "'");
  }
  AnimationOutput::CheckOutput(this->Animate, this->OutputPath);
  if (this->View == "both" && ImageOutput::IsVector(this->OutputPath))
  {
    throw UsageError("--view both: expected -o OUT.png (vector graphics are written for "
                     "--view strips and --view trajectories)");
  }
  if (this->Width < 64 || this->Width > 8192)
  {
    throw UsageError("--width: expected 64 to 8192 pixels, found " + std::to_string(this->Width));
  }
  this->Selection.Validate();
  this->Input.Validate();
}

void PlotCommand::WriteAnimation(
  vtkPolyData* featured, const std::string& title, std::ostream& err) const
{
  vtkNew<vtkPolyData> sequence;
  sequence->ShallowCopy(featured);
  vtkNew<vtkMocapMotionViewer> viewer;
  viewer->SetSize(this->Width, this->Width * 3 / 5);
  viewer->ControlsOff();
  viewer->AddSequence(sequence, title.c_str());
  if (!viewer->Initialize(true))
  {
    throw CommandError(vtkMocapOffscreenImage::NoDisplay);
  }
  int step = 1;
  const double fps = AnimationOutput::FrameRate(sequence, step);
  AnimationOutput animation(this->OutputPath, viewer->GetImage(), fps);
  for (long long frame = 0; frame < viewer->GetNumberOfFrames(); frame += step)
  {
    viewer->SetCurrentFrame(frame);
    viewer->Render();
    animation.WriteFrame();
  }
  ReportWritten(err, this->OutputPath, animation.Finish());
}

int PlotCommand::Execute(std::ostream&, std::ostream& err)
{
  RequireDisplay();
  const FeatureSelection selection = this->Selection.Resolve();
  std::string names;
  for (const std::string& id : selection.Ids())
  {
    names += (names.empty() ? "" : ",") + id;
  }
  const std::string title =
    this->Title.empty() ? std::filesystem::path(this->Path).filename().string() : this->Title;

  vtkNew<vtkMocapReader> reader;
  ConfigureClipReader(reader, this->Path, "FILE", this->Input, err);
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputConnection(reader->GetOutputPort());
  features->SetFeatureNames(names.c_str());
  features->SetQuirkVariant(selection.Variant == QuirkVariant::Faithful
      ? vtkMocapFeatureFilter::FAITHFUL
      : vtkMocapFeatureFilter::BODY_RELATIVE);
  if (this->Animate)
  {
    features->SetWholeSequence(true);
    UpdatePipeline(features, { reader, features }, err);
    this->WriteAnimation(features->GetOutput(), title, err);
    return 0;
  }
  vtkNew<vtkMocapSegmentPlot> strips;
  strips->SetInputConnection(features->GetOutputPort(1));
  strips->SetTitle(title.c_str());
  strips->SetWidth(this->Width);
  strips->SetHeight(
    vtkMocapSegmentPlot::RecommendedHeight(static_cast<int>(selection.Features.size())));
  vtkNew<vtkMocapSegmentationFilter> segmentation;
  segmentation->SetInputConnection(features->GetOutputPort());
  vtkNew<vtkMocapTrajectoryView> trajectories;
  trajectories->SetInputConnection(segmentation->GetOutputPort());
  trajectories->SetJoints(this->Joints.c_str());
  trajectories->SetTitle((title + ": " + this->Joints + " by segment").c_str());
  trajectories->SetSize(this->Width, this->Width * 3 / 5);

  // The image axis 1 runs upwards: the 3D view goes first to end up below the strips.
  vtkNew<vtkImageAppend> both;
  both->SetAppendAxis(1);
  both->AddInputConnection(trajectories->GetOutputPort());
  both->AddInputConnection(strips->GetOutputPort());
  vtkAlgorithm* last = this->View == "strips" ? static_cast<vtkAlgorithm*>(strips)
    : this->View == "trajectories"            ? static_cast<vtkAlgorithm*>(trajectories)
                                              : static_cast<vtkAlgorithm*>(both);
  ImageOutput image(last, this->OutputPath);
  UpdatePipeline(last, { reader, features, strips, segmentation, trajectories }, err);
  image.Write();
  int extent[6];
  vtkImageData::SafeDownCast(last->GetOutputDataObject(0))->GetExtent(extent);
  ReportWritten(err, this->OutputPath,
    std::to_string(extent[1] - extent[0] + 1) + " x " + std::to_string(extent[3] - extent[2] + 1) +
      (ImageOutput::IsVector(this->OutputPath) ? " points, " : " pixels, ") +
      (this->View == "both" ? std::string("strips and trajectories") : this->View) + " of " +
      Counted(static_cast<long long>(selection.Features.size()), "feature"));
  return 0;
}

} // namespace apps
} // namespace mocap
