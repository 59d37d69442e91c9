// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Evaluation.h
 * @brief Retrieval evaluation: labelled queries run against a database by some retrieval method,
 * each ranked hit list judged against the labelled clips, scores per query, per class, overall
 * (Documentation/Retrieval.md, "Protocol").
 */
#ifndef mocap_Evaluation_h
#define mocap_Evaluation_h

#include "Evaluation/ClipLabels.h"
#include "Evaluation/RetrievalScores.h"
#include "Query/MotionTemplate.h"
#include "Query/PoseDtw.h"
#include "Query/QueryByExample.h"
#include "Readers/MotionLoader.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mocap
{

struct EvaluationClip
{
  std::string Path;         ///< the recording
  std::string SkeletonPath; ///< its ASF for an AMC
  int First = 0;            ///< first frame of the clip
  int Last = -1;            ///< last frame (inclusive); -1: the recording's end
  ClipLabel Label;
  int Document = -1; ///< its document in the database, or -1 when it is not indexed
};

/// Labelled documents of a database as whole-recording clips; unlabelled documents stay in the
/// database as distractors but are no clip.
std::vector<EvaluationClip> ClipsOfDatabase(
  const MotionDatabase& database, const ClipLabels& labels);

/// The method under evaluation: the ranked hits of frames [first, last] of an example, with
/// further examples of its class (EvaluationOptions::ExamplesPerQuery; usually none).
using Retriever = std::function<bool(const Motion& example, int first, int last,
  const std::vector<QueryOptions::Example>& more, std::vector<FrameHit>& hits,
  Diagnostics& diagnostics)>;

/// Query by example through the index (RunQuery; further examples guide the automatic choice).
Retriever IndexRetriever(const MotionDatabase& database, const QueryOptions& options);

/// Query by a motion template learnt from the example and its further examples
/// (MotionTemplate.h), the template's own search and its masked ranking.
Retriever TemplateRetriever(const MotionDatabase& database, const QueryOptions& options,
  const TemplateOptions& templateOptions);

/// Normalised poses of every document of a database, every `step` frames, for the DTW baseline,
/// read on `threads` threads (0: one per hardware thread; Parallel.h).
bool LoadDocumentPoses(const MotionDatabase& database, const LoadOptions& load, int step,
  std::vector<PoseSequence>& poses, Diagnostics& diagnostics,
  const std::function<void(std::size_t, std::size_t)>& progress = {}, int threads = 0);

/// The numerical baseline: subsequence DTW of the example's poses (sampled like the documents')
/// against every document's (PoseDtw.h). With further examples, each example's hits are merged
/// by cost, a hit overlapping a cheaper one by more than half of the shorter dropped.
Retriever DtwRetriever(
  const std::vector<PoseSequence>& documents, int step, const PoseDtwOptions& options);

struct EvaluationOptions
{
  /// Queries from one subject against the database's other subjects: hits in documents of the
  /// query's subject are dropped and their clips are not counted as relevant.
  bool CrossSubject = false;
  /// Examples per query: the query and the next ExamplesPerQuery - 1 clips of its class, in clip
  /// order and wrapping around (of its subject in a cross-subject run). Their documents are left
  /// out like the query's own.
  int ExamplesPerQuery = 1;
  /// How query recordings are read (every field but the paths).
  LoadOptions Load;
  /// Called as queries finish: (queries done, queries in all).
  std::function<void(std::size_t, std::size_t)> Progress;
  /// Queries run at once, each on a thread (Parallel.h); 0: one per hardware thread. The report
  /// is the serial run's, in query order, whatever the count (but for the times measured).
  int Threads = 0;
};

/// A returned hit and how it was judged.
struct JudgedHit
{
  FrameHit Hit;
  bool Relevant = false; ///< the first hit on a clip of the query's class
};

/// Per class label, how many of the first ConfusionRanks hits that were not relevant lie on a
/// clip of it ("(unlabelled)" for documents without a label): why a class fails.
using Confusion = std::map<std::string, int>;

/// The hits of each query the confusion counts.
constexpr int ConfusionRanks = 10;

struct QueryOutcome
{
  std::size_t Query = 0; ///< index into the queries
  RetrievalScores Scores;
  std::vector<JudgedHit> Hits; ///< in rank order, those the protocol counts
  Confusion FalseHits;         ///< of its first ConfusionRanks hits
  /// False when no relevant clip is left once the protocol has left out what it leaves out (a
  /// class of one clip, one style across styles): its scores are undefined and in no mean.
  bool Defined() const { return this->Scores.Relevant > 0; }
};

struct ClassOutcome
{
  std::string Label;
  std::size_t Queries = 0; ///< defined ones, which the mean is of
  std::size_t LeftOut = 0; ///< queries without a relevant clip (QueryOutcome::Defined)
  RetrievalScores Mean;    ///< of the defined queries; meaningless when Queries is 0
  Confusion FalseHits;     ///< summed over all its queries
};

struct EvaluationReport
{
  std::vector<QueryOutcome> Queries;
  std::vector<ClassOutcome> Classes;        ///< sorted by label
  RetrievalScores Overall;                  ///< mean over the defined queries
  std::size_t QueriesLeftOut = 0;           ///< queries without a relevant clip
  double MeanAveragePrecisionOfClasses = 0; ///< mean of the classes' mean AP, classes with a
                                            ///< defined query only
};

/// Runs every query and scores it. A query's own document (Document >= 0), and those of its
/// further examples, are left out of the database. Fails on the first query (in query order)
/// that cannot be read or run. `retrieve` is called from several threads at once.
bool EvaluateRetrieval(const MotionDatabase& database, const std::vector<EvaluationClip>& clips,
  const std::vector<EvaluationClip>& queries, const Retriever& retrieve,
  const EvaluationOptions& options, EvaluationReport& report, Diagnostics& diagnostics);

} // namespace mocap

#endif
