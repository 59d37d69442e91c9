// SPDX-License-Identifier: BSD-3-Clause
#include "Common/VtkPipeline.h"

#include "Common/Command.h"
#include "Common/ExampleCut.h"
#include "Common/MotionInput.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkMocapReader.h"
#include "vtkMocapTimeSteps.h"
#include "vtkNew.h"

#include <ostream>
#include <vector>

namespace mocap
{
namespace apps
{
namespace
{
struct Messages
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

// VTK messages read "ERROR: In file, line N\nvtkClass (0x...): text"; keep the text.
std::string MessageText(const char* message)
{
  std::string text = message ? message : "";
  const std::size_t at = text.find("): ");
  if (at != std::string::npos)
  {
    text = text.substr(at + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

void Collect(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* messages = static_cast<Messages*>(clientData);
  const std::string text = MessageText(static_cast<const char*>(callData));
  (event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings).push_back(text);
}
}

void UpdatePipeline(
  vtkAlgorithm* last, const std::vector<vtkAlgorithm*>& watched, std::ostream& err)
{
  Messages messages;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(Collect);
  callback->SetClientData(&messages);
  std::vector<std::pair<vtkObject*, unsigned long>> tags;
  for (vtkAlgorithm* algorithm : watched)
  {
    for (vtkObject* object :
      { static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive()) })
    {
      tags.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, callback));
      tags.emplace_back(object, object->AddObserver(vtkCommand::WarningEvent, callback));
    }
  }
  last->Update();
  for (const auto& [object, tag] : tags)
  {
    object->RemoveObserver(tag);
  }
  for (const std::string& warning : messages.Warnings)
  {
    err << "warning: " << warning << '\n';
  }
  if (!messages.Errors.empty())
  {
    throw CommandError(messages.Errors.front());
  }
}

void RequireDisplay()
{
  if (!vtkMocapOffscreenImage::HasDisplay())
  {
    throw CommandError(vtkMocapOffscreenImage::NoDisplay); // the environment, not the command line
  }
}

void ConfigureReader(
  vtkMocapReader* reader, const std::string& path, const MotionInput& input, vtkMocapIndex* index)
{
  const LoadOptions load = input.BaseLoadOptions();
  if (input.ReadsIndexedFilesAsIndexed())
  {
    reader->SetIndex(index);
  }
  reader->SetFileName(path.c_str());
  reader->SetSkeletonFileName(load.SkeletonPath.c_str());
  reader->SetFrameRate(load.FrameRate);
  reader->SetRoleMapFileName(load.RoleMapPath.c_str());
  reader->SetInputLimits(load.Limits);
}

std::string ConfigureClipReader(vtkMocapReader* reader, const std::string& clip, const char* option,
  const MotionInput& input, std::ostream& err)
{
  const ExampleCut cut = ExampleCut::Parse(clip, option, UsageExit);
  ConfigureReader(reader, cut.Path, input);
  double rate = 0;
  if (cut.InSeconds())
  {
    // The recording's rate first, for the seconds (the reader keeps what it read).
    UpdatePipeline(reader, { reader }, err);
    vtkIdType frames = 0;
    vtkMocapTimeSteps::FramesOf(reader->GetOutput(), frames, rate);
  }
  int first = 0, last = -1;
  cut.Frames(rate, first, last);
  reader->SetFirstFrame(first);
  reader->SetLastFrame(last);
  return cut.Path;
}

} // namespace apps
} // namespace mocap
