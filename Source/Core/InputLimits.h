// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file InputLimits.h
 * @brief Bounds every reader enforces before it allocates, so a corrupt or hostile file gets an
 * error naming the limit instead of exhausting memory, time or the stack.
 *
 * The defaults sit far above any real recording (HDM05 and CMU skeletons have 31 joints and at
 * most a few tens of thousands of frames) yet keep one motion under about 3 GiB, and its memory
 * within a small multiple of its file's size. The command line sets them with --max-file-mib,
 * --max-joints, --max-depth, --max-frames, --max-joint-frames, --max-expansion, --max-rate and
 * --max-scene-seconds.
 */
#ifndef mocap_InputLimits_h
#define mocap_InputLimits_h

#include "Core/ParameterRange.h"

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
  /// Nesting depth of a BVH hierarchy (parsed without recursion, so any depth is safe).
  int MaximumNestingDepth = 1000;
  /// Frames of one motion, as read or as a BVH `Frames:` header declares.
  std::int64_t MaximumFrames = 10000000;
  /// Frames times joints: the positions computed (24 bytes each) and the rest-pose channels an
  /// AMC may leave out of a frame.
  std::int64_t MaximumJointFrames = 100000000;
  /// Bytes of motion (positions and channel values) per byte of file, beyond a first
  /// ExpansionAllowance: an AMC of bare frame numbers or a BVH of channel-less joints would
  /// otherwise turn a few megabytes of text into gigabytes.
  int MaximumExpansion = 32;
  /// Motion bytes every file may use whatever its size (MaximumExpansion applies past them).
  std::int64_t ExpansionAllowance = std::int64_t(64) << 20;
  /// Highest frame rate in Hz, of the file or of an override. Per-frame work (velocity windows,
  /// DTW steps) scales with the rate, so 1e300 Hz would never finish.
  double MaximumFrameRate = 10000.0;
  /// Seconds a scene's reader process (IsolatedRead.h) may take before it is killed: assimp can
  /// block or loop on a hostile file.
  double MaximumSceneSeconds = 600.0;

  /// How messages name a limit: by its key ("max-frames", the default) after `KeyPrefix` (the
  /// command line gives "--"), or by its property ("MaximumFrames", vtkMocapReader's).
  ParameterSpelling Naming = ParameterSpelling::Key;
  std::string KeyPrefix;

  /// Lowest frame rate in Hz any recording may have; not adjustable.
  static constexpr double MinimumFrameRate = 1.0;
  /// Memory of one frame: its positions and channel values.
  static std::int64_t FrameBytes(int joints, int channels)
  {
    return 24ll * joints + 8ll * channels;
  }

  /// The limit of `range` as messages name it (Naming).
  std::string NameOf(const ParameterRange& range) const;
  /// "at most N <what> (raise with <name>)", the start of a limit error, naming what raises it.
  static std::string Describe(std::int64_t limit, const std::string& what, const std::string& name);
  /// The same, the limit of `range` named as Naming says.
  std::string Describe(
    std::int64_t limit, const std::string& what, const ParameterRange& range) const
  {
    return Describe(limit, what, this->NameOf(range));
  }
  /// Empty when `frames` frames of a `joints`-joint skeleton fit the frame limits; otherwise the
  /// "expected" part of the error. With `fileBytes`, the frames' memory (`frameBytes` each) must
  /// also fit MaximumExpansion.
  std::string CheckFrames(std::int64_t frames, int joints, std::int64_t frameBytes = 0,
    std::uint64_t fileBytes = 0) const;
  /// Memory a library may take to read `fileBytes` of scene (assimp's structures and the motion
  /// made of them): four times what the motion itself may take, 4 x (ExpansionAllowance +
  /// MaximumExpansion x fileBytes), so --max-expansion raises both.
  std::uint64_t ReaderMemoryBytes(std::uint64_t fileBytes) const
  {
    return 4 *
      (static_cast<std::uint64_t>(this->ExpansionAllowance) +
        static_cast<std::uint64_t>(this->MaximumExpansion) * fileBytes);
  }
  /// Empty when `rate` lies from MinimumFrameRate to MaximumFrameRate; otherwise the "expected"
  /// part of the error, about `what` ("a frame time", "a frame rate").
  std::string CheckFrameRate(double rate, const std::string& what) const;
};

/// The limits' ranges, by key (`max-file-mib`, ...: the command line's options) and as
/// vtkMocapReader's properties take them (the
/// file size in MiB), and of the scene's character (`--skeleton-index`, `SkeletonIndex`).
namespace InputRanges
{
inline constexpr ParameterRange FileMiB{ "max-file-mib", "MaximumFileMiB", 1, 1 << 20 };
inline constexpr ParameterRange Joints{ "max-joints", "MaximumJoints", 1, 1000000 };
inline constexpr ParameterRange Depth{ "max-depth", "MaximumNestingDepth", 1, 1000000 };
inline constexpr ParameterRange Frames{ "max-frames", "MaximumFrames", 1, 2147483647 };
inline constexpr ParameterRange JointFrames{ "max-joint-frames", "MaximumJointFrames", 1, 1e12 };
inline constexpr ParameterRange Expansion{ "max-expansion", "MaximumExpansion", 1, 100000 };
inline constexpr ParameterRange FrameRate{ "max-rate", "MaximumFrameRate",
  InputLimits::MinimumFrameRate, 1e6 };
inline constexpr ParameterRange SceneSeconds{ "max-scene-seconds", "MaximumSceneSeconds", 0.01,
  86400 };
inline constexpr ParameterRange SkeletonIndex{ "skeleton-index", "SkeletonIndex", 0, 10000 };
}

} // namespace mocap

#endif
