// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/SegmentCommand.h"

#include "Common/Csv.h"
#include "Common/Json.h"
#include "Common/MotionBatch.h"
#include "Common/OutputFile.h"
#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Segmentation/Segment.h"

#include <atomic>
#include <memory>
#include <ostream>
#include <sstream>

namespace mocap
{
namespace apps
{
namespace
{
// Frames and the times of those frames (frame f at f / rate s, as `mocap features` writes
// `time`), then one 0/1 column per feature, named by its identifier; first a column file when
// the rows of many recordings go together.
void WriteHeader(const std::vector<std::string>& ids, bool withFile, std::ostream& out)
{
  out << (withFile ? "file," : "") << "start,end,start_time,end_time,frames,code";
  for (const std::string& id : ids)
  {
    out << ',' << CsvField(id);
  }
  out << '\n';
}

// Each row starts with `prefix` (the file's field, or nothing).
// The segmentation of the frames of `span` (features evaluated on the whole recording), frames
// numbered as in the recording.
std::vector<Segment> SegmentsOf(const FeatureMatrix& matrix, const FrameSpan& span)
{
  std::vector<Segment> segments = SegmentCodes(std::vector<std::uint64_t>(
    matrix.Codes.begin() + span.First, matrix.Codes.begin() + span.Last + 1));
  for (Segment& segment : segments)
  {
    segment.StartFrame += span.First;
  }
  return segments;
}

void WriteSegments(const FeatureMatrix& matrix, const std::vector<Segment>& segments,
  double frameRate, const std::string& prefix, std::ostream& out)
{
  for (const Segment& segment : segments)
  {
    out << prefix << segment.StartFrame << ',' << segment.EndFrame() << ','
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
  return "mocap segment PATH... [--set A|B] [--group NAME | --features a,b,...] [--csv OUT]\n\n"
         "One CSV row per segment: start and end frame (0-based, inclusive), their times in\n"
         "seconds, frames, code, then a 0/1 column per feature, named by its identifier.\n"
         "Several files or a folder: a first column file, recordings in the order of the files,\n"
         "computed on every core (-j).\n\n"
         "Example: mocap segment ../shared/data/cmu-amc/amc/07_01-walk.amc --features "
         "A.footRightBack,A.footLeftBack";
}

void SegmentCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  this->AddSharedOptions(options, positional);
}

void SegmentCommand::Validate(const po::variables_map& variables)
{
  this->ValidateShared(variables);
}

int SegmentCommand::Execute(std::ostream& out, std::ostream& err)
{
  const FeatureSelection selection = this->Selection.Resolve();
  std::unique_ptr<OutputFile> file;
  if (!this->CsvPath.empty())
  {
    file = std::make_unique<OutputFile>(this->CsvPath);
  }
  std::ostream& stream = file ? file->Stream() : out;
  std::string what;
  if (NamesManyMotions(this->Paths))
  {
    WriteHeader(selection.Ids(), true, stream);
    std::atomic<long long> segments{ 0 };
    const MotionBatchReport report = RenderMotions(
      this->Paths, this->Input, this->Threads,
      [&](const Motion& motion, const std::string& path, const FrameSpan& span)
      {
        FeatureMatrix matrix;
        Diagnostics diagnostics;
        if (!ComputeFeatures(motion, selection, matrix, diagnostics))
        {
          ThrowIfErrors(diagnostics);
        }
        std::ostringstream text;
        const std::vector<Segment> found = SegmentsOf(matrix, span);
        segments += static_cast<long long>(found.size());
        WriteSegments(matrix, found, motion.FrameRate, CsvField(path) + ',', text);
        return text.str();
      },
      stream, err);
    what = Counted(segments.load(), "segment") + " of " + Counted(report.Frames, "frame") + " on " +
      Counted(static_cast<long long>(selection.Features.size()), "feature") + " of " +
      Counted(static_cast<long long>(report.Written), "recording");
  }
  else
  {
    Motion motion;
    FeatureMatrix matrix;
    const FrameSpan span =
      LoadAndComputeFeatures(this->Input, this->Paths.front(), selection, motion, matrix, err);
    const std::vector<Segment> segments = SegmentsOf(matrix, span);
    WriteHeader(matrix.Ids, false, stream);
    WriteSegments(matrix, segments, motion.FrameRate, std::string(), stream);
    what = Counted(static_cast<long long>(segments.size()), "segment") + " of " +
      Counted(span.Last - span.First + 1, "frame") + " on " +
      Counted(matrix.FeatureCount(), "feature") + " of " + this->Paths.front();
  }
  if (file)
  {
    file->Commit();
    ReportWritten(err, this->CsvPath, what);
  }
  return 0;
}

} // namespace apps
} // namespace mocap
