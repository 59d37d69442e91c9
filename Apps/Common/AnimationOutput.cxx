// SPDX-License-Identifier: BSD-3-Clause
#include "Common/AnimationOutput.h"

#include "Common/FrameFiles.h"

#include "Common/Command.h"
#include "Common/ImageOutput.h"
#include "Common/Json.h"
#include "Common/OutputSafety.h"
#include "Core/Diagnostics.h"

#include "vtkAlgorithm.h"
#include "vtkMocapTimeSteps.h"
#include "vtkOggTheoraWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mocap
{
namespace apps
{
namespace
{
bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() > suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Frame k's name in the frames folder: 0000.png.
std::string FrameName(long long k)
{
  char number[24];
  std::snprintf(number, sizeof(number), "%04lld.png", k);
  return number;
}
}

std::string AnimationOutput::FramesFolder(const std::string& path)
{
  return path.substr(0, path.size() - 4);
}

bool AnimationOutput::IsFrameFile(const std::string& name)
{
  return IsAnimationFrameFile(name);
}

NamedOutput AnimationOutput::Output(bool animate, const std::string& path)
{
  if (animate && EndsWith(path, ".png"))
  {
    return { "--animate -o", FramesFolder(path), true };
  }
  return { "-o", path };
}

void AnimationOutput::Check(const std::string& path, const std::string& option)
{
  if (!EndsWith(path, ".ogv") && !EndsWith(path, ".png"))
  {
    throw UsageError(option + ": expected an animation ending .ogv (Ogg Theora video) or .png " +
      "(a frame sequence NAME/0000.png, ...), found '" + path + "'");
  }
}

void AnimationOutput::CheckOutput(bool animate, const std::string& path)
{
  if (animate)
  {
    Check(path, "--animate -o");
  }
  else if (EndsWith(path, ".ogv"))
  {
    throw UsageError("-o " + path + ": expected --animate for a video");
  }
}

double AnimationOutput::FrameRate(vtkPolyData* sequence, int& step)
{
  vtkIdType frames = 0;
  double rate = 0;
  vtkMocapTimeSteps::FramesOf(sequence, frames, rate);
  step = std::max(1, static_cast<int>(std::lround(rate / 30.0)));
  return rate > 0 ? rate / step : 30.0;
}

AnimationOutput::AnimationOutput(const std::string& path, vtkAlgorithm* image, double fps)
  : Path(path)
  , Image(image)
  , Fps(fps)
{
  Check(path, "-o");
  if (EndsWith(path, ".ogv"))
  {
    this->Video = std::make_unique<ScratchOutput>(path);
    this->Writer->SetFileName(this->Video->Scratch().c_str());
    this->Writer->SetInputConnection(image->GetOutputPort());
    this->Writer->SetRate(std::max(1, static_cast<int>(std::lround(fps))));
    this->Writer->SetQuality(2); // the best Theora offers: thin bones stay sharp
    return;
  }
  this->Frames = std::make_unique<AtomicFolder>();
  Diagnostics diagnostics;
  if (!this->Frames->Open(FramesFolder(path), IsFrameFile, diagnostics, CommandInputs()))
  {
    ThrowIfErrors(diagnostics);
  }
}

AnimationOutput::~AnimationOutput() = default;

void AnimationOutput::WriteFrame()
{
  if (this->Video)
  {
    if (this->FrameCount == 0)
    {
      this->Writer->Start();
    }
    this->Writer->Write();
    if (this->Writer->GetError())
    {
      throw CommandError(this->Path + ": could not encode frame " +
        std::to_string(this->FrameCount) + " as Ogg Theora");
    }
  }
  else
  {
    Diagnostics diagnostics;
    const std::string name = FrameName(this->FrameCount);
    if (!this->Frames->Write(name, ImageOutput::EncodePng(this->Image, name), diagnostics))
    {
      ThrowIfErrors(diagnostics);
    }
  }
  ++this->FrameCount;
}

std::string AnimationOutput::Finish()
{
  if (this->Video && this->FrameCount > 0)
  {
    this->Writer->End();
    this->Video->Commit("video");
  }
  Diagnostics diagnostics;
  if (this->Frames && !this->Frames->Commit(diagnostics))
  {
    ThrowIfErrors(diagnostics);
  }
  return std::to_string(this->FrameCount) + " frames at " + FormatNumber("%.4g", this->Fps) +
    " fps, " + FormatNumber("%.2f", this->FrameCount / this->Fps) + " s" +
    (this->Video ? "" : " (" + FramesFolder(this->Path) + "/" + FrameName(0) + " ...)");
}

} // namespace apps
} // namespace mocap
