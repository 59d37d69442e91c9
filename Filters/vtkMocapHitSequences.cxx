/*=========================================================================

  Program:   mocap
  Module:    vtkMocapHitSequences.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapHitSequences.h"

#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMocapIndex.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapTimeSteps.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "Core/Diagnostics.h"
#include "Core/Motion.h"
#include "Index/MotionDatabase.h"
#include "Readers/MotionLoader.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

vtkStandardNewMacro(vtkMocapHitSequences);
vtkCxxSetObjectMacro(vtkMocapHitSequences, Index, vtkMocapIndex);

//------------------------------------------------------------------------------
vtkMocapHitSequences::vtkMocapHitSequences() = default;

//------------------------------------------------------------------------------
vtkMocapHitSequences::~vtkMocapHitSequences()
{
  this->SetIndex(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapHitSequences::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Index: " << this->Index << "\n";
  os << indent << "FirstHit: " << this->FirstHit << "\n";
  os << indent << "MaximumHits: " << this->MaximumHits << "\n";
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMocapHitSequences::GetMTime()
{
  const vtkMTimeType mine = this->Superclass::GetMTime();
  return this->Index ? std::max(mine, this->Index->GetMTime()) : mine;
}

//------------------------------------------------------------------------------
int vtkMocapHitSequences::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMocapHitSequences::ReadHits(vtkMocapIndex* index, vtkTable* hits, vtkIdType first,
  vtkIdType count, std::vector<Hit>& read, mocap::Diagnostics& diagnostics,
  const std::function<void(double)>& progress)
{
  const mocap::MotionDatabase* database = index ? index->GetDatabase() : nullptr;
  if (!database)
  {
    diagnostics.Expected("hits", 0, "an Index with documents (the one the hits come from)", "none");
    return false;
  }
  if (!hits || !hits->GetColumnByName("Document") || !hits->GetColumnByName("StartFrame") ||
    !hits->GetColumnByName("EndFrame"))
  {
    diagnostics.Expected("hits", 0,
      "a hit table (vtkMocapQueryFilter's output: Document, StartFrame, EndFrame, Rank, Score)",
      "other columns");
    return false;
  }
  std::map<std::string, std::shared_ptr<const mocap::Motion>> documents;
  const vtkIdType end = std::min<vtkIdType>(hits->GetNumberOfRows(), first + count);
  for (vtkIdType row = first; row < end; ++row)
  {
    Hit hit;
    hit.Document = hits->GetValueByName(row, "Document").ToString();
    auto found = documents.find(hit.Document);
    if (found == documents.end())
    {
      // Read as indexed: its ASF and the roles it was indexed with.
      const int d = database->FindDocument(hit.Document);
      mocap::LoadOptions options;
      options.Path = hit.Document;
      if (d >= 0)
      {
        if (!database->Documents.Check(d, diagnostics))
        {
          return false;
        }
        options = mocap::DocumentLoadOptions(database->Documents[d]);
      }
      auto motion = std::make_shared<mocap::Motion>();
      if (!mocap::LoadMotion(options, *motion, diagnostics))
      {
        return false;
      }
      found = documents.emplace(hit.Document, std::move(motion)).first;
    }
    hit.Motion = found->second;
    hit.Rank = hits->GetColumnByName("Rank") ? hits->GetValueByName(row, "Rank").ToInt()
                                             : static_cast<int>(row + 1);
    hit.Score = hits->GetColumnByName("Score") ? hits->GetValueByName(row, "Score").ToDouble() : 0;
    hit.Last = std::min(hits->GetValueByName(row, "EndFrame").ToInt(), hit.Motion->FrameCount - 1);
    hit.First = std::clamp(hits->GetValueByName(row, "StartFrame").ToInt(), 0, hit.Last);
    char label[512];
    std::snprintf(label, sizeof(label), "%d  %s  frames %d-%d  score %.4f", hit.Rank,
      std::filesystem::path(hit.Document).filename().string().c_str(),
      hits->GetValueByName(row, "StartFrame").ToInt(),
      hits->GetValueByName(row, "EndFrame").ToInt(), hit.Score);
    hit.Label = label;
    read.push_back(std::move(hit));
    if (progress)
    {
      progress(static_cast<double>(row - first + 1) / static_cast<double>(end - first));
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkMocapHitSequences::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* hits = vtkTable::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  std::vector<Hit> read;
  mocap::Diagnostics diagnostics;
  if (!vtkMocapHitSequences::ReadHits(this->Index, hits, this->FirstHit, this->MaximumHits, read,
        diagnostics, [this](double done) { this->UpdateProgress(0.9 * done); }))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  output->SetNumberOfBlocks(static_cast<unsigned int>(read.size()));
  for (std::size_t b = 0; b < read.size(); ++b)
  {
    const Hit& hit = read[b];
    vtkNew<vtkPolyData> sequence;
    vtkMocapPolyData::FromMotion(*hit.Motion, sequence, hit.First, hit.Last);
    vtkNew<vtkIntArray> rank;
    rank->SetName("Rank");
    rank->InsertNextValue(hit.Rank);
    vtkNew<vtkDoubleArray> score;
    score->SetName("Score");
    score->InsertNextValue(hit.Score);
    vtkNew<vtkStringArray> document;
    document->SetName("Document");
    document->InsertNextValue(hit.Document);
    sequence->GetFieldData()->AddArray(rank);
    sequence->GetFieldData()->AddArray(score);
    sequence->GetFieldData()->AddArray(document);
    output->SetBlock(static_cast<unsigned int>(b), sequence);
    output->GetMetaData(static_cast<unsigned int>(b))
      ->Set(vtkCompositeDataSet::NAME(), hit.Label.c_str());
  }
  this->UpdateProgress(1.0);
  return 1;
}
