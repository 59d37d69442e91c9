// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ExampleCut.h
 * @brief "FILE[:START-END]", the clip of a recording an example or a template's example is: each
 *   end a 0-based frame (120) or a time in seconds (1.5s), converted once the rate is known.
 */
#ifndef mocap_apps_ExampleCut_h
#define mocap_apps_ExampleCut_h

#include <string>

namespace mocap
{
namespace apps
{

struct ExampleCut
{
  /// One end of the cut: a frame, or seconds from the first frame (frame f is at f / rate s).
  struct End
  {
    double Value = 0;
    bool Seconds = false;
  };

  std::string Path;
  End Start;
  End Finish;           ///< inclusive
  bool ToTheEnd = true; ///< no END given: the last frame
  std::string Text;     ///< as given, for messages
  std::string Option;   ///< the option that gave it, for messages
  int ExitCode = 1;     ///< of a refused cut

  /// Parses `text` of `option`; a ':' followed by no range belongs to the path. Throws
  /// CommandError (exit `exitCode`) for a range that is not 0 <= START <= END, in frames or
  /// seconds.
  static ExampleCut Parse(const std::string& text, const std::string& option, int exitCode);

  /// The cut's frames, inclusive, for a recording at `frameRate` Hz: a time is its nearest
  /// frame; `last` is -1 for "to the end". Frames past the recording are left to the query to
  /// refuse, with the recording's length.
  void Frames(double frameRate, int& first, int& last) const;
  /// True when an end is given in seconds, so that the frame rate is needed.
  bool InSeconds() const
  {
    return this->Start.Seconds || (!this->ToTheEnd && this->Finish.Seconds);
  }
};

} // namespace apps
} // namespace mocap

#endif
