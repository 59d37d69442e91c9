// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexFormat.h"

#include "Index/IndexFile.h"

#include <algorithm>

namespace mocap
{
namespace format
{

bool FailAt(Diagnostics& diagnostics, std::string_view path, std::size_t at,
  std::string_view expected, std::string_view found)
{
  diagnostics.Error(path, 0,
    "byte " + std::to_string(at) + ": expected " + std::string(expected) + ", found " +
      std::string(found));
  return false;
}

DocumentsLayout LayOutDocuments(std::size_t offset, std::uint32_t documents, std::uint64_t pool)
{
  const auto column = [](std::size_t at) { return at + PaddingAfter(at); };
  DocumentsLayout layout;
  layout.FrameCounts = column(offset);
  layout.FrameRates = column(layout.FrameCounts + 4 * std::size_t(documents));
  layout.PathHashes = column(layout.FrameRates + 8 * std::size_t(documents));
  layout.Entries = column(layout.PathHashes + 8 * std::size_t(documents));
  layout.Pool = column(layout.Entries + DocumentEntryBytes * documents);
  layout.End = layout.Pool + static_cast<std::size_t>(pool);
  return layout;
}

GroupLayout LayOutGroup(
  std::size_t offset, std::uint32_t documents, std::uint32_t segments, int features)
{
  GroupLayout layout;
  layout.Starts = offset + PaddingAfter(offset);
  layout.Frames = layout.Starts + 4 * (std::size_t(documents) + 1);
  layout.Codes = layout.Frames + 4 * std::size_t(segments);
  layout.Documents = layout.Codes + 4 * std::size_t(segments);
  layout.ListOffsets = layout.Documents + 4 * std::size_t(segments);
  layout.ListEntries = layout.ListOffsets + 4 * ((std::size_t(1) << features) + 1);
  layout.End = layout.ListEntries + 4 * std::size_t(segments);
  return layout;
}

void PutHead(Writer& file, const MotionDatabase& database)
{
  file.Bytes.append(Magic, sizeof(Magic));
  file.Put(IndexFileVersion);
  file.Put(std::uint32_t(0));
  file.Put(std::uint64_t(0)); // the payload size, set when sealed
  file.Put(static_cast<std::uint8_t>(database.Variant));
  file.PutString(database.Fingerprint());
  file.Put(static_cast<std::uint32_t>(database.Groups.size()));
  for (const FeatureGroupIndex& group : database.Groups)
  {
    file.PutString(group.Name);
  }
}

std::uint32_t Assignments::Of(const IndexedDocument& document)
{
  if (!document.Roles)
  {
    return NoRoleAssignment;
  }
  const auto same = std::find_if(this->Known.begin(), this->Known.end(),
    [&](const std::shared_ptr<const RoleAssignment>& known) { return *known == *document.Roles; });
  if (same == this->Known.end())
  {
    this->Known.push_back(document.Roles);
    return static_cast<std::uint32_t>(this->Known.size() - 1);
  }
  return static_cast<std::uint32_t>(same - this->Known.begin());
}

void Assignments::Put(Writer& file) const
{
  file.Put(static_cast<std::uint32_t>(this->Known.size()));
  for (const std::shared_ptr<const RoleAssignment>& assignment : this->Known)
  {
    file.PutString(assignment->Convention);
    for (const std::string& joint : assignment->Joints)
    {
      file.PutString(joint);
    }
  }
}

void DocumentColumns::Put(const IndexedDocument& document, std::uint32_t assignment)
{
  this->FrameCounts.Put(static_cast<std::uint32_t>(document.FrameCount));
  this->FrameRates.Put(document.FrameRate);
  this->PathHashes.Put(IndexChecksum(document.Path));
  this->Entries.Put(this->PoolBytes);
  this->Entries.Put(static_cast<std::uint32_t>(document.Path.size()));
  this->Entries.Put(static_cast<std::uint32_t>(document.SkeletonPath.size()));
  this->Entries.Put(assignment);
  this->Entries.Put(std::uint32_t(0));
  this->Entries.Put(document.Stamp.Bytes);
  this->Entries.Put(document.Stamp.Modified);
  this->Entries.Put(document.Stamp.Hash);
  this->Pool.Bytes += document.Path;
  this->Pool.Bytes += document.SkeletonPath;
  this->PoolBytes += document.Path.size() + document.SkeletonPath.size();
}

void DocumentColumns::PutAll(Writer& file)
{
  for (const Writer* column : this->InOrder())
  {
    file.Pad();
    file.Bytes += column->Bytes;
  }
}

void DocumentColumns::Clear()
{
  for (Writer* column : this->InOrder())
  {
    column->Bytes.clear();
  }
}

std::size_t DocumentsBytes(std::size_t offset, std::uint32_t documents, std::uint64_t poolBytes)
{
  return LayOutDocuments(offset, documents, poolBytes).End - offset;
}

std::size_t GroupBytes(
  std::size_t offset, std::uint32_t documents, std::uint32_t segments, int features)
{
  return LayOutGroup(offset, documents, segments, features).End - offset;
}
} // namespace format
} // namespace mocap
