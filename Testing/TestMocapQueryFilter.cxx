// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapIndex and vtkMocapQueryFilter: index two HDM05 classes, save, load, query with a
// squat read by vtkMocapReader; the hits are squats, best first; errors go through vtkErrorMacro.
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTestErrorObserver.h"

#include "MocapTestCheck.h"

#include <cstdio>
#include <iostream>
#include <string>

int TestMocapQueryFilter(int argc, char* argv[])
{
  std::string temporary = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    temporary = std::string(argv[i]) == "-T" ? argv[i + 1] : temporary;
  }
  const std::string data = MOCAP_DATA_DIR;
  vtkNew<vtkMocapIndex> built;
  Check(built->AddPath((data + "/hdm05/squat1Reps").c_str()) == 1, "index squats");
  Check(built->AddPath((data + "/hdm05/kickLFront1Reps").c_str()) == 1, "index kicks");
  Check(built->GetNumberOfDocuments() == 54, "54 documents");
  Check(built->GetNumberOfGroups() == 3 && std::string(built->GetGroupName(0)) == "A.lower",
    "default groups");
  const std::string file = temporary + "/TestMocapQueryFilter.mocapidx";
  Check(built->Save(file.c_str()) == 1, "save");
  vtkNew<vtkMocapIndex> index;
  Check(index->Load(file.c_str()) == 1, "load");
  Check(index->GetNumberOfSegments(0) == built->GetNumberOfSegments(0), "same segments");
  index->Print(std::cout);
  std::remove(file.c_str());

  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((data + "/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc").c_str());
  vtkNew<vtkMocapQueryFilter> query;
  query->SetInputConnection(reader->GetOutputPort());
  query->SetIndex(index);
  query->SetFeatures("A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent");
  query->SetMismatches(1);
  query->SetTop(10);
  query->Update();
  query->Print(std::cout);
  vtkTable* hits = query->GetOutput();
  Check(hits->GetNumberOfRows() == 10, "top 10 hits");
  Check(hits->GetNumberOfColumns() == 9, "nine columns");
  int squats = 0;
  for (vtkIdType row = 0; row < hits->GetNumberOfRows(); ++row)
  {
    const std::string document = hits->GetValueByName(row, "Document").ToString();
    squats += document.find("squat1Reps") != std::string::npos ? 1 : 0;
    if (row > 0)
    {
      Check(hits->GetValueByName(row - 1, "Score").ToDouble() <=
          hits->GetValueByName(row, "Score").ToDouble(),
        "ranked by score");
    }
  }
  Check(squats >= 8, "the top hits are squats");
  Check(hits->GetValueByName(0, "Score").ToDouble() == 0.0, "the best hit matches exactly");
  const auto matched = [](vtkTable* table)
  {
    auto* names =
      vtkStringArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("MatchedFeatures"));
    return names && names->GetNumberOfValues() == 1 ? names->GetValue(0) : std::string("?");
  };
  Check(matched(hits) == "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent", "matched as given");

  // Automatic selection picks the knees and the torso of the squat by itself.
  query->SetFeatures(nullptr);
  query->AutomaticFeaturesOn();
  query->Update();
  Check(matched(query->GetOutput()) == "A.kneeLeftAngle,A.kneeRightAngle,A.torsoBent",
    "features chosen from the example");
  Check(query->GetOutput()->GetNumberOfRows() == 10, "top 10 automatic hits");

  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkMocapQueryFilter> broken;
  broken->AddObserver(vtkCommand::ErrorEvent, observer);
  broken->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  broken->SetInputConnection(reader->GetOutputPort());
  broken->Update();
  Check(observer->CheckErrorMessage("expected an Index") == 0, "missing index reported");
  observer->Clear();
  broken->SetIndex(index);
  broken->SetLastFrame(5000);
  broken->Update();
  Check(observer->CheckErrorMessage("expected example frames within 0..139") == 0,
    "frames out of range reported");
  vtkNew<vtkTest::ErrorObserver> indexObserver;
  index->AddObserver(vtkCommand::ErrorEvent, indexObserver);
  Check(index->Load((temporary + "/no-such.mocapidx").c_str()) == 0, "missing file fails");
  Check(indexObserver->CheckErrorMessage("cannot open") == 0, "missing file reported");
  return MocapTestResult();
}
