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
#include "Query/QueryByExample.h"
#include "Query/QueryParameters.h"

class vtkMocapQueryFilter::vtkInternals
{
public:
  // The query as the core runs it; its defaults are `mocap query`'s (QueryParameters.h).
  mocap::QueryOptions Options;
  // FixedPositions as set, parsed by the table when the filter runs.
  std::string FixedPositions;
};

vtkStandardNewMacro(vtkMocapQueryFilter);
vtkCxxSetObjectMacro(vtkMocapQueryFilter, Index, vtkMocapIndex);

// A property over a member of the core's QueryOptions (`Cast` from the property's type).
#define vtkMocapQueryProperty(Name, Type, Member, Cast)                                            \
  void vtkMocapQueryFilter::Set##Name(Type value)                                                  \
  {                                                                                                \
    const auto stored = Cast(value);                                                               \
    if (this->Internals->Options.Member != stored)                                                 \
    {                                                                                              \
      this->Internals->Options.Member = stored;                                                    \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  Type vtkMocapQueryFilter::Get##Name()                                                            \
  {                                                                                                \
    return static_cast<Type>(this->Internals->Options.Member);                                     \
  }

namespace
{
template <typename T>
T Same(T value)
{
  return value;
}
mocap::QueryMode AsMode(int mode)
{
  return static_cast<mocap::QueryMode>(mode);
}
mocap::QueryRanking AsRanking(int ranking)
{
  return static_cast<mocap::QueryRanking>(ranking);
}
mocap::FeatureOrder AsOrder(int order)
{
  return static_cast<mocap::FeatureOrder>(order);
}
}

vtkMocapQueryProperty(MaximumAutomaticFeatures, int, Choice.MaximumFeatures, Same);
vtkMocapQueryProperty(Searches, int, Searches, Same);
vtkMocapQueryProperty(Ranking, int, Ranking, AsRanking);
vtkMocapQueryProperty(ActivityWeighting, double, ActivityWeighting, Same);
vtkMocapQueryProperty(VariationWeighting, double, VariationWeighting, Same);
vtkMocapQueryProperty(AutomaticFeatureOrder, int, Choice.Order, AsOrder);
vtkMocapQueryProperty(Mirror, bool, Mirror, Same);
vtkMocapQueryProperty(LengthPenalty, double, LengthPenalty, Same);
vtkMocapQueryProperty(Mode, int, Mode, AsMode);
vtkMocapQueryProperty(Mismatches, int, Mismatches, Same);
vtkMocapQueryProperty(RefuseExcessMismatches, bool, RefuseExcessMismatches, Same);
vtkMocapQueryProperty(Top, int, Top, Same);
vtkMocapQueryProperty(MinimumRelevance, double, MinimumRelevance, Same);

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::SetFeatures(const char* features)
{
  const std::string text = features ? features : "";
  if (this->Internals->Options.Features != text)
  {
    this->Internals->Options.Features = text;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkMocapQueryFilter::GetFeatures()
{
  return this->Internals->Options.Features.c_str();
}

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::SetFixedPositions(const char* positions)
{
  const std::string text = positions ? positions : "";
  if (this->Internals->FixedPositions != text)
  {
    this->Internals->FixedPositions = text;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkMocapQueryFilter::GetFixedPositions()
{
  return this->Internals->FixedPositions.c_str();
}

//------------------------------------------------------------------------------
bool vtkMocapQueryFilter::SetParameter(const char* key, const char* value)
{
  mocap::Diagnostics diagnostics;
  const std::string name = key ? key : "";
  const std::string text = value ? value : "";
  bool changed = false;
  if (!mocap::SetParameterChanged(mocap::QueryParameters(), this->Internals->Options, name, text,
        mocap::ParameterSpelling::Key, changed, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return false;
  }
  if (name == "fixed-positions")
  {
    this->SetFixedPositions(text.c_str()); // kept as text, parsed again when the filter runs
  }
  else if (changed)
  {
    this->Modified();
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkMocapQueryFilter::GetParameter(const char* key)
{
  const std::string name = key ? key : "";
  if (name == "fixed-positions")
  {
    return this->Internals->FixedPositions;
  }
  const auto* entry =
    mocap::FindParameter(mocap::QueryParameters(), name, mocap::ParameterSpelling::Key);
  return entry ? entry->Get(this->Internals->Options) : std::string();
}

//------------------------------------------------------------------------------
vtkMocapQueryFilter::vtkMocapQueryFilter()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkMocapQueryFilter::~vtkMocapQueryFilter()
{
  this->SetIndex(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Index: " << this->Index << "\n";
  os << indent << "FirstFrame: " << this->FirstFrame << "\n";
  os << indent << "LastFrame: " << this->LastFrame << "\n";
  // Every query parameter, by its property name, as the command line spells its value.
  for (const auto& entry : mocap::QueryParameters())
  {
    const std::string value = this->GetParameter(entry.Key.c_str());
    os << indent << entry.Property << ": "
       << (value.empty() ? "(" + entry.EmptyDefault + ")" : value) << "\n";
  }
  os << indent << "RefuseExcessMismatches: " << (this->GetRefuseExcessMismatches() ? "On" : "Off")
     << "\n";
  os << indent << "MoreExamples: " << this->GetNumberOfInputConnections(1) << "\n";
  for (int e = 0; e < this->GetNumberOfInputConnections(1); ++e)
  {
    os << indent.GetNextIndent() << "Frames of " << e << ": " << this->GetMoreExampleFirstFrame(e)
       << ", " << this->GetMoreExampleLastFrame(e) << "\n";
  }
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
  mocap::QueryOptions options = this->Internals->Options;
  if (!mocap::SetParameter(mocap::QueryParameters(), options, "FixedPositions",
        this->Internals->FixedPositions, mocap::ParameterSpelling::Property, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  const int moreCount = inputVector[1]->GetNumberOfInformationObjects();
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
  FillHitTable(*database, result, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMocapQueryFilter::FillHitTable(
  const mocap::MotionDatabase& database, const mocap::QueryResult& result, vtkTable* output)
{
  output->Initialize();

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
    const mocap::IndexedDocument& doc = database.Documents[hit.Document];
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
}
