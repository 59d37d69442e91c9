// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RecordingStamp.h
 * @brief What an index remembers of the files a document was read from (the recording and, for
 *   an AMC, its ASF), to tell when they changed: sizes, modification time, content hash.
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
  std::uint64_t Bytes = 0;   ///< the recording's size plus its skeleton's
  std::int64_t Modified = 0; ///< the later modification time of the two, ns since the epoch
  std::uint64_t Hash = 0;    ///< FNV-1a of the recording's bytes, then the skeleton's

  bool operator==(const RecordingStamp& other) const
  {
    return this->Bytes == other.Bytes && this->Modified == other.Modified &&
      this->Hash == other.Hash;
  }
};

/// Sizes and modification time of `path` and `skeletonPath` (empty: none), Hash left 0: two
/// stats, for telling cheaply that nothing changed. False when a file is missing.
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
