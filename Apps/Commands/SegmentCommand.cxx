// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/SegmentCommand.h"

#include "Commands/FeaturesCommand.h"
#include "Common/Csv.h"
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
void WriteSegments(
  const FeatureMatrix& matrix, const std::vector<Segment>& segments, std::ostream& out)
{
  // One 0/1 column per feature, named by its identifier, as `mocap features` writes them.
  out << "start,end,frames,code";
  for (const std::string& id : matrix.Ids)
  {
    out << ',' << CsvField(id);
  }
  out << '\n';
  for (const Segment& segment : segments)
  {
    out << segment.StartFrame << ',' << segment.EndFrame() << ',' << segment.Length << ','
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
         "One row per segment: start and end frame (0-based, inclusive), frames, code, and bits\n"
         "(one 0/1 character per feature in the order of the '# bits:' line).\n\n"
         "Example: mocap segment walk.amc --features A.footRightBack,A.footLeftBack";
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
    WriteSegments(matrix, segments, out);
    return 0;
  }
  OutputFile file(this->CsvPath);
  WriteSegments(matrix, segments, file.Stream());
  file.Commit();
  return 0;
}

} // namespace apps
} // namespace mocap
