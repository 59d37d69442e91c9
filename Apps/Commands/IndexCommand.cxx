// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/IndexCommand.h"

#include "Common/Json.h"
#include "Common/ParameterOptions.h"
#include "Features/FeatureSelectionParameters.h"
#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"
#include "Index/IndexLock.h"
#include "Index/IndexWriter.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
std::string GroupNames(const MotionDatabase& database)
{
  std::string names;
  for (const FeatureGroupIndex& group : database.Groups)
  {
    names += (names.empty() ? "" : ";") + group.Name;
  }
  return names;
}
}

std::string IndexCommand::Summary() const
{
  return "build or extend an inverted-list index of motion files";
}

std::string IndexCommand::Usage() const
{
  return "mocap index -o DB.mocapidx [--set A|B] [--groups G1;G2;...] [--append] PATH...\n"
         "mocap index --update DB.mocapidx [PATH...]\n"
         "mocap index --verify DB.mocapidx\n\n"
         "Folders are walked recursively; AMC files find their ASF as `mocap info` does. A file\n"
         "that cannot be indexed (malformed, an AMC without its ASF, a skeleton whose roles\n"
         "cannot be found) is skipped with a warning naming it and why, and the rest indexed;\n"
         "--strict fails instead. Roles are found on any humanoid rig (`mocap info --roles`\n"
         "shows how). One index per feature group: by default set A's\n"
         "A.lower, A.upper and A.mix (set B: B.upper, B.lower, B.mix) and set C's C.travel; a\n"
         "group is a group name or\n"
         "comma-separated features, at most 16. --append adds new files to an existing index.\n"
         "The index is written to a temporary name and renamed.\n\n"
         "Example: mocap index -o hdm05.mocapidx ../shared/data/hdm05";
}

void IndexCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("path", po::value(&this->Paths)->multitoken(),
    "motion files or folders [Default: the default corpus of mocap info]")("output,o",
    po::value(&this->OutputPath), "the index file to write")("groups", po::value(&this->Groups),
    "';'-separated feature groups, each a group name or comma-separated features (at most 16) "
    "[Default: the set's lower, upper and mix groups, C.travel and C.posture]")("append",
    po::bool_switch(&this->Append),
    "add new files to the existing index at -o, with its groups and quirks (--set, --groups or "
    "--quirks naming others are refused) [Default: off]")("update", po::value(&this->UpdatePath),
    "bring this index up to date, writing it in place: recordings under the paths that are new "
    "or changed (size, time, then content) are read, those gone are dropped, the rest kept "
    "unread; no path: the index's own recordings [Default: none]")("verify",
    po::value(&this->VerifyPath),
    "check every byte of this index against its block checksums and every value against what "
    "a build writes, and say whether it is sound (a query checks only what it reads) [Default: "
    "none]")("threads,j", po::value(&this->Threads)->default_value(0),
    "worker threads reading files; 0 uses every hardware thread")(
    "quiet,q", po::bool_switch(&this->Quiet), "no progress display [Default: off]")("strict",
    po::bool_switch(&this->Strict),
    "fail, writing nothing, at the first file that cannot be indexed [Default: off, skip it "
    "with a warning]")("prune", po::bool_switch(&this->Prune),
    "with --update: drop the recordings that are gone even when their folder is missing or "
    "more than half of them are gone at once [Default: off, such an update is an error that "
    "changes nothing]");
  AddParameterOptions(options, FeatureSelectionParameters(), this->Named, { "set", "quirks" });
  this->Input.AddOptions(options);
  positional.add("path", -1);
}

void IndexCommand::Validate(const po::variables_map& variables)
{
  for (const char* option : { "set", "groups", "quirks" })
  {
    if (variables.count(option) && !variables[option].defaulted())
    {
      this->GroupOptions += std::string(this->GroupOptions.empty() ? "" : ", ") + "--" + option;
    }
  }
  if (!this->VerifyPath.empty())
  {
    if (this->Append || !this->UpdatePath.empty() || !this->OutputPath.empty() ||
      !this->Paths.empty())
    {
      throw UsageError("--verify: expected only the index to check, found other options or paths "
                       "(it writes nothing)");
    }
    return;
  }
  if (!this->UpdatePath.empty())
  {
    if (this->Append)
    {
      throw UsageError("--update, --append: expected one of them, found both");
    }
    if (!this->OutputPath.empty() && this->OutputPath != this->UpdatePath)
    {
      throw UsageError("--update, -o: expected one index, found " + this->UpdatePath + " and " +
        this->OutputPath + " (--update writes the index it updates)");
    }
    this->OutputPath = this->UpdatePath;
  }
  if (this->OutputPath.empty())
  {
    throw UsageError("expected an output index: -o DB.mocapidx (or --update DB.mocapidx)");
  }

  RequireRange("--threads", this->Threads, 0, 1024);
  this->Input.Validate();
  if (this->Input.Load.SkeletonIndex != 0)
  {
    // Documents are read again (updates, hits' frames) by path, rate and roles alone.
    throw UsageError("--skeleton-index: expected 0 for an index, whose documents do not record "
                     "which character they are; found " +
      std::to_string(this->Input.Load.SkeletonIndex) +
      " (export the character to a file of its own)");
  }
}

void IndexCommand::Commit(MotionDatabase& database, std::size_t firstNew,
  const FileStamp& loadedStamp, std::ostream& err) const
{
  // Files are read without the lock (that is the slow part); the exclusive lock covers only
  // re-reading the index if another writer replaced it meanwhile, merging, and the rename. So
  // concurrent appends serialise here and keep every run's documents.
  Diagnostics diagnostics;
  IndexLock lock;
  if (!lock.Acquire(this->OutputPath, IndexLockMode::Exclusive, diagnostics))
  {
    ThrowIfErrors(diagnostics);
  }
  const FileStamp now = StampOf(this->OutputPath);
  if (!this->UpdatePath.empty() && !(now == loadedStamp))
  {
    // An update is the index it read brought up to date: nothing to merge another run into.
    throw CommandError(this->OutputPath +
      ": expected the index this run read, found it replaced "
      "by another run meanwhile; nothing was written (run "
      "the update again)");
  }
  if (this->Append && now.Exists && !(now == loadedStamp))
  {
    MotionDatabase current;
    if (!LoadDatabase(this->OutputPath, current, diagnostics, IndexLocking::Held,
          this->Input.BaseLoadOptions().Limits))
    {
      ThrowIfErrors(diagnostics);
    }
    if (current.Fingerprint() != database.Fingerprint())
    {
      throw CommandError(this->OutputPath +
        ": expected the feature groups this run appends to, found an index rebuilt with other "
        "groups while it ran; nothing was written (run the append again)");
    }
    const std::size_t kept = current.Documents.size();
    const std::size_t merged = current.AppendDocumentsOf(database, firstNew);
    err << "note: " << this->OutputPath << " was replaced by another run meanwhile: its " << kept
        << " documents are kept and this run's " << merged << " new ones added\n";
    database = std::move(current);
  }
  if (!SaveDatabase(database, this->OutputPath, diagnostics, IndexLocking::Held))
  {
    ThrowIfErrors(diagnostics);
  }
}

int IndexCommand::Verify(std::ostream& out) const
{
  const auto started = std::chrono::steady_clock::now();
  Diagnostics diagnostics;
  MotionDatabase database;
  if (!LoadDatabase(this->VerifyPath, database, diagnostics, IndexLocking::Take,
        this->Input.BaseLoadOptions().Limits, IndexOpening::Whole))
  {
    ThrowIfErrors(diagnostics);
  }
  const std::size_t bytes = database.Storage ? database.Storage->Bytes().size() : 0;
  out << this->VerifyPath << ": sound, "
      << Counted(static_cast<long>((bytes + IndexBlockBytes - 1) / IndexBlockBytes), "block")
      << " of " << bytes << " bytes matching their checksums, "
      << Counted(static_cast<long>(database.Documents.size()), "document") << " and "
      << Counted(static_cast<long>(database.SegmentCount()), "segment")
      << " as a build writes them ("
      << FormatNumber("%.2f s",
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count())
      << ")\n";
  return 0;
}

int IndexCommand::Execute(std::ostream& out, std::ostream& err)
{
  if (!this->VerifyPath.empty())
  {
    return this->Verify(out);
  }
  const auto started = std::chrono::steady_clock::now();
  Diagnostics diagnostics;
  MotionDatabase database;
  FileStamp loadedStamp;
  const bool update = !this->UpdatePath.empty();
  if (update && !std::filesystem::exists(this->OutputPath))
  {
    throw CommandError(this->OutputPath +
      ": cannot open: no such file (--update brings an "
      "existing index up to date; build one with -o)");
  }
  if ((this->Append || update) && std::filesystem::exists(this->OutputPath))
  {
    loadedStamp = StampOf(this->OutputPath);
    if (!LoadDatabase(this->OutputPath, database, diagnostics, IndexLocking::Take,
          this->Input.BaseLoadOptions().Limits))
    {
      ThrowIfErrors(diagnostics);
    }
  }
  if (database.Groups.empty() || !this->GroupOptions.empty())
  {
    MotionDatabase configured;
    const std::vector<std::string> groups =
      MotionDatabase::ParseGroups(this->Groups, this->Named.Set[0]);
    if (!configured.Configure(groups, this->Named.Set[0], this->Named.Variant, diagnostics))
    {
      throw UsageError(diagnostics.FirstError());
    }
    if (database.Groups.empty())
    {
      database = std::move(configured);
    }
    else if (configured.Fingerprint() != database.Fingerprint())
    {
      // An index has one set of groups: appending under others would search the new files on
      // features the old ones were never segmented by.
      throw UsageError(this->GroupOptions + ": expected the groups of " + this->OutputPath +
        (update ? " to update (" : " to append to (") + GroupNames(database) + ", quirks " +
        std::string(QuirkVariantName(database.Variant)) + "), found " + GroupNames(configured) +
        ", quirks " + std::string(QuirkVariantName(configured.Variant)) +
        "; nothing was written (leave the options out to append with the index's groups, or "
        "write a new index)");
    }
  }

  IndexBuildOptions options;
  options.Paths = this->Paths.empty() && !this->Append && !update ? DefaultCorpus() : this->Paths;
  if (options.Paths.empty() && !this->Append && !update)
  {
    throw CommandError("no path given and no default corpus found (install assimp-testmodels "
                       "or pass motion files or folders)");
  }
  options.Load = this->Input.BaseLoadOptions();
  options.Threads = this->Threads;
  options.Strict = this->Strict;
  options.Prune = this->Prune;
  options.PruneName = "--prune";
  if (!this->Quiet)
  {
    options.Progress = ProgressLine(err, "indexing", "files");
  }
  if (update)
  {
    return this->RunUpdate(database, options, loadedStamp, started, out, err);
  }
  // A fresh index is written as its recordings are read, holding only those in flight; an
  // append adds to the database it read.
  IndexBuildReport report;
  const std::size_t firstNew = database.Documents.size();
  std::unique_ptr<IndexWriter> writer;
  if (!this->Append)
  {
    writer = std::make_unique<IndexWriter>(database);
    if (!writer->Open(this->OutputPath, diagnostics))
    {
      ThrowIfErrors(diagnostics);
    }
  }
  const bool built = writer ? BuildIndexFile(*writer, database, options, report, diagnostics)
                            : AddMotionFiles(database, options, report, diagnostics);
  PrintWarnings(diagnostics, err);
  ThrowIfErrors(diagnostics);
  if (!built)
  {
    throw CommandError("indexing failed");
  }
  for (const SkippedFile& skipped : report.Skipped)
  {
    err << "warning: skipped " << skipped.Reason << '\n';
  }
  if (report.Added == 0 && !report.Skipped.empty())
  {
    throw CommandError("none of the " + std::to_string(report.Skipped.size()) +
      " new files could be indexed (see the warnings above); nothing was written");
  }
  std::vector<std::uint32_t> segments;
  std::size_t documents = 0;
  long frames = 0;
  if (writer)
  {
    if (!writer->Finish(diagnostics))
    {
      ThrowIfErrors(diagnostics);
    }
    documents = writer->DocumentCount();
    frames = writer->FrameCount();
    for (std::size_t g = 0; g < database.Groups.size(); ++g)
    {
      segments.push_back(writer->SegmentCount(g));
    }
  }
  else
  {
    this->Commit(database, firstNew, loadedStamp, err);
    documents = database.Documents.size();
    frames = database.FrameCount();
    for (const FeatureGroupIndex& group : database.Groups)
    {
      segments.push_back(group.Index.SegmentCount());
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out << this->OutputPath << ": " << Counted(static_cast<long long>(documents), "document") << " ("
      << report.Added << " added";
  if (report.AlreadyIndexed)
  {
    out << ", " << report.AlreadyIndexed << " already indexed";
  }
  if (!report.Skipped.empty())
  {
    out << ", " << report.Skipped.size() << " skipped";
  }
  out << "), ";
  this->PrintSizes(database, frames, segments, seconds, out);
  return 0;
}

void IndexCommand::PrintSizes(const MotionDatabase& groups, long frames,
  const std::vector<std::uint32_t>& segments, double seconds, std::ostream& out) const
{
  out << Counted(frames, "frame") << ", "
      << Counted(static_cast<long long>(std::filesystem::file_size(this->OutputPath)), "byte")
      << ", " << FormatNumber("%.2f s", seconds) << "\n";
  for (std::size_t g = 0; g < groups.Groups.size(); ++g)
  {
    const FeatureGroupIndex& group = groups.Groups[g];
    out << "  " << group.Name << ": "
        << Counted(static_cast<long long>(group.Selection.Features.size()), "feature") << ", "
        << Counted(static_cast<long long>(segments[g]), "segment") << "\n";
  }
}

int IndexCommand::RunUpdate(const MotionDatabase& indexed, const IndexBuildOptions& options,
  const FileStamp& loadedStamp, std::chrono::steady_clock::time_point started, std::ostream& out,
  std::ostream& err) const
{
  Diagnostics diagnostics;
  MotionDatabase updated;
  IndexUpdateReport report;
  const bool done = UpdateMotionFiles(indexed, options, updated, report, diagnostics);
  PrintWarnings(diagnostics, err);
  ThrowIfErrors(diagnostics);
  if (!done)
  {
    throw CommandError("updating failed");
  }
  for (const std::string& path : report.Changed)
  {
    err << "note: " << path << " changed since it was indexed: read again\n";
  }
  for (const std::string& path : report.Removed)
  {
    err << "note: " << path << " is gone: dropped from the index\n";
  }
  for (const SkippedFile& skipped : report.Skipped)
  {
    err << "warning: skipped " << skipped.Reason << '\n';
  }
  this->Commit(updated, updated.Documents.size(), loadedStamp, err);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out << this->OutputPath << ": "
      << Counted(static_cast<long long>(updated.Documents.size()), "document") << " ("
      << report.Added - report.AddedSkipped << " added, " << report.Changed.size()
      << " changed and read again, " << report.Removed.size() << " removed, " << report.Unchanged
      << " unchanged";
  if (!report.Skipped.empty())
  {
    out << ", " << report.Skipped.size() << " skipped";
  }
  out << "), ";
  std::vector<std::uint32_t> segments;
  for (const FeatureGroupIndex& group : updated.Groups)
  {
    segments.push_back(group.Index.SegmentCount());
  }
  this->PrintSizes(updated, updated.FrameCount(), segments, seconds, out);
  return 0;
}

} // namespace apps
} // namespace mocap
