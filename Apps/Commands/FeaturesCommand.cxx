// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/FeaturesCommand.h"

#include "Common/Csv.h"
#include "Common/MotionBatch.h"
#include "Common/OutputFile.h"
#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"

#include <cstdio>
#include <memory>
#include <ostream>
#include <sstream>

namespace mocap
{
namespace apps
{
namespace
{
// The header: a first column file when rows of many recordings go together, then frame,
// time, a column per feature, and code for the 0/1 features.
void WriteHeader(const FeatureSelection& selection, bool values, bool withFile, std::ostream& out)
{
  out << (withFile ? "file," : "") << "frame,time";
  for (const std::string& id : selection.Ids())
  {
    out << ',' << CsvField(id);
  }
  out << (values ? "\n" : ",code\n");
}

// The real-valued scalars each feature thresholds, a column per feature; each row starts with
// `prefix` (the file's field, or nothing).
void WriteValuesRows(const Motion& motion, const FeatureSelection& selection, const FrameSpan& span,
  const std::string& prefix, std::ostream& out)
{
  std::vector<std::vector<double>> columns;
  for (const FeatureDefinition* feature : selection.Features)
  {
    columns.push_back(FeatureScalar(motion, *feature, selection.Variant));
  }
  char value[48];
  for (int t = span.First; t <= span.Last; ++t)
  {
    std::snprintf(value, sizeof(value), "%d,%.6f", t, t / motion.FrameRate);
    out << prefix << value;
    for (const std::vector<double>& column : columns)
    {
      // + 0.0 turns -0 into 0: a scalar of exactly zero reads "0", not "-0".
      std::snprintf(value, sizeof(value), ",%.6g", column[t] + 0.0);
      out << value;
    }
    out << '\n';
  }
}

void WriteRows(const Motion& motion, const FeatureMatrix& matrix, const FrameSpan& span,
  const std::string& prefix, std::ostream& out)
{
  std::string line;
  char time[32];
  for (int t = span.First; t <= span.Last; ++t)
  {
    std::snprintf(time, sizeof(time), "%.6f", t / motion.FrameRate);
    line = prefix + std::to_string(t) + ',' + time;
    for (int i = 0; i < matrix.FeatureCount(); ++i)
    {
      line += matrix.Bit(t, i) ? ",1" : ",0";
    }
    line += ',' + std::to_string(matrix.Codes[t]) + '\n';
    out << line;
  }
}
}

std::string FeaturesCommand::Summary() const
{
  return "boolean relational features of every frame as CSV";
}

std::string FeaturesCommand::Usage() const
{
  return "mocap features PATH... [--set A|B] [--group NAME | --features a,b,...] [--csv OUT]\n"
         "       mocap features --list\n\n"
         "Columns: frame (0-based), time (s), one 0/1 column per feature named by its identifier,\n"
         "and code (sum of 2^i over the features that are 1, i in column order). Writes to\n"
         "standard output unless --csv is given. Several files or a folder: a first column file,\n"
         "recordings in the order of the files, computed on every core (-j).\n\n"
         "Example: mocap features ../shared/data/cmu-bvh/07/07_01.bvh --group A.lower --csv "
         "walk-lower.csv";
}

void FeaturesCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  this->AddSharedOptions(options, positional,
    [this](po::options_description& own)
    {
      own.add_options()("list", po::bool_switch(&this->List),
        "print the feature catalog and exit [Default: off]")("values",
        po::bool_switch(&this->Values),
        "write the real-valued scalar each feature thresholds (distances in file units, angles "
        "in degrees, speeds per second) instead of 0/1 [Default: off]");
    });
}

void FeaturesCommand::Validate(const po::variables_map& variables)
{
  if (!this->List && !variables.count("file"))
  {
    throw UsageError("expected a motion FILE (or --list)");
  }
  this->ValidateShared(variables, true);
}

int FeaturesCommand::Execute(std::ostream& out, std::ostream& err)
{
  if (this->List)
  {
    PrintFeatureCatalog(out);
    return 0;
  }
  const FeatureSelection selection = this->Selection.Resolve();
  const auto writeRows = [&](const Motion& motion, const FeatureMatrix* computed,
                           const FrameSpan& span, const std::string& prefix, std::ostream& stream)
  {
    if (this->Values)
    {
      WriteValuesRows(motion, selection, span, prefix, stream);
      return;
    }
    FeatureMatrix matrix;
    Diagnostics diagnostics;
    if (!computed && !ComputeFeatures(motion, selection, matrix, diagnostics))
    {
      ThrowIfErrors(diagnostics);
    }
    WriteRows(motion, computed ? *computed : matrix, span, prefix, stream);
  };
  std::unique_ptr<OutputFile> file;
  if (!this->CsvPath.empty())
  {
    file = std::make_unique<OutputFile>(this->CsvPath);
  }
  std::ostream& stream = file ? file->Stream() : out;
  long long rows = 0;
  std::string what = this->Paths.front();
  if (NamesManyMotions(this->Paths))
  {
    WriteHeader(selection, this->Values, true, stream);
    const MotionBatchReport report = RenderMotions(
      this->Paths, this->Input, this->Threads,
      [&](const Motion& motion, const std::string& path, const FrameSpan& span)
      {
        std::ostringstream text;
        writeRows(motion, nullptr, span, CsvField(path) + ',', text);
        return text.str();
      },
      stream, err);
    rows = report.Frames;
    what = Counted(static_cast<long long>(report.Written), "recording");
  }
  else
  {
    Motion motion;
    FeatureMatrix matrix;
    const FrameSpan span =
      LoadAndComputeFeatures(this->Input, this->Paths.front(), selection, motion, matrix, err);
    WriteHeader(selection, this->Values, false, stream);
    writeRows(motion, &matrix, span, std::string(), stream);
    rows = span.Last - span.First + 1;
  }
  if (file)
  {
    file->Commit();
    ReportWritten(err, this->CsvPath,
      Counted(rows, "row") + ", a row per frame, " +
        Counted(static_cast<long long>(selection.Features.size()), "feature") +
        (this->Values ? " (their scalars)" : "") + " of " + what);
  }
  return 0;
}

} // namespace apps
} // namespace mocap
