// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexBuilder.h"

#include "Core/FileText.h"
#include "Core/Motion.h"
#include "Core/Parallel.h"
#include "Readers/MotionLoader.h"

#include <algorithm>
#include <unordered_set>

namespace mocap
{
namespace
{
struct Job
{
  LoadOptions Load;
  IndexedDocument Document;
  std::vector<std::vector<Segment>> PerGroup;
  FeatureTrace Trace;
  Diagnostics Result;
  bool Ok = false;
};

// The roles any group of the database reads.
std::vector<Role> RolesOfGroups(const MotionDatabase& database)
{
  std::vector<Role> roles;
  for (const FeatureGroupIndex& group : database.Groups)
  {
    for (Role role : group.Selection.RolesUsed())
    {
      if (std::find(roles.begin(), roles.end(), role) == roles.end())
      {
        roles.push_back(role);
      }
    }
  }
  return roles;
}
}

bool AddMotionFiles(MotionDatabase& database, const IndexBuildOptions& options,
  IndexBuildReport& report, Diagnostics& diagnostics)
{
  const std::vector<MotionFileEntry> files = CollectMotionFiles(options.Paths, diagnostics);
  if (diagnostics.HasErrors())
  {
    return false;
  }
  // Documents are keyed by canonical path, so no spelling of a file (`db`, `./db`, a link)
  // indexes it twice, and the index works from any directory.
  std::unordered_set<std::string> indexed;
  for (const IndexedDocument& document : database.Documents)
  {
    indexed.insert(document.Path);
    indexed.insert(CanonicalPath(document.Path));
  }
  std::vector<Job> jobs;
  for (const MotionFileEntry& file : files)
  {
    const std::string canonical = CanonicalPath(file.Path);
    if (!indexed.insert(canonical).second)
    {
      ++report.AlreadyIndexed;
      continue;
    }
    Job job;
    job.Load = options.Load;
    job.Load.Path = file.Path;
    jobs.push_back(std::move(job));
  }

  const std::vector<Role> rolesUsed = RolesOfGroups(database);
  // Each job owns its results; they are merged below in file order, whatever order the
  // threads finished in, so the index equals a serial build's.
  const auto read = [&](std::size_t i)
  {
    Job& job = jobs[i];
    Motion motion;
    job.Ok = ResolveSkeletonPath(job.Load, job.Result) &&
      LoadMotion(job.Load, motion, job.Result) &&
      RequireRoles(motion.Skel, rolesUsed, job.Load.Path, job.Result) &&
      database.Segment(motion, job.PerGroup, job.Result, &job.Trace);
    const bool isAmc = LowerExtension(job.Load.Path) == ".amc";
    job.Document = { CanonicalPath(job.Load.Path),
      isAmc ? CanonicalPath(job.Load.SkeletonPath) : std::string(), motion.FrameCount,
      motion.FrameRate, std::make_shared<const RoleAssignment>(DescribeRoles(motion.Skel)) };
  };
  ParallelFor(jobs.size(), options.Threads, read, options.Progress);

  for (const Job& job : jobs)
  {
    for (const Diagnostic& entry : job.Result.Entries())
    {
      if (!job.Ok && options.Strict && entry.Level == Severity::Error)
      {
        diagnostics.Error(entry.Path, entry.Line, entry.Message);
        return false;
      }
    }
  }
  for (Job& job : jobs)
  {
    if (!job.Ok)
    {
      report.Skipped.push_back({ job.Load.Path, job.Result.FirstError() });
      continue;
    }
    for (const Diagnostic& entry : job.Result.Entries())
    {
      diagnostics.Warning(entry.Path, entry.Line, entry.Message);
    }
    database.Append(std::move(job.Document), job.PerGroup, std::move(job.Trace));
    ++report.Added;
  }
  for (FeatureGroupIndex& group : database.Groups)
  {
    group.Index.Compact();
  }
  return true;
}

} // namespace mocap
