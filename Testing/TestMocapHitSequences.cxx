// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapHitSequences on real hits (squats queried among squats and kicks): one skeleton
// sequence per hit, of the hit's frames of its recording, read as indexed; the same poses as the
// reader gives for those frames; errors through vtkErrorMacro.
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMocapHitSequences.h"
#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTestErrorObserver.h"

#include "MocapTestCheck.h"

#include <iostream>
#include <string>

int TestMocapHitSequences(int, char*[])
{
  const std::string data = MOCAP_DATA_DIR;
  vtkNew<vtkMocapIndex> index;
  Check(index->AddPath((data + "/hdm05/squat1Reps").c_str()) == 1 &&
      index->AddPath((data + "/hdm05/kickLFront1Reps").c_str()) == 1,
    "index squats and kicks");
  vtkNew<vtkMocapReader> example;
  example->SetFileName((data + "/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc").c_str());
  vtkNew<vtkMocapQueryFilter> query;
  query->SetInputConnection(example->GetOutputPort());
  query->SetIndex(index);
  query->SetFeatures("A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent");
  query->SetMismatches(1);
  query->SetTop(10);
  vtkNew<vtkMocapHitSequences> sequences;
  sequences->SetInputConnection(query->GetOutputPort());
  sequences->SetIndex(index);
  sequences->SetFirstHit(2);
  sequences->SetMaximumHits(5);
  sequences->Update();
  sequences->Print(std::cout);
  vtkTable* hits = query->GetOutput();
  vtkMultiBlockDataSet* blocks = sequences->GetOutput();
  Check(blocks->GetNumberOfBlocks() == 5, "hits 3 to 7: five blocks");
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    vtkPolyData* sequence = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
    const vtkIdType row = 2 + b;
    const std::string document = hits->GetValueByName(row, "Document").ToString();
    const int first = hits->GetValueByName(row, "StartFrame").ToInt();
    const int last = hits->GetValueByName(row, "EndFrame").ToInt();
    Check(sequence != nullptr, "each block a skeleton sequence");
    if (!sequence)
    {
      continue;
    }
    const vtkIdType joints =
      sequence->GetFieldData()->GetAbstractArray("JointNames")->GetNumberOfValues();
    Check(sequence->GetNumberOfPoints() == joints * (last - first + 1), "the hit's frames");
    Check(sequence->GetPointData()->GetArray("FrameIndex")->GetTuple1(0) == first,
      "frames numbered from the recording's start");
    Check(sequence->GetFieldData()->GetArray("Rank")->GetTuple1(0) == row + 1 &&
        vtkStringArray::SafeDownCast(sequence->GetFieldData()->GetAbstractArray("Document"))
            ->GetValue(0) == document,
      "the hit's rank and document");
    const char* name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    Check(name && std::string(name).find(std::to_string(row + 1) + "  HDM_") == 0,
      "the block is named by rank and file");
    // The reader's poses of the same frames.
    vtkNew<vtkMocapReader> reader;
    reader->SetFileName(document.c_str());
    reader->SetIndex(index);
    reader->Update();
    double a[3], b3[3];
    sequence->GetPoint(joints * (last - first) + 4, a);
    reader->GetOutput()->GetPoint(joints * last + 4, b3);
    Check(a[0] == b3[0] && a[1] == b3[1] && a[2] == b3[2], "the reader's pose at the last frame");
  }

  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkMocapHitSequences> orphan;
  orphan->AddObserver(vtkCommand::ErrorEvent, observer);
  orphan->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  orphan->SetInputConnection(query->GetOutputPort());
  orphan->Update();
  Check(observer->CheckErrorMessage("expected an Index with documents") == 0, "no index: an error");
  return MocapTestResult();
}
