// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/EvalCommand.h"

#include "Common/ChangedRecordings.h"
#include "Common/Csv.h"
#include "Common/Drawings.h"
#include "Common/Json.h"
#include "Common/OutputFile.h"
#include "Core/FileText.h"
#include "Evaluation/Evaluation.h"
#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <ostream>
#include <unordered_set>

namespace mocap
{
namespace apps
{
namespace
{
struct Row
{
  std::string Name;
  std::size_t Queries; ///< defined ones; 0: the scores are n/a
  const RetrievalScores* Scores;
};

// "12 bye, 8 byebye, 3 (unlabelled)": most first, then by name.
std::string ConfusionText(const Confusion& falseHits)
{
  std::vector<std::pair<int, std::string>> sorted;
  for (const auto& [label, count] : falseHits)
  {
    sorted.emplace_back(-count, label);
  }
  std::sort(sorted.begin(), sorted.end());
  std::string text;
  for (const auto& [negated, label] : sorted)
  {
    text += (text.empty() ? "" : ", ") + std::to_string(-negated) + " " + label;
  }
  return text.empty() ? "none" : text;
}

void WriteTable(const std::vector<Row>& rows, const EvaluationReport& report, std::ostream& out)
{
  out << "class                           queries  precision  recall     F1     AP    P@1    P@5   "
         "P@10  R-prec  ms/query\n";
  for (const Row& row : rows)
  {
    char line[320];
    if (row.Queries == 0)
    {
      std::snprintf(line, sizeof(line), "%-30s %8zu  %9s  %6s  %5s  %5s  %5s  %5s  %5s  %6s  %8s\n",
        row.Name.c_str(), row.Queries, "n/a", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a", "n/a",
        "n/a");
    }
    else
    {
      std::snprintf(line, sizeof(line),
        "%-30s %8zu  %9.3f  %6.3f  %5.3f  %5.3f  %5.3f  %5.3f  %5.3f  %6.3f  %8.2f\n",
        row.Name.c_str(), row.Queries, row.Scores->Precision, row.Scores->Recall, row.Scores->F1,
        row.Scores->AveragePrecision, row.Scores->PrecisionAt1, row.Scores->PrecisionAt5,
        row.Scores->PrecisionAt10, row.Scores->RPrecision, row.Scores->Milliseconds);
    }
    out << line;
  }
  out << "mean AP of the classes: " << FormatNumber("%.3f", report.MeanAveragePrecisionOfClasses)
      << "\n";
  if (report.QueriesLeftOut > 0)
  {
    out << report.QueriesLeftOut << " of " << report.Queries.size()
        << " queries left out of the means: no relevant clip outside what the protocol leaves "
           "out (n/a: a class of one clip, or one style across styles)\n";
  }
  out << "\nfalse hits among the first " << ConfusionRanks << " of each query, by the class they "
      << "lie on:\n";
  for (const ClassOutcome& outcome : report.Classes)
  {
    char label[64];
    std::snprintf(label, sizeof(label), "%-30s ", outcome.Label.c_str());
    out << label << ConfusionText(outcome.FalseHits) << "\n";
  }
  out << "\n";
  out
    << "precision, recall, F1: of the returned hits; AP: average precision over the ranked "
       "list; P@k: distinct relevant clips among the first k hits, over k; R-prec: precision "
       "at rank R, R the relevant clips; ms/query: mean query time (Retrieval.md, \"Protocol\")\n";
}

void WriteCsv(const std::vector<Row>& rows, std::ostream& out)
{
  out << "class,queries,precision,recall,f1,average_precision,precision_at_1,precision_at_5,"
         "precision_at_10,r_precision,milliseconds_per_query\n";
  for (const Row& row : rows)
  {
    out << CsvField(row.Name) << ',' << row.Queries;
    for (double value : { row.Scores->Precision, row.Scores->Recall, row.Scores->F1,
           row.Scores->AveragePrecision, row.Scores->PrecisionAt1, row.Scores->PrecisionAt5,
           row.Scores->PrecisionAt10, row.Scores->RPrecision })
    {
      out << ',' << (row.Queries ? FormatNumber("%.4f", value) : std::string("n/a"));
    }
    out << ',' << (row.Queries ? FormatNumber("%.3f", row.Scores->Milliseconds) : "n/a") << '\n';
  }
}

std::string JsonConfusion(const Confusion& falseHits)
{
  std::string text;
  for (const auto& [label, count] : falseHits)
  {
    text += (text.empty() ? "" : ", ") + JsonString(label) + ": " + std::to_string(count);
  }
  return "{" + text + "}";
}

// Scores, or nulls for a class or query without a relevant clip.
std::string JsonScores(const RetrievalScores& scores, bool defined = true)
{
  const double nan = std::numeric_limits<double>::quiet_NaN(); // JsonNumber prints null
  RetrievalScores s = scores;
  if (!defined)
  {
    s.Precision = s.Recall = s.F1 = s.AveragePrecision = s.PrecisionAt1 = s.PrecisionAt5 =
      s.PrecisionAt10 = s.RPrecision = nan;
  }
  return "\"precision\": " + JsonNumber(s.Precision) + ", \"recall\": " + JsonNumber(s.Recall) +
    ", \"f1\": " + JsonNumber(s.F1) + ", \"average_precision\": " + JsonNumber(s.AveragePrecision) +
    ", \"precision_at_1\": " + JsonNumber(s.PrecisionAt1) +
    ", \"precision_at_5\": " + JsonNumber(s.PrecisionAt5) +
    ", \"precision_at_10\": " + JsonNumber(s.PrecisionAt10) +
    ", \"r_precision\": " + JsonNumber(s.RPrecision) +
    ", \"milliseconds\": " + JsonNumber(s.Milliseconds);
}

void WriteJson(const EvaluationReport& report, const std::vector<EvaluationClip>& queries,
  const std::string& method, bool crossSubject, const std::string& features, std::ostream& out)
{
  out << "{\"protocol\": {\"method\": " << JsonString(method)
      << ", \"features\": " << JsonString(features)
      << ", \"cross_subject\": " << (crossSubject ? "true" : "false") << "},\n \"classes\": [";
  for (std::size_t c = 0; c < report.Classes.size(); ++c)
  {
    const ClassOutcome& outcome = report.Classes[c];
    out << (c ? ",\n  " : "\n  ") << "{\"label\": " << JsonString(outcome.Label)
        << ", \"queries\": " << outcome.Queries << ", \"queries_left_out\": " << outcome.LeftOut
        << ", " << JsonScores(outcome.Mean, outcome.Queries > 0)
        << ", \"false_hits_in_first_10\": " << JsonConfusion(outcome.FalseHits) << "}";
  }
  out << "],\n \"overall\": {\"queries\": " << report.Queries.size() - report.QueriesLeftOut
      << ", \"queries_left_out\": " << report.QueriesLeftOut << ", " << JsonScores(report.Overall)
      << ", \"class_mean_average_precision\": " << JsonNumber(report.MeanAveragePrecisionOfClasses)
      << "},\n \"queries\": [";
  for (std::size_t q = 0; q < report.Queries.size(); ++q)
  {
    const QueryOutcome& outcome = report.Queries[q];
    const EvaluationClip& query = queries[outcome.Query];
    out << (q ? ",\n  " : "\n  ") << "{\"path\": " << JsonString(query.Path)
        << ", \"label\": " << JsonString(query.Label.Label)
        << ", \"subject\": " << JsonString(query.Label.Subject)
        << ", \"returned\": " << outcome.Scores.Returned
        << ", \"relevant_returned\": " << outcome.Scores.RelevantReturned
        << ", \"relevant\": " << outcome.Scores.Relevant << ", "
        << JsonScores(outcome.Scores, outcome.Defined())
        << ", \"false_hits_in_first_10\": " << JsonConfusion(outcome.FalseHits) << "}";
  }
  out << "]}\n";
}

// Precision at the 11 recall levels, overall and per class, rendered offscreen to a PNG.
void WritePrecisionRecallPlot(const EvaluationReport& report, const std::string& method,
  const std::string& path, std::ostream& err)
{
  std::vector<NamedColumn> columns;
  const auto addColumn = [&columns](const std::string& name, const RetrievalScores* scores)
  {
    const std::size_t levels = RetrievalScores().InterpolatedPrecision.size();
    NamedColumn column{ name, std::vector<double>(levels) };
    for (std::size_t level = 0; level < levels; ++level)
    {
      column.Values[level] =
        scores ? scores->InterpolatedPrecision[level] : level / double(levels - 1);
    }
    columns.push_back(std::move(column));
  };
  addColumn("Recall", nullptr);
  addColumn("overall", &report.Overall);
  for (const ClassOutcome& outcome : report.Classes)
  {
    if (outcome.Queries > 0) // a class without a defined query has no curve
    {
      addColumn(outcome.Label, &outcome.Mean);
    }
  }
  WritePrecisionRecallPlot(columns,
    "Precision and recall, " + method + " (mean AP of the classes " +
      FormatNumber("%.3f", report.MeanAveragePrecisionOfClasses) + ")",
    path, err);
}
}

EvalCommand::EvalCommand()
{
  this->Query.TakesExample = false;
  this->Query.Options.Top = 0;
  this->Query.Options.MinimumRelevance = 0; // average precision ranks every candidate
  this->DtwThreshold = PoseDtwOptions().Threshold;
}

std::string EvalCommand::Summary() const
{
  return "precision, recall, F1 and average precision per class of query by example";
}

std::string EvalCommand::Usage() const
{
  return "mocap eval DB.mocapidx|PATH... (--labels TSV | --label-pattern PATTERN)\n"
         "           [--queries PATH...] [--cross-subject] [--features F] [--mismatches M]\n"
         "           [--format table|csv|json] [-o OUT]\n\n"
         "Every labelled recording of the database is queried in turn, whole, and left out of the\n"
         "database for its own query (leave-one-out); --queries runs those recordings instead.\n"
         "A hit is relevant when it overlaps a clip of the query's class by at least half of the\n"
         "shorter; each clip counts once. Scores per class and overall are means over queries.\n"
         "Paths that are not one .mocapidx are indexed in memory first (set A's groups).\n\n"
         "Example: mocap eval hdm05.mocapidx --label-pattern 'HDM_<subject>_<label>_<take>_<rate>'"
         "\n             --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent --mismatches 1";
}

void EvalCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("database", po::value(&this->Paths)->multitoken(),
    "an index (.mocapidx), or motion files and folders to index in memory")("labels",
    po::value(&this->LabelsPath),
    "TSV of labels: a header naming 'path' and 'label' columns ('subject' optional), paths "
    "relative to the table (like ../shared/data/labels.tsv)")("label-pattern",
    po::value(&this->LabelPattern),
    "labels from file names without extension, for recordings the table lacks: text with "
    "<label>, <subject> and other <name> placeholders, e.g. HDM_<subject>_<label>_<take>_<rate>")(
    "distractors", po::value(&this->DistractorPaths)->multitoken(),
    "motion files and folders searched as unlabelled recordings: they are indexed with the "
    "database (in memory, also beside an index), never queried with and never relevant, "
    "whatever their labels [Default: none]")("queries", po::value(&this->QueryPaths)->multitoken(),
    "labelled recordings to query with, whole [Default: every labelled recording of the "
    "database, leave-one-out]")("cross-subject", po::bool_switch(&this->CrossSubject),
    "queries of one subject against the other subjects' recordings only [Default: off]")("examples",
    po::value(&this->Examples)->default_value(1),
    "examples per query: the query and the next N-1 clips of its class (of its subject with "
    "--cross-subject), whose recordings are left out too; for the index method they guide the "
    "automatic feature choice (no --features), for dtw each example's hits are merged by cost")(
    "method", po::value(&this->Method)->default_value("index"),
    "index (query by example through the index), template (a motion template learnt from the "
    "query's --examples, its own search and masked ranking) or dtw (the numerical baseline: "
    "subsequence DTW over normalised joint positions)")("dtw-threshold",
    po::value(&this->DtwThreshold)->default_value(this->DtwThreshold, "0.08"),
    "dtw: highest hit cost, the mean joint distance along the path in body lengths")("dtw-step",
    po::value(&this->DtwStep)->default_value(1),
    "dtw: compare every N-th frame (N = 4 samples 120 Hz recordings at 30 Hz)")(
    "format", po::value(&this->Format)->default_value("table"), "table, csv or json")("output,o",
    po::value(&this->OutputPath),
    "write the report to a file [Default: standard output]")("plot", po::value(&this->PlotPath),
    "write a PNG (or .svg, .pdf) of the precision/recall curves (11-point interpolated precision), "
    "overall and "
    "per class [Default: none]")("judgements", po::value(&this->JudgementsPath),
    "write every returned hit as CSV: query, label, rank, document, frames, score, relevance, "
    "whether it is relevant [Default: none]")(
    "quiet,q", po::bool_switch(&this->Quiet), "no progress display [Default: off]");
  options.add_options()("threads,j", po::value(&this->Threads)->default_value(0),
    "queries (and recordings read) at once, each on a thread; 0 uses every hardware thread, 1 "
    "runs serially; the report is the same whatever the count, but for the times");
  this->Query.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("database", -1);
}

std::vector<std::string> EvalCommand::EvalInputs() const
{
  std::vector<std::string> inputs = this->Paths;
  inputs.push_back(this->LabelsPath);
  inputs.insert(inputs.end(), this->QueryPaths.begin(), this->QueryPaths.end());
  inputs.insert(inputs.end(), this->DistractorPaths.begin(), this->DistractorPaths.end());
  return inputs;
}

void EvalCommand::Validate(const po::variables_map&)
{
  if (this->Paths.empty())
  {
    throw UsageError("expected an index or motion files to evaluate on");
  }
  if (this->LabelsPath.empty() && this->LabelPattern.empty())
  {
    throw UsageError("expected --labels TSV or --label-pattern PATTERN");
  }
  if (!this->LabelPattern.empty())
  {
    // A malformed pattern is the command line's fault, found before any recording is read.
    ClipLabels check;
    Diagnostics refused;
    if (!check.SetPattern(this->LabelPattern, refused))
    {
      throw UsageError(refused.FirstError());
    }
  }
  if (this->Format != "table" && this->Format != "csv" && this->Format != "json")
  {
    throw UsageError("--format: expected table, csv or json, found '" + this->Format + "'");
  }
  if (this->Method != "index" && this->Method != "template" && this->Method != "dtw")
  {
    throw UsageError("--method: expected index, template or dtw, found '" + this->Method + "'");
  }
  // An infinite threshold would make every cell of every DTW matrix a hit to extract.
  RequireRange("--dtw-threshold", this->DtwThreshold, 1e-9, 1e6);
  RequireRange("--dtw-step", this->DtwStep, 1, 1000);
  RequireRange("--examples", this->Examples, 1, 1000);
  RequireRange("--threads", this->Threads, 0, 1024);
  this->Input.Validate();
  if (this->Examples > 1 && this->Method == "index" && !this->Query.Options.Features.empty())
  {
    throw UsageError(
      "--examples: expected no --features (further examples only guide the automatic choice)");
  }
  this->Query.Validate();
}

int EvalCommand::Execute(std::ostream& out, std::ostream& err)
{
  if (!this->PlotPath.empty())
  {
    RequireDisplay(); // before the queries
  }
  Diagnostics diagnostics;
  ClipLabels labels;
  if ((!this->LabelsPath.empty() && !labels.ReadTable(this->LabelsPath, diagnostics)) ||
    (!this->LabelPattern.empty() && !labels.SetPattern(this->LabelPattern, diagnostics)))
  {
    ThrowIfErrors(diagnostics);
  }

  MotionDatabase database;
  const bool isIndex = this->Paths.size() == 1 && LowerExtension(this->Paths[0]) == ".mocapidx";
  if (isIndex)
  {
    if (!LoadDatabase(this->Paths[0], database, diagnostics, IndexLocking::Take,
          this->Input.BaseLoadOptions().Limits))
    {
      ThrowIfErrors(diagnostics);
    }
  }
  else
  {
    database.Configure(
      MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics);
  }
  // The recordings to index in memory: the paths (unless an index was given) and the
  // distractors (beside an index, those it lacks).
  IndexBuildOptions build;
  build.Paths = isIndex ? std::vector<std::string>() : this->Paths;
  build.Paths.insert(build.Paths.end(), this->DistractorPaths.begin(), this->DistractorPaths.end());
  if (!build.Paths.empty())
  {
    build.Load = this->Input.BaseLoadOptions();
    build.Threads = this->Threads;
    if (!this->Quiet)
    {
      build.Progress = ProgressLine(err, "indexing", "files");
    }
    IndexBuildReport report;
    if (!AddMotionFiles(database, build, report, diagnostics))
    {
      ThrowIfErrors(diagnostics);
    }
  }
  std::vector<EvaluationClip> clips = ClipsOfDatabase(database, labels);
  if (!this->DistractorPaths.empty())
  {
    // Distractors are unlabelled whatever the labels say: drop their clips.
    std::unordered_set<std::string> distractors;
    for (const MotionFileEntry& entry : CollectMotionFiles(this->DistractorPaths, diagnostics))
    {
      distractors.insert(CanonicalPath(entry.Path));
    }
    clips.erase(std::remove_if(clips.begin(), clips.end(),
                  [&](const EvaluationClip& clip)
                  { return distractors.count(CanonicalPath(clip.Path)) > 0; }),
      clips.end());
    err << "eval: " << clips.size() << " labelled recordings, "
        << database.Documents.size() - clips.size() << " unlabelled ones searched as distractors\n";
  }
  std::vector<EvaluationClip> queries;
  if (this->QueryPaths.empty())
  {
    queries = clips;
  }
  else
  {
    for (const MotionFileEntry& entry : CollectMotionFiles(this->QueryPaths, diagnostics))
    {
      EvaluationClip query;
      if (!labels.Find(entry.Path, query.Label))
      {
        throw CommandError(entry.Path + ": expected a label for the query, found none in " +
          (this->LabelsPath.empty() ? "the pattern" : this->LabelsPath));
      }
      query.Path = entry.Path;
      query.Document = database.FindDocument(entry.Path);
      queries.push_back(std::move(query));
    }
    ThrowIfErrors(diagnostics);
  }
  if (queries.empty())
  {
    throw CommandError("no labelled recording in the database to query with (check --labels "
                       "or --label-pattern)");
  }

  EvaluationOptions options;
  options.CrossSubject = this->CrossSubject;
  options.ExamplesPerQuery = this->Examples;
  options.Load = this->Input.BaseLoadOptions();
  options.Threads = this->Threads;
  if (!this->Quiet)
  {
    options.Progress = ProgressLine(err, "querying", "");
  }
  const QueryOptions query = this->Query.ToQueryOptions();
  Retriever retrieve = this->Method == "template"
    ? TemplateRetriever(database, query, TemplateOptions())
    : IndexRetriever(database, query);
  std::vector<PoseSequence> poses;
  if (this->Method == "dtw")
  {
    std::function<void(std::size_t, std::size_t)> progress;
    if (!this->Quiet)
    {
      progress = ProgressLine(err, "poses of", "recordings");
    }
    if (!LoadDocumentPoses(
          database, options.Load, this->DtwStep, poses, diagnostics, progress, this->Threads))
    {
      ThrowIfErrors(diagnostics);
    }
    PoseDtwOptions dtw;
    dtw.Threshold = this->DtwThreshold;
    dtw.Top = this->Query.Options.Top;
    retrieve = DtwRetriever(poses, this->DtwStep, dtw);
  }
  if (isIndex)
  {
    // Every document may be queried with or found: a changed one skews the figures.
    std::vector<std::size_t> documents(database.Documents.size());
    for (std::size_t d = 0; d < documents.size(); ++d)
    {
      documents[d] = d;
    }
    WarnOfChangedRecordings(database, documents, this->Paths.front(), err);
  }
  EvaluationReport report;
  if (!EvaluateRetrieval(database, clips, queries, retrieve, options, report, diagnostics))
  {
    ThrowIfErrors(diagnostics);
  }
  PrintWarnings(diagnostics, err);

  std::vector<Row> rows;
  for (const ClassOutcome& outcome : report.Classes)
  {
    rows.push_back({ outcome.Label, outcome.Queries, &outcome.Mean });
  }
  rows.push_back({ "overall", report.Queries.size() - report.QueriesLeftOut, &report.Overall });
  std::unique_ptr<OutputFile> file;
  if (!this->OutputPath.empty())
  {
    file = std::make_unique<OutputFile>(this->OutputPath);
  }
  std::ostream& stream = file ? file->Stream() : out;
  if (this->Format == "json")
  {
    WriteJson(
      report, queries, this->Method, this->CrossSubject, this->Query.Options.Features, stream);
  }
  else if (this->Format == "csv")
  {
    WriteCsv(rows, stream);
  }
  else
  {
    WriteTable(rows, report, stream);
  }
  if (file)
  {
    file->Commit();
  }
  if (!this->PlotPath.empty())
  {
    WritePrecisionRecallPlot(report, this->Method, this->PlotPath, err);
  }
  if (!this->JudgementsPath.empty())
  {
    OutputFile file(this->JudgementsPath);
    std::ostream& csv = file.Stream();
    csv << "query,label,rank,document,start_frame,end_frame,start_time,end_time,score,relevance,"
           "relevant\n";
    for (const QueryOutcome& outcome : report.Queries)
    {
      const EvaluationClip& query = queries[outcome.Query];
      for (std::size_t r = 0; r < outcome.Hits.size(); ++r)
      {
        const FrameHit& hit = outcome.Hits[r].Hit;
        const double rate = database.Documents[hit.Document].FrameRate;
        csv << CsvField(query.Path) << ',' << CsvField(query.Label.Label) << ',' << r + 1 << ','
            << CsvField(database.Documents[hit.Document].Path) << ',' << hit.StartFrame << ','
            << hit.EndFrame << ',' << FormatNumber("%.4f", hit.StartFrame / rate) << ','
            << FormatNumber("%.4f", hit.EndFrame / rate) << ',' << FormatNumber("%.5f", hit.Score)
            << ',' << FormatNumber("%.4f", hit.Relevance) << ','
            << (outcome.Hits[r].Relevant ? 1 : 0) << '\n';
      }
    }
    file.Commit();
  }
  return 0;
}

} // namespace apps
} // namespace mocap
