// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file InputLimits.h
 * @brief Bounds every reader enforces before it allocates, so a corrupt or hostile file gets an
 * error naming the limit instead of exhausting memory or the stack.
 *
 * The defaults sit far above any real recording (HDM05 and CMU skeletons have 31 joints and at
 * most a few tens of thousands of frames) yet keep one motion under about 3 GiB. The command line
 * sets them with --max-file-mib, --max-joints, --max-depth, --max-frames, --max-joint-frames.
 */
#ifndef mocap_InputLimits_h
#define mocap_InputLimits_h

#include <cstdint>
#include <string>

namespace mocap
{

struct InputLimits
{
  /// Bytes of one motion or skeleton file (read whole into memory).
  std::uint64_t MaximumFileBytes = std::uint64_t(2) << 30;
  /// Joints of a skeleton: BVH joints and End Sites, or ASF bones plus the root.
  int MaximumJoints = 10000;
  /// Nesting depth of a BVH hierarchy (its parser recurses once per level).
  int MaximumNestingDepth = 1000;
  /// Frames of one motion, as read or as a BVH `Frames:` header declares.
  std::int64_t MaximumFrames = 10000000;
  /// Frames times joints: the positions computed (24 bytes each) and the rest-pose channels an
  /// AMC may leave out of a frame.
  std::int64_t MaximumJointFrames = 100000000;

  /// "at most N <what> (<option>)", the start of a limit error, naming the option that raises it.
  static std::string Describe(std::int64_t limit, const std::string& what, const char* option);
  /// Empty when `frames` frames of a `joints`-joint skeleton fit the frame limits; otherwise the
  /// "expected" part of the error.
  std::string CheckFrames(std::int64_t frames, int joints) const;
};

} // namespace mocap

#endif
