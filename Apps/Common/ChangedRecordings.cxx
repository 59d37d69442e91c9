// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ChangedRecordings.h"

#include "Common/Json.h"
#include "Index/MotionDatabase.h"

#include <ostream>
#include <set>

namespace mocap
{
namespace apps
{

std::size_t WarnOfChangedRecordings(const MotionDatabase& database,
  const std::vector<std::size_t>& documents, const std::string& indexPath, std::ostream& err)
{
  std::size_t changed = 0;
  for (std::size_t d : std::set<std::size_t>(documents.begin(), documents.end()))
  {
    const IndexedDocument& document = database.Documents.at(d);
    if (document.Stamp == RecordingStamp())
    {
      continue; // added from memory (MotionDatabase::Add), never stamped: nothing to compare
    }
    const std::string change = DescribeChange(document.Path, document.SkeletonPath, document.Stamp);
    if (!change.empty())
    {
      err << "warning: " << document.Path << ": changed since it was indexed (" << change
          << "); its hits may not match it (mocap index --update " << ShellWord(indexPath) << ")\n";
      ++changed;
    }
  }
  return changed;
}

} // namespace apps
} // namespace mocap
