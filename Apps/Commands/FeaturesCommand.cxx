// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/FeaturesCommand.h"

#include "Common/Csv.h"
#include "Common/OutputFile.h"
#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"

#include <cstdio>
#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
// The real-valued scalars each feature thresholds, one column per feature.
void WriteValuesCsv(const Motion& motion, const FeatureSelection& selection, std::ostream& out)
{
  std::vector<std::vector<double>> columns;
  out << "frame,time";
  for (const FeatureDefinition* feature : selection.Features)
  {
    out << ',' << CsvField(feature->Id);
    columns.push_back(FeatureScalar(motion, *feature, selection.Variant));
  }
  out << '\n';
  char value[48];
  for (int t = 0; t < motion.FrameCount; ++t)
  {
    std::snprintf(value, sizeof(value), "%d,%.6f", t, t / motion.FrameRate);
    out << value;
    for (const std::vector<double>& column : columns)
    {
      // + 0.0 turns -0 into 0: a scalar of exactly zero reads "0", not "-0".
      std::snprintf(value, sizeof(value), ",%.6g", column[t] + 0.0);
      out << value;
    }
    out << '\n';
  }
}

void WriteCsv(const Motion& motion, const FeatureMatrix& matrix, std::ostream& out)
{
  out << "frame,time";
  for (const std::string& id : matrix.Ids)
  {
    out << ',' << CsvField(id);
  }
  out << ",code\n";
  std::string line;
  char time[32];
  for (int t = 0; t < matrix.FrameCount; ++t)
  {
    std::snprintf(time, sizeof(time), "%.6f", t / motion.FrameRate);
    line = std::to_string(t) + ',' + time;
    for (int i = 0; i < matrix.FeatureCount(); ++i)
    {
      line += matrix.Bit(t, i) ? ",1" : ",0";
    }
    line += ',' + std::to_string(matrix.Codes[t]) + '\n';
    out << line;
  }
}
}

void LoadAndComputeFeatures(const MotionInput& input, const std::string& path,
  const FeatureSelection& selection, Motion& motion, FeatureMatrix& matrix, std::ostream& err)
{
  Diagnostics diagnostics;
  LoadOptions options;
  if (input.MakeLoadOptions(path, options, diagnostics) && LoadMotion(options, motion, diagnostics))
  {
    ComputeFeatures(motion, selection, matrix, diagnostics);
  }
  PrintWarnings(diagnostics, err);
  ThrowIfErrors(diagnostics);
}

std::string FeaturesCommand::Summary() const
{
  return "boolean relational features of every frame as CSV";
}

std::string FeaturesCommand::Usage() const
{
  return "mocap features FILE [--set A|B] [--group NAME | --features a,b,...] [--csv OUT]\n"
         "       mocap features --list\n\n"
         "Columns: frame (0-based), time (s), one 0/1 column per feature named by its identifier,\n"
         "and code (sum of 2^i over the features that are 1, i in column order). Writes to\n"
         "standard output unless --csv is given.\n\n"
         "Example: mocap features ../shared/data/cmu-bvh/07/07_01.bvh --group A.lower --csv "
         "walk-lower.csv";
}

void FeaturesCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("file", po::value(&this->Path), "the motion file (.bvh or .amc)")("csv",
    po::value(&this->CsvPath),
    "CSV file to write (temporary name, then renamed) [Default: standard output]")("list",
    po::bool_switch(&this->List),
    "print the feature catalog and exit [Default: off]")("values", po::bool_switch(&this->Values),
    "write the real-valued scalar each feature thresholds (distances in file units, angles in "
    "degrees, speeds per second) instead of 0/1 [Default: off]");
  this->Selection.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("file", 1);
}

void FeaturesCommand::Validate(const po::variables_map& variables)
{
  if (!this->List && !variables.count("file"))
  {
    throw UsageError("expected a motion FILE (or --list)");
  }
  this->Selection.Validate();
  this->Input.Validate();
}

int FeaturesCommand::Execute(std::ostream& out, std::ostream& err)
{
  if (this->List)
  {
    PrintFeatureCatalog(out);
    return 0;
  }
  Motion motion;
  FeatureMatrix matrix;
  const FeatureSelection selection = this->Selection.Resolve();
  LoadAndComputeFeatures(this->Input, this->Path, selection, motion, matrix, err);
  const auto write = [&](std::ostream& stream)
  {
    if (this->Values)
    {
      WriteValuesCsv(motion, selection, stream);
    }
    else
    {
      WriteCsv(motion, matrix, stream);
    }
  };
  if (this->CsvPath.empty())
  {
    write(out);
    return 0;
  }
  OutputFile file(this->CsvPath);
  write(file.Stream());
  file.Commit();
  ReportWritten(err, this->CsvPath,
    Counted(motion.FrameCount, "row") + ", a row per frame, " +
      Counted(static_cast<long long>(selection.Features.size()), "feature") +
      (this->Values ? " (their scalars)" : "") + " of " + this->Path);
  return 0;
}

} // namespace apps
} // namespace mocap
