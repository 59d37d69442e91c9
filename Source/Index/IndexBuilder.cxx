// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexBuilder.h"

#include "Core/FileText.h"
#include "Core/Motion.h"
#include "Readers/MotionLoader.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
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
  std::atomic<std::size_t> next{ 0 };
  std::size_t done = 0;
  std::mutex mutex;
  std::condition_variable finished;
  const auto work = [&]
  {
    for (std::size_t i = next++; i < jobs.size(); i = next++)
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
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      finished.notify_one();
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threadCount = std::min<std::size_t>(
    options.Threads > 0 ? static_cast<std::size_t>(options.Threads) : hardware,
    std::max<std::size_t>(1, jobs.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < threadCount; ++t)
  {
    threads.emplace_back(work);
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    std::size_t reported = 0;
    while (reported < jobs.size())
    {
      finished.wait(lock, [&] { return done > reported; });
      reported = done;
      if (options.Progress)
      {
        lock.unlock();
        options.Progress(reported, jobs.size());
        lock.lock();
      }
    }
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }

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
