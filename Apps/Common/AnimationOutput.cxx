// SPDX-License-Identifier: BSD-3-Clause
#include "Common/AnimationOutput.h"

#include "Common/Command.h"
#include "Common/ImageOutput.h"
#include "Common/Json.h"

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

// NAME.png's frame k: NAME-0000.png.
std::string FramePath(const std::string& path, long long k)
{
  char number[24];
  std::snprintf(number, sizeof(number), "-%04lld.png", k);
  return path.substr(0, path.size() - 4) + number;
}
}

void AnimationOutput::Check(const std::string& path, const std::string& option)
{
  if (!EndsWith(path, ".ogv") && !EndsWith(path, ".png"))
  {
    throw UsageError(option + ": expected an animation ending .ogv (Ogg Theora video) or .png " +
      "(a frame sequence NAME-0000.png, ...), found '" + path + "'");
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
  }
}

AnimationOutput::~AnimationOutput() = default;

void AnimationOutput::WriteFrame()
{
  if (this->Video)
  {
    if (this->Frames == 0)
    {
      this->Writer->Start();
    }
    this->Writer->Write();
    if (this->Writer->GetError())
    {
      throw CommandError(
        this->Path + ": could not encode frame " + std::to_string(this->Frames) + " as Ogg Theora");
    }
  }
  else
  {
    ImageOutput(this->Image, FramePath(this->Path, this->Frames)).Write();
  }
  ++this->Frames;
}

std::string AnimationOutput::Finish()
{
  if (this->Video && this->Frames > 0)
  {
    this->Writer->End();
    this->Video->Commit("video");
  }
  return std::to_string(this->Frames) + " frames at " + FormatNumber("%.4g", this->Fps) + " fps, " +
    FormatNumber("%.2f", this->Frames / this->Fps) + " s" +
    (this->Video ? "" : " (" + FramePath(this->Path, 0) + " ...)");
}

} // namespace apps
} // namespace mocap
