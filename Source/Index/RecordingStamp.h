// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RecordingStamp.h
 * @brief What an index remembers of the files a document was read from (the recording, for an
 *   AMC its ASF, for a .gltf the buffers and images it names: SceneFiles.h), to tell when they
 *   changed: sizes, modification time, content hash. The sums cover every file, so the index
 *   format holds the same three numbers however many files there are.
 */
#ifndef mocap_RecordingStamp_h
#define mocap_RecordingStamp_h

#include <cstdint>
#include <string>

namespace mocap
{
class Diagnostics;

/// A stamp of zeros is unknown: a document added from a motion in memory (MotionDatabase::Add),
/// which an update reads again and no warning compares.
struct RecordingStamp
{
  std::uint64_t Bytes = 0;   ///< the recording's size plus its skeleton's and dependencies'
  std::int64_t Modified = 0; ///< the latest modification time of them, ns since the epoch
  std::uint64_t Hash = 0;    ///< the index checksum of the recording's bytes, then the others'

  bool operator==(const RecordingStamp& other) const
  {
    return this->Bytes == other.Bytes && this->Modified == other.Modified &&
      this->Hash == other.Hash;
  }
};

/// Sizes and modification time of `path`, `skeletonPath` (empty: none) and the files the
/// recording names (SceneDependencies), Hash left 0: stats, for telling cheaply that nothing
/// changed. False when the recording or skeleton is missing.
bool StatRecording(const std::string& path, const std::string& skeletonPath, RecordingStamp& stamp);

/// The whole stamp, the hash over every byte. False, with an error naming the file, when one
/// cannot be read.
bool StampRecording(const std::string& path, const std::string& skeletonPath, RecordingStamp& stamp,
  Diagnostics& diagnostics);

/// How the files differ from `indexed` by size and time ("" when they do not): "it is gone",
/// "its size changed from 1200 to 1300 bytes", "it was modified after it was indexed".
std::string DescribeChange(
  const std::string& path, const std::string& skeletonPath, const RecordingStamp& indexed);

} // namespace mocap

#endif
