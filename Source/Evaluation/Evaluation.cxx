// SPDX-License-Identifier: BSD-3-Clause
#include "Evaluation/Evaluation.h"

#include "Core/Motion.h"
#include "Core/Parallel.h"

#include <algorithm>
#include <chrono>
#include <map>

namespace mocap
{

std::vector<EvaluationClip> ClipsOfDatabase(
  const MotionDatabase& database, const ClipLabels& labels)
{
  std::vector<EvaluationClip> clips;
  for (std::size_t d = 0; d < database.Documents.size(); ++d)
  {
    const IndexedDocument& document = database.Documents[d];
    EvaluationClip clip;
    if (labels.Find(document.Path, clip.Label))
    {
      clip.Path = document.Path;
      clip.SkeletonPath = document.SkeletonPath;
      clip.Last = document.FrameCount - 1;
      clip.Document = static_cast<int>(d);
      clips.push_back(std::move(clip));
    }
  }
  return clips;
}

Retriever IndexRetriever(const MotionDatabase& database, const QueryOptions& options)
{
  return [&database, options](const Motion& example, int first, int last,
           const std::vector<QueryOptions::Example>& more, std::vector<FrameHit>& hits,
           Diagnostics& diagnostics)
  {
    QueryOptions withMore = options;
    withMore.MoreExamples.insert(withMore.MoreExamples.end(), more.begin(), more.end());
    QueryResult result;
    if (!RunQuery(database, example, first, last, withMore, result, diagnostics))
    {
      return false;
    }
    hits = std::move(result.Hits);
    return true;
  };
}

Retriever TemplateRetriever(const MotionDatabase& database, const QueryOptions& options,
  const TemplateOptions& templateOptions)
{
  return [&database, options, templateOptions](const Motion& example, int first, int last,
           const std::vector<QueryOptions::Example>& more, std::vector<FrameHit>& hits,
           Diagnostics& diagnostics)
  {
    std::vector<TemplateExample> examples{ { &example, first, last } };
    for (const QueryOptions::Example& other : more)
    {
      examples.push_back({ other.Clip, other.First, other.Last });
    }
    TemplateOptions learning = templateOptions;
    learning.Choice = options.Choice;
    learning.Searches = options.Searches;
    MotionTemplate learnt;
    QueryResult result;
    if (!LearnTemplate(database, examples, learning, learnt, diagnostics) ||
      !RunTemplateQuery(database, learnt, options, result, diagnostics))
    {
      return false;
    }
    hits = std::move(result.Hits);
    return true;
  };
}

bool LoadDocumentPoses(const MotionDatabase& database, const LoadOptions& load, int step,
  std::vector<PoseSequence>& poses, Diagnostics& diagnostics,
  const std::function<void(std::size_t, std::size_t)>& progress, int threads)
{
  const std::size_t count = database.Documents.size();
  poses.assign(count, PoseSequence());
  std::vector<Diagnostics> results(count);
  std::vector<char> ok(count, 0);
  ParallelFor(
    count, threads,
    [&](std::size_t d)
    {
      const LoadOptions options = DocumentLoadOptions(database.Documents[d], load);
      Motion motion;
      ok[d] = LoadMotion(options, motion, results[d]) &&
        MakePoseSequence(motion, 0, -1, step, poses[d], results[d]);
    },
    progress);
  // Messages in document order, up to the first document that failed, as a serial run.
  for (std::size_t d = 0; d < count; ++d)
  {
    diagnostics.Append(results[d]);
    if (!ok[d])
    {
      return false;
    }
  }
  return true;
}

Retriever DtwRetriever(
  const std::vector<PoseSequence>& documents, int step, const PoseDtwOptions& options)
{
  return [&documents, step, options](const Motion& example, int first, int last,
           const std::vector<QueryOptions::Example>& more, std::vector<FrameHit>& hits,
           Diagnostics& diagnostics)
  {
    PoseSequence query;
    if (!MakePoseSequence(example, first, last, step, query, diagnostics))
    {
      return false;
    }
    if (more.empty())
    {
      hits = SearchPoseDtw(documents, query, options);
      return true;
    }
    // Every example's hits, cheapest first, then the overlapping ones dropped.
    PoseDtwOptions all = options;
    all.Top = 0;
    std::vector<FrameHit> merged = SearchPoseDtw(documents, query, all);
    for (const QueryOptions::Example& other : more)
    {
      if (!MakePoseSequence(*other.Clip, other.First, other.Last, step, query, diagnostics))
      {
        return false;
      }
      const std::vector<FrameHit> its = SearchPoseDtw(documents, query, all);
      merged.insert(merged.end(), its.begin(), its.end());
    }
    std::stable_sort(merged.begin(), merged.end(),
      [](const FrameHit& a, const FrameHit& b) { return a.Score < b.Score; });
    DropOverlappingHits(merged, options.Top, hits);
    return true;
  };
}

bool EvaluateRetrieval(const MotionDatabase& database, const std::vector<EvaluationClip>& clips,
  const std::vector<EvaluationClip>& queries, const Retriever& retrieve,
  const EvaluationOptions& options, EvaluationReport& report, Diagnostics& diagnostics)
{
  report = EvaluationReport();
  std::vector<std::vector<std::size_t>> clipsOfDocument(database.Documents.size());
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    if (clips[c].Document >= 0)
    {
      clipsOfDocument[clips[c].Document].push_back(c);
    }
  }
  const auto load = [&](const EvaluationClip& clip, Motion& motion, Diagnostics& diagnostics)
  {
    // An indexed clip is read as indexed; another with the clip's ASF, else the options'.
    LoadOptions read = options.Load;
    if (clip.Document >= 0)
    {
      read = DocumentLoadOptions(database.Documents[clip.Document], options.Load);
    }
    else
    {
      read.Path = clip.Path;
      read.SkeletonPath = clip.SkeletonPath.empty() ? options.Load.SkeletonPath : clip.SkeletonPath;
    }
    return LoadMotion(read, motion, diagnostics);
  };
  // Each query's run owns its outcome and messages; they are gathered in query order below.
  struct QueryRun
  {
    bool Ok = false;
    QueryOutcome Outcome;
    Diagnostics Result;
  };
  std::vector<QueryRun> runs(queries.size());
  const auto evaluate = [&](std::size_t q)
  {
    const EvaluationClip& query = queries[q];
    Diagnostics& diagnostics = runs[q].Result;
    // Further examples: the clips of the query's class (and, across subjects, its subject)
    // after it in clip order, wrapping around, in documents other than the query's.
    std::vector<const EvaluationClip*> further;
    const auto position = std::find_if(clips.begin(), clips.end(),
      [&](const EvaluationClip& clip)
      { return clip.Path == query.Path && clip.First == query.First; });
    const EvaluationClip* self = position == clips.end() ? nullptr : &*position;
    const std::size_t from = self ? position - clips.begin() + 1 : 0;
    for (std::size_t k = 0;
         k < clips.size() && static_cast<int>(further.size()) + 1 < options.ExamplesPerQuery; ++k)
    {
      const EvaluationClip& clip = clips[(from + k) % clips.size()];
      if (clip.Label.Label == query.Label.Label && &clip != self &&
        (clip.Document < 0 || clip.Document != query.Document) &&
        (!options.CrossSubject || clip.Label.Subject == query.Label.Subject))
      {
        further.push_back(&clip);
      }
    }
    // Documents the query may not retrieve: its own and its further examples', and in a
    // cross-subject run its subject's.
    const auto excluded = [&](std::size_t document)
    {
      if (static_cast<int>(document) == query.Document ||
        std::any_of(further.begin(), further.end(),
          [&](const EvaluationClip* clip) { return clip->Document == static_cast<int>(document); }))
      {
        return true;
      }
      if (!options.CrossSubject || query.Label.Subject.empty())
      {
        return false;
      }
      const std::vector<std::size_t>& own = clipsOfDocument[document];
      return !own.empty() && clips[own.front()].Label.Subject == query.Label.Subject;
    };

    Motion example;
    std::vector<Motion> furtherMotions(further.size());
    std::vector<QueryOptions::Example> more;
    std::vector<FrameHit> hits;
    if (!load(query, example, diagnostics))
    {
      return;
    }
    for (std::size_t e = 0; e < further.size(); ++e)
    {
      if (!load(*further[e], furtherMotions[e], diagnostics))
      {
        return;
      }
      more.push_back({ &furtherMotions[e], further[e]->First, further[e]->Last });
    }
    const auto start = std::chrono::steady_clock::now();
    if (!retrieve(example, query.First, query.Last, more, hits, diagnostics))
    {
      return;
    }
    const double milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    std::vector<int> clipOfHit;
    std::vector<JudgedHit> judged;
    std::vector<bool> found(clips.size(), false);
    Confusion falseHits;
    for (const FrameHit& hit : hits)
    {
      if (excluded(hit.Document))
      {
        continue;
      }
      int clip = -1;
      const std::string* hitClass = nullptr; // the class of the clip the hit lies on
      for (std::size_t c : clipsOfDocument[hit.Document])
      {
        if (!OverlapsByHalf(hit.StartFrame, hit.EndFrame, clips[c].First, clips[c].Last))
        {
          continue;
        }
        hitClass = hitClass ? hitClass : &clips[c].Label.Label;
        if (clips[c].Label.Label == query.Label.Label)
        {
          clip = static_cast<int>(c);
          break;
        }
      }
      clipOfHit.push_back(clip);
      judged.push_back({ hit, clip >= 0 && !found[clip] });
      if (!judged.back().Relevant && judged.size() <= ConfusionRanks)
      {
        ++falseHits[hitClass ? *hitClass : std::string("(unlabelled)")];
      }
      if (clip >= 0)
      {
        found[clip] = true;
      }
    }
    int relevant = 0;
    for (const EvaluationClip& clip : clips)
    {
      relevant += clip.Label.Label == query.Label.Label && clip.Document >= 0 &&
        !excluded(static_cast<std::size_t>(clip.Document));
    }
    RetrievalScores scores = RetrievalScores::FromRanking(clipOfHit, relevant);
    scores.Milliseconds = milliseconds;
    runs[q].Outcome = { q, scores, std::move(judged), std::move(falseHits) };
    runs[q].Ok = true;
  };
  ParallelFor(queries.size(), options.Threads, evaluate, options.Progress);

  // Means of the defined queries only: one with no relevant clip has no AP (not an AP of 0).
  std::map<std::string, std::vector<RetrievalScores>> byClass;
  std::map<std::string, ClassOutcome> classes;
  std::vector<RetrievalScores> all;
  for (QueryRun& run : runs)
  {
    diagnostics.Append(run.Result);
    if (!run.Ok)
    {
      return false;
    }
    const std::string& label = queries[run.Outcome.Query].Label.Label;
    ClassOutcome& outcome = classes[label];
    outcome.Label = label;
    for (const auto& [hitClass, count] : run.Outcome.FalseHits)
    {
      outcome.FalseHits[hitClass] += count;
    }
    if (run.Outcome.Defined())
    {
      byClass[label].push_back(run.Outcome.Scores);
      all.push_back(run.Outcome.Scores);
    }
    else
    {
      ++outcome.LeftOut;
      ++report.QueriesLeftOut;
    }
    report.Queries.push_back(std::move(run.Outcome));
  }
  std::size_t definedClasses = 0;
  for (auto& [label, outcome] : classes)
  {
    const std::vector<RetrievalScores>& scores = byClass[label];
    outcome.Queries = scores.size();
    outcome.Mean = RetrievalScores::Mean(scores);
    if (!scores.empty())
    {
      report.MeanAveragePrecisionOfClasses += outcome.Mean.AveragePrecision;
      ++definedClasses;
    }
    report.Classes.push_back(std::move(outcome));
  }
  if (definedClasses > 0)
  {
    report.MeanAveragePrecisionOfClasses /= static_cast<double>(definedClasses);
  }
  report.Overall = RetrievalScores::Mean(all);
  return true;
}

} // namespace mocap
