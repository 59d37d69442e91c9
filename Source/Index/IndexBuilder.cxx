// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexBuilder.h"

#include "Core/FileText.h"
#include "Core/Motion.h"
#include "Core/Parallel.h"
#include "Index/IndexWriter.h"
#include "Readers/MotionLoader.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <unordered_map>
#include <unordered_set>

namespace mocap
{
namespace
{
namespace fs = std::filesystem;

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

// Reads, segments and stamps a job's recording.
void ReadJob(const MotionDatabase& database, const std::vector<Role>& rolesUsed, Job& job)
{
  Motion motion;
  job.Ok = ResolveSkeletonPath(job.Load, job.Result) && LoadMotion(job.Load, motion, job.Result) &&
    RequireRoles(motion.Skel, rolesUsed, job.Load.Path, job.Result) &&
    database.Segment(motion, job.PerGroup, job.Result, &job.Trace);
  const bool isAmc = LowerExtension(job.Load.Path) == ".amc";
  job.Document = { CanonicalPath(job.Load.Path),
    isAmc ? CanonicalPath(job.Load.SkeletonPath) : std::string(), motion.FrameCount,
    motion.FrameRate, std::make_shared<const RoleAssignment>(DescribeRoles(motion.Skel)) };
}

// Stamps a job's files, reads them, and checks the stamp still holds: a file rewritten while it
// was read would otherwise keep its old segments under the new stamp for ever.
void ReadStampedJob(const MotionDatabase& database, const std::vector<Role>& rolesUsed, Job& job)
{
  Diagnostics finding; // the ASF found beside an AMC, stamped with it (ReadJob reports failures)
  ResolveSkeletonPath(job.Load, finding);
  // The names ReadJob gives the document.
  const std::string path = CanonicalPath(job.Load.Path);
  const std::string skeleton =
    LowerExtension(job.Load.Path) == ".amc" && !job.Load.SkeletonPath.empty()
    ? CanonicalPath(job.Load.SkeletonPath)
    : std::string();
  for (int attempt = 0;; ++attempt)
  {
    Job fresh = job;
    Diagnostics stamping;
    RecordingStamp before, after;
    const bool stamped = StampRecording(path, skeleton, before, stamping);
    ReadJob(database, rolesUsed, fresh);
    const bool same = stamped && StatRecording(path, skeleton, after) &&
      after.Bytes == before.Bytes && after.Modified == before.Modified;
    if (!fresh.Ok || same || attempt == 2)
    {
      job = std::move(fresh);
      job.Document.Stamp = before;
      if (job.Ok && !same)
      {
        job.Ok = false;
        job.Result.Append(stamping);
        job.Result.Error(job.Load.Path, 0,
          "expected a file that stays as it is while it is read, found it changed three times");
      }
      return;
    }
  }
}

// Reads each job's recording on options.Threads threads. Each job owns its results; callers
// merge them in their own order, whatever order the threads finished in, so an index equals a
// serial build's.
void ReadJobs(
  const MotionDatabase& database, std::vector<Job>& jobs, const IndexBuildOptions& options)
{
  const std::vector<Role> rolesUsed = RolesOfGroups(database);
  ParallelFor(
    jobs.size(), options.Threads,
    [&](std::size_t i) { ReadStampedJob(database, rolesUsed, jobs[i]); }, options.Progress);
}

// With options.Strict, the first error of a job that failed, as the call's error.
bool PassStrict(const Job& job, const IndexBuildOptions& options, Diagnostics& diagnostics)
{
  for (const Diagnostic& entry : job.Result.Entries())
  {
    if (!job.Ok && options.Strict && entry.Level == Severity::Error)
    {
      diagnostics.Error(entry.Path, entry.Line, entry.Message);
      return false;
    }
  }
  return true;
}

// As above, for the first job in order that fails.
bool PassStrict(
  const std::vector<Job>& jobs, const IndexBuildOptions& options, Diagnostics& diagnostics)
{
  return std::all_of(jobs.begin(), jobs.end(),
    [&](const Job& job) { return PassStrict(job, options, diagnostics); });
}

// Lists a failed job as skipped; passes a read one's warnings on and hands it to
// append(job), whose answer it returns.
template <typename Append>
bool TakeJob(
  Job& job, std::vector<SkippedFile>& skipped, Diagnostics& diagnostics, const Append& append)
{
  if (!job.Ok)
  {
    skipped.push_back({ job.Load.Path, job.Result.FirstError() });
    return false;
  }
  for (const Diagnostic& entry : job.Result.Entries())
  {
    diagnostics.Warning(entry.Path, entry.Line, entry.Message);
  }
  return append(job);
}

// Appends a job's document, or lists it as skipped.
bool AppendJob(
  MotionDatabase& database, Job& job, std::vector<SkippedFile>& skipped, Diagnostics& diagnostics)
{
  return TakeJob(job, skipped, diagnostics,
    [&](Job& read)
    {
      database.Append(std::move(read.Document), read.PerGroup, std::move(read.Trace));
      return true;
    });
}

void Compact(MotionDatabase& database)
{
  for (FeatureGroupIndex& group : database.Groups)
  {
    group.Index.Compact();
  }
}

Job JobFor(const IndexBuildOptions& options, const std::string& path)
{
  Job job;
  job.Load = options.Load;
  job.Load.Path = path;
  return job;
}

// The motion files under the paths that `database` does not hold yet.
bool NewFiles(const MotionDatabase& database, const IndexBuildOptions& options,
  std::vector<std::string>& paths, IndexBuildReport& report, Diagnostics& diagnostics)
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
  for (const MotionFileEntry& file : files)
  {
    if (!indexed.insert(CanonicalPath(file.Path)).second)
    {
      ++report.AlreadyIndexed;
      continue;
    }
    paths.push_back(file.Path);
  }
  return true;
}

// Stops a streamed build: a job failed under options.Strict, or the writer failed.
struct BuildStopped
{
};
}

bool AddMotionFiles(MotionDatabase& database, const IndexBuildOptions& options,
  IndexBuildReport& report, Diagnostics& diagnostics)
{
  std::vector<std::string> paths;
  if (!NewFiles(database, options, paths, report, diagnostics))
  {
    return false;
  }
  std::vector<Job> jobs;
  for (const std::string& path : paths)
  {
    jobs.push_back(JobFor(options, path));
  }
  ReadJobs(database, jobs, options);
  if (!PassStrict(jobs, options, diagnostics))
  {
    return false;
  }
  for (Job& job : jobs)
  {
    report.Added += AppendJob(database, job, report.Skipped, diagnostics);
  }
  Compact(database);
  return true;
}

bool BuildIndexFile(IndexWriter& writer, const MotionDatabase& configuration,
  const IndexBuildOptions& options, IndexBuildReport& report, Diagnostics& diagnostics)
{
  std::vector<std::string> paths;
  if (!NewFiles(configuration, options, paths, report, diagnostics))
  {
    return false;
  }
  // Only the jobs in flight exist: made when read, dropped when written.
  std::vector<std::unique_ptr<Job>> jobs(paths.size());
  const std::vector<Role> rolesUsed = RolesOfGroups(configuration);
  try
  {
    ParallelForInOrder(
      jobs.size(), options.Threads,
      [&](std::size_t i)
      {
        jobs[i] = std::make_unique<Job>(JobFor(options, paths[i]));
        ReadStampedJob(configuration, rolesUsed, *jobs[i]);
      },
      [&](std::size_t i)
      {
        const std::unique_ptr<Job> job = std::move(jobs[i]);
        if (!PassStrict(*job, options, diagnostics))
        {
          throw BuildStopped();
        }
        const auto write = [&](Job& read)
        {
          if (!writer.Append(read.Document, read.PerGroup, read.Trace, diagnostics))
          {
            throw BuildStopped();
          }
          return true;
        };
        report.Added += TakeJob(*job, report.Skipped, diagnostics, write);
      },
      options.Progress);
  }
  catch (const BuildStopped&)
  {
    return false;
  }
  return true;
}

bool UpdateMotionFiles(const MotionDatabase& indexed, const IndexBuildOptions& options,
  MotionDatabase& updated, IndexUpdateReport& report, Diagnostics& diagnostics)
{
  std::vector<std::string> groups;
  for (const FeatureGroupIndex& group : indexed.Groups)
  {
    groups.push_back(group.Name);
  }
  updated = MotionDatabase();
  if (!updated.Configure(groups, 'A', indexed.Variant, diagnostics) ||
    updated.Fingerprint() != indexed.Fingerprint())
  {
    diagnostics.Error("", 0, "expected the index's groups to be configured again, found others");
    return false;
  }
  // The recordings, in the order a fresh build of the paths would take them, then the indexed
  // ones outside the paths, in index order.
  std::vector<std::pair<std::string, std::string>> recordings; // canonical path, path to read
  std::unordered_set<std::string> seen;
  for (const MotionFileEntry& file : CollectMotionFiles(options.Paths, diagnostics))
  {
    const std::string canonical = CanonicalPath(file.Path);
    if (seen.insert(canonical).second)
    {
      recordings.emplace_back(canonical, file.Path);
    }
  }
  if (diagnostics.HasErrors())
  {
    return false;
  }
  for (const IndexedDocument& document : indexed.Documents)
  {
    if (seen.insert(document.Path).second)
    {
      recordings.emplace_back(document.Path, document.Path);
    }
  }
  std::unordered_map<std::string, std::size_t> documentOf;
  for (std::size_t d = 0; d < indexed.Documents.size(); ++d)
  {
    documentOf.emplace(indexed.Documents[d].Path, d);
  }

  // Per recording: an indexed document to keep (with its stamp now), a job to read, or nothing
  // (it is gone).
  struct Step
  {
    long Kept = -1;
    RecordingStamp Stamp;
    long JobIndex = -1;
    bool Changed = false; ///< an indexed document read again, not a new one
  };
  std::vector<Step> steps;
  std::vector<Job> jobs;
  for (const auto& [canonical, path] : recordings)
  {
    Step step;
    const auto found = documentOf.find(canonical);
    if (found != documentOf.end())
    {
      const IndexedDocument& document = indexed.Documents[found->second];
      RecordingStamp now;
      if (!StatRecording(document.Path, document.SkeletonPath, now))
      {
        report.Removed.push_back(document.Path);
        continue;
      }
      now.Hash = document.Stamp.Hash;
      Diagnostics local;
      // Same size and time: unchanged, unread. Otherwise the hash decides (a file touched or
      // copied back keeps its segments).
      if (now == document.Stamp ||
        (now.Bytes == document.Stamp.Bytes &&
          StampRecording(document.Path, document.SkeletonPath, now, local) &&
          now.Hash == document.Stamp.Hash))
      {
        step.Kept = static_cast<long>(found->second);
        step.Stamp = now;
        ++report.Unchanged;
        steps.push_back(step);
        continue;
      }
      report.Changed.push_back(document.Path);
      step.Changed = true;
    }
    else
    {
      ++report.Added;
    }
    step.JobIndex = static_cast<long>(jobs.size());
    jobs.push_back(JobFor(options, path));
    steps.push_back(step);
  }
  if (!options.Prune && !report.Removed.empty())
  {
    // A folder moved or a mount gone looks like every recording deleted: refused, unless
    // --prune says the recordings are meant to go.
    fs::path common = fs::path(report.Removed.front()).parent_path();
    for (const IndexedDocument& document : indexed.Documents)
    {
      while (!common.empty() && common != common.root_path() &&
        fs::path(document.Path).lexically_relative(common).native().rfind("..", 0) == 0)
      {
        common = common.parent_path();
      }
    }
    std::error_code code;
    const bool folderGone = !common.empty() && !fs::exists(common, code);
    if (folderGone || 2 * report.Removed.size() > indexed.Documents.size())
    {
      diagnostics.Error(report.Removed.front(), 0,
        "expected the indexed recordings to be there, found " +
          (folderGone ? "their folder " + common.string() + " missing"
                      : std::to_string(report.Removed.size()) + " of " +
                std::to_string(indexed.Documents.size()) + " gone") +
          " (moved, or a mount gone?); nothing was changed: " + options.PruneName + " drops them");
      return false;
    }
  }
  ReadJobs(updated, jobs, options);
  if (!PassStrict(jobs, options, diagnostics))
  {
    return false;
  }
  for (const Step& step : steps)
  {
    if (step.Kept >= 0)
    {
      updated.AppendDocumentOf(indexed, static_cast<std::size_t>(step.Kept));
      updated.Documents.Edit(updated.Documents.size() - 1).Stamp = step.Stamp;
    }
    else
    {
      const std::size_t skipped = report.Skipped.size();
      AppendJob(
        updated, jobs[static_cast<std::size_t>(step.JobIndex)], report.Skipped, diagnostics);
      report.AddedSkipped += report.Skipped.size() > skipped && !step.Changed ? 1 : 0;
    }
  }
  Compact(updated);
  return true;
}

} // namespace mocap
