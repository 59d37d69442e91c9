// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/SegmentCommand.h"

#include "Commands/FeaturesCommand.h"
#include "Common/Csv.h"
#include "Common/Json.h"
#include "Common/OutputFile.h"
#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Segmentation/AdaptiveSegmenter.h"

#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
void WriteSegments(const FeatureMatrix& matrix, const std::vector<Segment>& segments,
  double frameRate, std::ostream& out)
{
  // Frames and the times of those frames (frame f at f / rate s, as `mocap features` writes
  // `time`), then one 0/1 column per feature, named by its identifier.
  out << "start,end,start_time,end_time,frames,code";
  for (const std::string& id : matrix.Ids)
  {
    out << ',' << CsvField(id);
  }
  out << '\n';
  for (const Segment& segment : segments)
  {
    out << segment.StartFrame << ',' << segment.EndFrame() << ','
        << FormatNumber("%.4f", segment.StartFrame / frameRate) << ','
        << FormatNumber("%.4f", segment.EndFrame() / frameRate) << ',' << segment.Length << ','
        << segment.Code;
    for (int i = 0; i < matrix.FeatureCount(); ++i)
    {
      out << (matrix.Bit(segment.StartFrame, i) ? ",1" : ",0");
    }
    out << '\n';
  }
}
}

std::string SegmentCommand::Summary() const
{
  return "adaptive segmentation: maximal runs of equal feature vectors";
}

std::string SegmentCommand::Usage() const
{
  return "mocap segment FILE [--set A|B] [--group NAME | --features a,b,...] [--csv OUT]\n\n"
         "One CSV row per segment: start and end frame (0-based, inclusive), their times in\n"
         "seconds, frames, code, then a 0/1 column per feature, named by its identifier.\n\n"
         "Example: mocap segment ../shared/data/cmu-amc/amc/07_01-walk.amc --features "
         "A.footRightBack,A.footLeftBack";
}

void SegmentCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("file", po::value(&this->Path), "the motion file (.bvh or .amc)")("csv",
    po::value(&this->CsvPath),
    "file to write (temporary name, then renamed) [Default: standard output]");
  this->Selection.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("file", 1);
}

void SegmentCommand::Validate(const po::variables_map& variables)
{
  if (!variables.count("file"))
  {
    throw UsageError("expected a motion FILE");
  }
  this->Selection.Validate();
  this->Input.Validate();
}

int SegmentCommand::Execute(std::ostream& out, std::ostream& err)
{
  Motion motion;
  FeatureMatrix matrix;
  LoadAndComputeFeatures(this->Input, this->Path, this->Selection.Resolve(), motion, matrix, err);
  const std::vector<Segment> segments = SegmentCodes(matrix.Codes);
  if (this->CsvPath.empty())
  {
    WriteSegments(matrix, segments, motion.FrameRate, out);
    return 0;
  }
  OutputFile file(this->CsvPath);
  WriteSegments(matrix, segments, motion.FrameRate, file.Stream());
  file.Commit();
  ReportWritten(err, this->CsvPath,
    Counted(static_cast<long long>(segments.size()), "segment") + " of " +
      Counted(motion.FrameCount, "frame") + " on " + Counted(matrix.FeatureCount(), "feature") +
      " of " + this->Path);
  return 0;
}

} // namespace apps
} // namespace mocap
