// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/ViewCommand.h"

#include "Common/ImageOutput.h"
#include "Common/QueryPipeline.h"
#include "Common/VtkPipeline.h"

#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapHitSequences.h"
#include "vtkMocapIndex.h"
#include "vtkMocapMotionViewer.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkMocapReader.h"
#include "vtkMocapTimeSteps.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"

#include <filesystem>
#include <ostream>
#include <sstream>
#include <vector>

namespace mocap
{
namespace apps
{
namespace
{
// `sequence` with the features `names` (comma-separated; empty: the whole set A) per frame.
vtkSmartPointer<vtkPolyData> Featured(
  vtkPolyData* sequence, const std::string& names, std::ostream& err)
{
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputData(sequence);
  features->SetFeatureNames(names.c_str());
  UpdatePipeline(features, { features }, err);
  auto featured = vtkSmartPointer<vtkPolyData>::New();
  featured->ShallowCopy(features->GetOutput());
  return featured;
}

// The query's matched features as the feature filter takes them ("a;b" to "a,b").
std::string MatchedFeatures(vtkTable* hits)
{
  auto* matched =
    vtkStringArray::SafeDownCast(hits->GetFieldData()->GetAbstractArray("MatchedFeatures"));
  std::string names = matched && matched->GetNumberOfValues() > 0 ? matched->GetValue(0) : "";
  for (char& c : names)
  {
    c = c == ';' ? ',' : c;
  }
  return names;
}

// The key presses of --keys, in order: key names as X calls them, "tick" for a timer tick.
std::vector<std::string> KeyList(const std::string& text)
{
  std::vector<std::string> keys;
  std::stringstream stream(text);
  std::string key;
  while (std::getline(stream, key, ','))
  {
    if (!key.empty())
    {
      keys.push_back(key);
    }
  }
  return keys;
}
}

std::string ViewCommand::Summary() const
{
  return "play a recording, or a query's example and hits, in an interactive window";
}

std::string ViewCommand::Usage() const
{
  return "mocap view FILE [--features a,b,...]\n"
         "mocap view DB.mocapidx --example FILE[:START-END] [query options] [--top N]\n\n"
         "Opens a window that plays the skeleton on a ground grid, coloured by its feature\n"
         "segment, with the features on at the current frame and a time slider. Keys: space\n"
         "play/pause, Left/Right a frame, Home/End, n/p the next/previous hit, q quit; the\n"
         "mouse turns, pans and zooms. Needs an X display.\n\n"
         "--keys presses keys first (and 'tick' advances playback by one timer tick);\n"
         "--screenshot then writes the window as PNG and exits instead of waiting for input.\n\n"
         "Example: mocap view ../shared/data/cmu-amc/amc/07_01-walk.amc --features "
         "A.footRightBack,A.footLeftBack";
}

void ViewCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("file", po::value(&this->Path),
    "the motion file, or with --example the index whose hits to show")("keys",
    po::value(&this->Keys),
    "comma-separated keys to press once the window is up (space, Right, Left, Home, End, n, "
    "p; tick: one timer tick of playback) [Default: none]")("screenshot",
    po::value(&this->ScreenshotPath),
    "after --keys, write the window as PNG and exit, offscreen (temporary name, then "
    "renamed) [Default: interactive]")(
    "width", po::value(&this->Width)->default_value(960), "window width in pixels")(
    "height", po::value(&this->Height)->default_value(600), "window height in pixels");
  this->Query.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("file", 1);
}

void ViewCommand::Validate(const po::variables_map& variables)
{
  if (!variables.count("file"))
  {
    throw UsageError("expected a motion FILE, or an index with --example FILE[:START-END]");
  }
  RequireRange("--width", this->Width, 320, 8192);
  RequireRange("--height", this->Height, 240, 8192);
  if (!this->ScreenshotPath.empty() && ImageOutput::IsVector(this->ScreenshotPath))
  {
    throw UsageError("--screenshot: expected a .png file, found '" + this->ScreenshotPath + "'");
  }
  if (this->Query.Example.empty())
  {
    ExampleCut::Parse(this->Path, "FILE", UsageExit); // a clip FILE:START-END must be well formed
  }
  else
  {
    this->Query.Validate();
  }
  this->Input.Validate();
}

int ViewCommand::Execute(std::ostream& out, std::ostream& err)
{
  RequireDisplay();
  vtkNew<vtkMocapMotionViewer> viewer;
  viewer->SetSize(this->Width, this->Height);
  int startFrame = 0;
  if (this->Query.Example.empty())
  {
    vtkNew<vtkMocapReader> reader;
    ConfigureClipReader(reader, this->Path, "FILE", this->Input, err);
    UpdatePipeline(reader, { reader }, err);
    viewer->AddSequence(Featured(reader->GetOutput(), this->Query.Options.Features, err),
      std::filesystem::path(this->Path).filename().string().c_str());
  }
  else
  {
    Diagnostics diagnostics;
    vtkNew<vtkMocapIndex> index;
    if (!index->Load(this->Path.c_str(), diagnostics))
    {
      throw CommandError(diagnostics.FirstError());
    }
    QueryPipeline pipeline(this->Query, this->Input, index);
    vtkNew<vtkMocapHitSequences> hits;
    hits->SetInputData(pipeline.Hits);
    hits->SetIndex(index);
    std::vector<vtkAlgorithm*> watched = pipeline.Watched();
    watched.push_back(hits);
    hits->SetMaximumHits(static_cast<int>(pipeline.Run(*index->GetDatabase(), this->Path, err)));
    UpdatePipeline(hits, watched, err);
    UpdatePipeline(pipeline.Reader, watched, err);
    const std::string features = MatchedFeatures(pipeline.Hits);
    const std::string example = std::filesystem::path(pipeline.Found.Path).filename().string();
    vtkSmartPointer<vtkPolyData> featured = Featured(pipeline.Reader->GetOutput(), features, err);
    viewer->AddSequence(featured,
      ("example " + example + "  frames " + std::to_string(pipeline.Found.First) + "-" +
        std::to_string(pipeline.Found.Last) + "  matching " +
        (features.empty() ? std::string("every feature") : features))
        .c_str());
    startFrame = pipeline.Found.First;
    vtkMultiBlockDataSet* blocks = hits->GetOutput();
    for (unsigned b = 0; b < blocks->GetNumberOfBlocks(); ++b)
    {
      auto* block = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
      const char* name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
      if (block)
      {
        viewer->AddSequence(Featured(block, features, err), name ? name : "");
      }
    }
    err << "showing the example and " << Counted(viewer->GetNumberOfSequences() - 1, "hit") << '\n';
  }

  const bool screenshot = !this->ScreenshotPath.empty();
  if (!viewer->Initialize(screenshot))
  {
    throw CommandError(vtkMocapOffscreenImage::NoDisplay);
  }
  viewer->SetCurrentFrame(startFrame);
  vtkRenderWindowInteractor* interactor = viewer->GetInteractor();
  for (const std::string& key : KeyList(this->Keys))
  {
    if (key == "tick")
    {
      interactor->InvokeEvent(vtkCommand::TimerEvent);
      continue;
    }
    interactor->SetKeySym(key.c_str());
    interactor->SetKeyCode(key.size() == 1 ? key[0] : 0);
    interactor->InvokeEvent(vtkCommand::KeyPressEvent);
  }
  if (!screenshot)
  {
    viewer->Start();
    return 0;
  }
  viewer->Render();
  ImageOutput image(viewer->GetImage(), this->ScreenshotPath);
  image.Write();
  out << viewer->StatusText() << "\nfeatures on: ";
  const std::string on = viewer->FeaturesOnText();
  for (char c : on)
  {
    out << (c == '\n' ? ',' : c);
  }
  out << '\n';
  ReportWritten(err, this->ScreenshotPath,
    std::to_string(this->Width) + " x " + std::to_string(this->Height) + " pixels");
  return 0;
}

} // namespace apps
} // namespace mocap
