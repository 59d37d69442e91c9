// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AnimationOutput.h
 * @brief A command's animation: an Ogg Theora video (`NAME.ogv`, vtkOggTheoraWriter) or a PNG
 * frame sequence (`NAME.png` gives the folder NAME holding 0000.png, 0001.png, ...), at the
 * recording's pace. The frames are written into a temporary folder and renamed into place whole
 * (AtomicFolder), so an earlier run's folder is replaced with all its frames and nothing outside
 * the folder is touched.
 */
#ifndef mocap_apps_AnimationOutput_h
#define mocap_apps_AnimationOutput_h

#include "Common/Command.h"
#include "Common/ScratchOutput.h"
#include "Core/AtomicOutput.h"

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
  /// What a command with --animate writes for -o `path`: the file (a video or a still image),
  /// or for an animation's PNG frames their folder.
  static NamedOutput Output(bool animate, const std::string& path);
  /// The folder of NAME.png's frames: NAME.
  static std::string FramesFolder(const std::string& path);
  /// True for the names of frames (four or more digits, then .png): what a frames folder holds.
  static bool IsFrameFile(const std::string& name);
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
  /// Finishes the video or the frames and moves them into place; returns what was written ("120
  /// frames at 30 fps, 4.00 s"). Without it nothing of the animation is kept.
  std::string Finish();

private:
  std::string Path;
  vtkAlgorithm* Image;
  double Fps;
  long long FrameCount = 0;
  std::unique_ptr<ScratchOutput> Video;
  std::unique_ptr<AtomicFolder> Frames;
  vtkNew<vtkOggTheoraWriter> Writer;
};

} // namespace apps
} // namespace mocap

#endif
