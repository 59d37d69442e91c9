// SPDX-License-Identifier: BSD-3-Clause
#include "Common/QueryPipeline.h"

#include "Common/ChangedRecordings.h"
#include "Common/Command.h"
#include "Common/ExampleCut.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"
#include "Common/VtkPipeline.h"

#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkMocapTimeSteps.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include "Index/MotionDatabase.h"
#include "Query/QueryParameters.h"

#include <ostream>
#include <string>

namespace mocap
{
namespace apps
{
namespace
{
// The frame rate of the recording a reader reads (read now; the pipeline reuses the output),
// for example cuts in seconds.
double RecordingRate(vtkMocapReader* reader, std::ostream& err)
{
  UpdatePipeline(reader, { reader }, err);
  vtkIdType frames = 0;
  double rate = 0;
  if (!vtkMocapTimeSteps::FramesOf(reader->GetOutput(), frames, rate))
  {
    throw CommandError(
      std::string(reader->GetFileName()) + ": expected a frame rate, found none", QueryErrorExit);
  }
  return rate;
}
}

QueryPipeline::QueryPipeline(const QueryArguments& arguments, const MotionInput& input,
  vtkMocapIndex* index, std::ostream& err)
{
  // An indexed example is read as it was indexed (its ASF, its roles).
  vtkMocapReader* reader = this->Reader;
  vtkMocapQueryFilter* query = this->Query;
  const ExampleCut cut = arguments.ExampleClip();
  ConfigureReader(reader, cut.Path, input, index);
  cut.Frames(cut.InSeconds() ? RecordingRate(reader, err) : 0, this->First, this->Last);
  query->SetInputConnection(reader->GetOutputPort());
  query->SetIndex(index);
  query->SetFirstFrame(this->First);
  query->SetLastFrame(this->Last);
  // Every parameter by its key, as the command line gave it: the filter reads the same table.
  for (const Parameter<QueryOptions>& entry : QueryParameters())
  {
    query->SetParameter(entry.Key.c_str(), arguments.Text(entry.Key).c_str());
  }
  query->RefuseExcessMismatchesOn();
  for (const std::string& more : arguments.MoreExamples)
  {
    const ExampleCut moreCut = QueryArguments::Clip(more, "--also");
    this->MoreReaders.push_back(vtkSmartPointer<vtkMocapReader>::New());
    ConfigureReader(this->MoreReaders.back(), moreCut.Path, input, index);
    int moreFirst = 0, moreLast = -1;
    moreCut.Frames(
      moreCut.InSeconds() ? RecordingRate(this->MoreReaders.back(), err) : 0, moreFirst, moreLast);
    query->AddMoreExampleConnection(this->MoreReaders.back()->GetOutputPort());
    query->SetMoreExampleFrames(
      static_cast<int>(this->MoreReaders.size()) - 1, moreFirst, moreLast);
  }
}

QueryPipeline::~QueryPipeline() = default;

long long QueryPipeline::Run(
  const MotionDatabase& database, const std::string& indexPath, std::ostream& err)
{
  UpdatePipeline(this->Query, this->Watched(), err);
  vtkTable* hits = this->Query->GetOutput();
  std::vector<std::size_t> documents;
  for (vtkIdType row = 0; row < hits->GetNumberOfRows(); ++row)
  {
    const int d = database.FindDocument(hits->GetValueByName(row, "Document").ToString());
    if (d >= 0)
    {
      documents.push_back(static_cast<std::size_t>(d));
    }
  }
  WarnOfChangedRecordings(database, documents, indexPath, err);
  return hits->GetNumberOfRows();
}

std::vector<vtkAlgorithm*> QueryPipeline::Watched() const
{
  std::vector<vtkAlgorithm*> watched = { this->Reader.Get(), this->Query.Get() };
  for (const auto& more : this->MoreReaders)
  {
    watched.push_back(more);
  }
  return watched;
}

} // namespace apps
} // namespace mocap
