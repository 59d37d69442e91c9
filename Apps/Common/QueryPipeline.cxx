// SPDX-License-Identifier: BSD-3-Clause
#include "Common/QueryPipeline.h"

#include "Common/ChangedRecordings.h"
#include "Common/MotionInput.h"
#include "Common/OutputFile.h"
#include "Common/QueryArguments.h"
#include "Common/VtkPipeline.h"

#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkTable.h"

#include "Index/MotionDatabase.h"

#include <ostream>
#include <string>

namespace mocap
{
namespace apps
{

QueryPipeline::QueryPipeline(
  const QueryArguments& arguments, const MotionInput& input, vtkMocapIndex* index)
  : Arguments(arguments)
  , Input(input)
{
  // An indexed example is read as it was indexed (its ASF, its roles), as the core reads it.
  ConfigureReader(this->Reader, arguments.ExampleClip().Path, input, index);
}

QueryPipeline::~QueryPipeline() = default;

long long QueryPipeline::Run(
  const MotionDatabase& database, const std::string& indexPath, std::ostream& err)
{
  this->Found = RunExampleQuery(database, this->Arguments, this->Input, err);
  vtkMocapQueryFilter::FillHitTable(database, this->Found.Result, this->Hits);
  if (!this->Arguments.HitsPath.empty())
  {
    OutputFile file(this->Arguments.HitsPath);
    WriteHitsCsv(database, this->Found.Result.Hits, file.Stream());
    file.Commit();
  }
  std::vector<std::size_t> documents;
  for (const FrameHit& hit : this->Found.Result.Hits)
  {
    documents.push_back(hit.Document);
  }
  WarnOfChangedRecordings(database, documents, indexPath, err);
  return static_cast<long long>(this->Found.Result.Hits.size());
}

std::string QueryPipeline::MatchedText() const
{
  const std::string& features = this->Found.Result.Features;
  return (features.empty() ? std::string("every feature") : features) +
    this->Arguments.ChoiceNote();
}

std::vector<vtkAlgorithm*> QueryPipeline::Watched() const
{
  return { this->Reader.Get() };
}

} // namespace apps
} // namespace mocap
