/*=========================================================================

  Program:   mocap
  Module:    vtkMocapQueryFilter.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapQueryFilter.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMocapIndex.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapTimeSteps.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "Core/Motion.h"
#include "Query/QueryEngine.h"

vtkStandardNewMacro(vtkMocapQueryFilter);
vtkCxxSetObjectMacro(vtkMocapQueryFilter, Index, vtkMocapIndex);

//------------------------------------------------------------------------------
vtkMocapQueryFilter::vtkMocapQueryFilter()
  : Searches(mocap::DefaultSearches)
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkMocapQueryFilter::~vtkMocapQueryFilter()
{
  this->SetIndex(nullptr);
  this->SetFeatures(nullptr);
  this->SetFixedPositions(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Index: " << this->Index << "\n";
  os << indent << "FirstFrame: " << this->FirstFrame << "\n";
  os << indent << "LastFrame: " << this->LastFrame << "\n";
  os << indent << "Features: " << (this->Features ? this->Features : "(all)") << "\n";
  os << indent << "AutomaticFeatures: " << (this->AutomaticFeatures ? "On" : "Off") << "\n";
  os << indent << "MaximumAutomaticFeatures: " << this->MaximumAutomaticFeatures << "\n";
  os << indent << "Searches: " << this->Searches << "\n";
  os << indent << "MinimumRelevance: " << this->MinimumRelevance << "\n";
  os << indent << "RankOnAllFeatures: " << (this->RankOnAllFeatures ? "On" : "Off") << "\n";
  os << indent << "RankOnTraces: " << (this->RankOnTraces ? "On" : "Off") << "\n";
  os << indent << "ActivityWeighting: " << this->ActivityWeighting << "\n";
  os << indent << "VariationWeighting: " << this->VariationWeighting << "\n";
  os << indent << "LengthPenalty: " << this->LengthPenalty << "\n";
  os << indent << "Mirror: " << (this->Mirror ? "On" : "Off") << "\n";
  os << indent << "AutomaticFeatureOrder: "
     << (this->AutomaticFeatureOrder == STEADINESS ? "STEADINESS" : "ACTIVITY") << "\n";
  os << indent << "MoreExamples: " << this->GetNumberOfInputConnections(1) << "\n";
  for (int e = 0; e < this->GetNumberOfInputConnections(1); ++e)
  {
    os << indent.GetNextIndent() << "Frames of " << e << ": " << this->GetMoreExampleFirstFrame(e)
       << ", " << this->GetMoreExampleLastFrame(e) << "\n";
  }
  os << indent << "Mode: "
     << (this->Mode == EXACT      ? "EXACT"
            : this->Mode == FUZZY ? "FUZZY"
                                  : "ADAPTIVE")
     << "\n";
  os << indent << "Mismatches: " << this->Mismatches << "\n";
  os << indent << "RefuseExcessMismatches: " << (this->RefuseExcessMismatches ? "On" : "Off")
     << "\n";
  os << indent << "FixedPositions: " << (this->FixedPositions ? this->FixedPositions : "(none)")
     << "\n";
  os << indent << "Top: " << this->Top << "\n";
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMocapQueryFilter::GetMTime()
{
  const vtkMTimeType mine = this->Superclass::GetMTime();
  return this->Index ? std::max(mine, this->Index->GetMTime()) : mine;
}

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::AddMoreExampleConnection(vtkAlgorithmOutput* output)
{
  this->AddInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::SetMoreExampleFrames(int connection, int first, int last)
{
  if (connection < 0)
  {
    vtkErrorMacro(<< "expected a further example's connection index >= 0, found " << connection);
    return;
  }
  if (static_cast<std::size_t>(connection) >= this->MoreExampleFrames.size())
  {
    this->MoreExampleFrames.resize(connection + 1, { 0, -1 });
  }
  if (this->MoreExampleFrames[connection] != std::make_pair(first, last))
  {
    this->MoreExampleFrames[connection] = { first, last };
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMocapQueryFilter::GetMoreExampleFirstFrame(int connection) const
{
  return connection >= 0 && static_cast<std::size_t>(connection) < this->MoreExampleFrames.size()
    ? this->MoreExampleFrames[connection].first
    : 0;
}

//------------------------------------------------------------------------------
int vtkMocapQueryFilter::GetMoreExampleLastFrame(int connection) const
{
  return connection >= 0 && static_cast<std::size_t>(connection) < this->MoreExampleFrames.size()
    ? this->MoreExampleFrames[connection].second
    : -1;
}

//------------------------------------------------------------------------------
int vtkMocapQueryFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapQueryFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::UnpublishAll(outputVector); // the same at every time
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapQueryFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkMocapTimeSteps::RequestWholeSequences(inputVector, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapQueryFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::ReleaseWholeSequences(inputVector, 1);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  const mocap::MotionDatabase* database = this->Index ? this->Index->GetDatabase() : nullptr;
  if (!database)
  {
    vtkErrorMacro(<< "expected an Index with documents (vtkMocapIndex::AddPath or Load)");
    return 0;
  }
  mocap::Diagnostics diagnostics;
  mocap::Motion example;
  mocap::QueryOptions options;
  options.Mode = this->Mode == EXACT ? mocap::QueryMode::Exact
    : this->Mode == FUZZY            ? mocap::QueryMode::Fuzzy
                                     : mocap::QueryMode::Adaptive;
  options.Features = this->Features ? this->Features : "";
  options.AutomaticFeatures = this->AutomaticFeatures;
  options.Choice.MaximumFeatures = this->MaximumAutomaticFeatures;
  options.Searches = this->Searches;
  options.MinimumRelevance = this->MinimumRelevance;
  options.ActivityWeighting = this->ActivityWeighting;
  options.VariationWeighting = this->VariationWeighting;
  options.Ranking = !this->RankOnAllFeatures ? mocap::QueryRanking::ChosenFeatures
    : this->RankOnTraces                     ? mocap::QueryRanking::Traces
                                             : mocap::QueryRanking::AllFeatures;
  options.LengthPenalty = this->LengthPenalty;
  options.Mirror = this->Mirror;
  options.Choice.Order = this->AutomaticFeatureOrder == STEADINESS ? mocap::FeatureOrder::Steadiness
                                                                   : mocap::FeatureOrder::Activity;
  options.Mismatches = this->Mismatches;
  options.RefuseExcessMismatches = this->RefuseExcessMismatches;
  options.Top = this->Top;
  if (!mocap::ParseFixedPositions(
        this->FixedPositions ? this->FixedPositions : "", options.FixedPositions, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  const int moreCount = inputVector[1]->GetNumberOfInformationObjects();
  if (moreCount > 0 && !this->AutomaticFeatures)
  {
    vtkErrorMacro(<< "expected AutomaticFeatures on with further examples on input 1 (they only "
                     "guide the automatic feature choice), found it off");
    return 0;
  }
  std::vector<mocap::Motion> more(moreCount);
  for (int e = 0; e < moreCount; ++e)
  {
    if (!vtkMocapPolyData::ToMotion(vtkPolyData::GetData(inputVector[1], e), more[e], diagnostics))
    {
      vtkErrorMacro(<< "further example " << e << ": " << diagnostics.FirstError());
      return 0;
    }
    options.MoreExamples.push_back(
      { &more[e], this->GetMoreExampleFirstFrame(e), this->GetMoreExampleLastFrame(e) });
  }
  mocap::QueryResult result;
  this->UpdateProgress(0.0);
  if (!vtkMocapPolyData::ToMotion(input, example, diagnostics) ||
    !mocap::RunQuery(
      *database, example, this->FirstFrame, this->LastFrame, options, result, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  this->UpdateProgress(0.9);

  vtkNew<vtkIntArray> rank, start, end, segments, mismatches, mirrored;
  vtkNew<vtkStringArray> document;
  vtkNew<vtkDoubleArray> startTime, endTime, score, relevance;
  rank->SetName("Rank");
  document->SetName("Document");
  start->SetName("StartFrame");
  end->SetName("EndFrame");
  startTime->SetName("StartTime");
  endTime->SetName("EndTime");
  segments->SetName("Segments");
  mismatches->SetName("Mismatches");
  score->SetName("Score");
  relevance->SetName("Relevance");
  mirrored->SetName("Mirrored");
  for (std::size_t r = 0; r < result.Hits.size(); ++r)
  {
    const mocap::FrameHit& hit = result.Hits[r];
    const mocap::IndexedDocument& doc = database->Documents[hit.Document];
    rank->InsertNextValue(static_cast<int>(r + 1));
    document->InsertNextValue(doc.Path);
    start->InsertNextValue(hit.StartFrame);
    end->InsertNextValue(hit.EndFrame);
    startTime->InsertNextValue(hit.StartFrame / doc.FrameRate);
    endTime->InsertNextValue(hit.EndFrame / doc.FrameRate);
    segments->InsertNextValue(hit.Segments);
    mismatches->InsertNextValue(hit.Mismatches);
    score->InsertNextValue(hit.Score);
    relevance->InsertNextValue(hit.Relevance);
    mirrored->InsertNextValue(hit.Mirrored ? 1 : 0);
  }
  for (vtkAbstractArray* column : { static_cast<vtkAbstractArray*>(rank),
         static_cast<vtkAbstractArray*>(document), static_cast<vtkAbstractArray*>(start),
         static_cast<vtkAbstractArray*>(end), static_cast<vtkAbstractArray*>(startTime),
         static_cast<vtkAbstractArray*>(endTime), static_cast<vtkAbstractArray*>(segments),
         static_cast<vtkAbstractArray*>(mismatches), static_cast<vtkAbstractArray*>(score),
         static_cast<vtkAbstractArray*>(relevance), static_cast<vtkAbstractArray*>(mirrored) })
  {
    output->AddColumn(column);
  }
  vtkNew<vtkStringArray> matched;
  matched->SetName("MatchedFeatures");
  matched->InsertNextValue(result.Features);
  vtkNew<vtkIntArray> matchedMismatches;
  matchedMismatches->SetName("MatchedMismatches");
  matchedMismatches->InsertNextValue(result.Mismatches);
  output->GetFieldData()->AddArray(matched);
  output->GetFieldData()->AddArray(matchedMismatches);
  this->UpdateProgress(1.0);
  return 1;
}
