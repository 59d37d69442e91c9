// SPDX-License-Identifier: BSD-3-Clause
#include "Index/RecordingStamp.h"

#include "Core/Diagnostics.h"
#include "Core/FileText.h"
#include "Index/IndexFile.h"
#include "Readers/SceneFiles.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

namespace mocap
{
namespace
{
bool AddStat(const std::string& path, RecordingStamp& stamp)
{
  const FileStamp file = StampOf(path);
  if (!file.Exists)
  {
    return false;
  }
  stamp.Bytes += static_cast<std::uint64_t>(file.Size);
  stamp.Modified = std::max(stamp.Modified, file.ModifiedNanoseconds);
  return true;
}

bool AddHash(const std::string& path, RecordingStamp& stamp, Diagnostics& diagnostics)
{
  // A FIFO or device is refused by name, never opened (an open would wait for a writer).
  if (!CheckReadableFile(path, diagnostics))
  {
    return false;
  }
  std::ifstream file(path, std::ios::binary);
  std::vector<char> chunk(1 << 20);
  while (file)
  {
    file.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    stamp.Hash = IndexChecksum(
      std::string_view(chunk.data(), static_cast<std::size_t>(file.gcount())), stamp.Hash);
  }
  if (!file.eof())
  {
    diagnostics.Error(path, 0, std::string("cannot read: ") + std::strerror(errno));
    return false;
  }
  return true;
}
}

bool StatRecording(const std::string& path, const std::string& skeletonPath, RecordingStamp& stamp)
{
  stamp = RecordingStamp();
  if (!AddStat(path, stamp) || (!skeletonPath.empty() && !AddStat(skeletonPath, stamp)))
  {
    return false;
  }
  for (const std::string& file : SceneDependencies(path))
  {
    AddStat(file, stamp); // one gone since it was listed counts as a change, not as gone
  }
  return true;
}

bool StampRecording(const std::string& path, const std::string& skeletonPath, RecordingStamp& stamp,
  Diagnostics& diagnostics)
{
  std::vector<std::string> files = { path };
  if (!skeletonPath.empty())
  {
    files.push_back(skeletonPath);
  }
  const std::vector<std::string> dependencies = SceneDependencies(path);
  files.insert(files.end(), dependencies.begin(), dependencies.end());
  stamp = RecordingStamp();
  stamp.Hash = IndexChecksumStart;
  for (const std::string& file : files)
  {
    if (!AddStat(file, stamp))
    {
      diagnostics.Error(file, 0, "cannot open: no such file");
      return false;
    }
    if (!AddHash(file, stamp, diagnostics))
    {
      return false;
    }
  }
  return true;
}

std::string DescribeChange(
  const std::string& path, const std::string& skeletonPath, const RecordingStamp& indexed)
{
  RecordingStamp now;
  if (!StatRecording(path, skeletonPath, now))
  {
    return "it is gone";
  }
  if (now.Bytes != indexed.Bytes)
  {
    return "its size changed from " + std::to_string(indexed.Bytes) + " to " +
      std::to_string(now.Bytes) + " bytes";
  }
  if (now.Modified != indexed.Modified)
  {
    return "it was modified after it was indexed";
  }
  return "";
}

} // namespace mocap
