// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AnimationOutput.h
 * @brief A command's animation: an Ogg Theora video (`NAME.ogv`, vtkOggTheoraWriter) or a PNG
 * frame sequence (`NAME.png` gives NAME-0000.png, NAME-0001.png, ...), at the recording's pace.
 */
#ifndef mocap_apps_AnimationOutput_h
#define mocap_apps_AnimationOutput_h

#include "Common/ScratchOutput.h"

#include "vtkNew.h"

#include <memory>
#include <string>

class vtkAlgorithm;
class vtkOggTheoraWriter;
class vtkPolyData;

namespace mocap
{
namespace apps
{

class AnimationOutput
{
public:
  /// Throws UsageError unless `path` ends .ogv or .png (naming `option`).
  static void Check(const std::string& path, const std::string& option);
  /// What a command with --animate checks of -o: with it, Check; without it, no video.
  static void CheckOutput(bool animate, const std::string& path);
  /// The frames per second of an animation of a skeleton sequence: its rate over a whole step
  /// (every step-th frame), at most about 30; `step` is set to it (30 and 1 without a rate).
  static double FrameRate(vtkPolyData* sequence, int& step);

  /// Frames of `image`'s output, `fps` a second, to `path` (as Check takes it).
  AnimationOutput(const std::string& path, vtkAlgorithm* image, double fps);
  ~AnimationOutput();
  AnimationOutput(const AnimationOutput&) = delete;
  AnimationOutput& operator=(const AnimationOutput&) = delete;

  /// Writes the image's current output as the next frame (after the pipeline ran).
  void WriteFrame();
  /// Finishes the video and moves it into place; returns what was written ("120 frames at 30
  /// fps, 4.00 s"). Without it nothing of the video is kept.
  std::string Finish();

private:
  std::string Path;
  vtkAlgorithm* Image;
  double Fps;
  long long Frames = 0;
  std::unique_ptr<ScratchOutput> Video;
  vtkNew<vtkOggTheoraWriter> Writer;
};

} // namespace apps
} // namespace mocap

#endif
