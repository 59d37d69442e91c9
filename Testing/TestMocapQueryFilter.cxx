// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapIndex and vtkMocapQueryFilter: index two HDM05 classes, save, load, query with a
// squat read by vtkMocapReader; the hits are squats, best first; further examples on input 1
// guide the automatic choice; errors go through vtkErrorMacro.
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
  Check(built->GetNumberOfGroups() == 5 && std::string(built->GetGroupName(0)) == "A.lower",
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
  // A default filter is `mocap query`'s default query: the features chosen from the example,
  // the hits likely relevant, the core's parameter table's defaults and ranges.
  Check(std::string(query->GetFeatures()).empty() && query->GetMinimumRelevance() == 0.5 &&
      query->GetSearches() == 5 && query->GetTop() == 20 &&
      query->GetRanking() == vtkMocapQueryFilter::TRACES &&
      query->GetParameter("rank") == "traces" && query->GetParameter("min-relevance") == "0.5",
    "the command line's defaults");
  vtkNew<vtkTest::ErrorObserver> parameterObserver;
  query->AddObserver(vtkCommand::ErrorEvent, parameterObserver);
  Check(!query->SetParameter("top", "-1") &&
      parameterObserver->CheckErrorMessage("top: expected 0 to 1000000, found -1") == 0,
    "a value out of range refused by key");
  parameterObserver->Clear();
  Check(!query->SetParameter("rank", "best") &&
      parameterObserver->CheckErrorMessage("rank: expected traces, all or chosen, found 'best'") ==
        0,
    "a spelling refused");
  parameterObserver->Clear();
  Check(!query->SetParameter("topp", "3") &&
      parameterObserver->CheckErrorMessage("expected features, mode, mismatches") == 0,
    "an unknown key refused with the keys");
  Check(query->SetParameter("rank", "all") && query->GetRanking() == vtkMocapQueryFilter::ALL &&
      query->SetParameter("mirror", "on") && query->GetMirror(),
    "parameters set by key");
  query->SetRanking(vtkMocapQueryFilter::TRACES);
  query->MirrorOff();
  query->SetInputConnection(reader->GetOutputPort());
  query->SetIndex(index);
  query->SetFeatures("A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent");
  query->SetMismatches(1);
  query->SetTop(10);
  query->SetMinimumRelevance(0); // the ten best, likely relevant or not
  query->Update();
  query->Print(std::cout);
  vtkTable* hits = query->GetOutput();
  Check(hits->GetNumberOfRows() == 10, "top 10 hits");
  Check(hits->GetNumberOfColumns() == 11, "eleven columns");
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

  // Automatic selection picks the knees of the squat by itself (given room for three features,
  // one by default), then by activity what moves next, the feet relative to the sinking root,
  // or by steadiness the torso.
  query->SetFeatures(nullptr);
  query->Update();
  Check(matched(query->GetOutput()) ==
      "A.kneeLeftAngle;A.kneeRightAngle;A.footLeftLift;A.torsoBent;A.footRightLift",
    "five searches of one feature by default");
  query->SetSearches(1);
  query->SetMaximumAutomaticFeatures(3);
  query->Update();
  Check(matched(query->GetOutput()) == "A.kneeLeftAngle,A.kneeRightAngle,A.footLeftLift",
    "features chosen from the example by activity");
  query->SetAutomaticFeatureOrder(vtkMocapQueryFilter::STEADINESS);
  query->Update();
  Check(matched(query->GetOutput()) == "A.kneeLeftAngle,A.kneeRightAngle,A.torsoBent",
    "features chosen from the example by steadiness");
  Check(query->GetOutput()->GetNumberOfRows() == 10, "top 10 automatic hits");

  // By activity, one kick alone chooses its kicking foot first; by steadiness, kicks of two
  // more actors on input 1 make the choice agree on the kicking leg, which one kick alone does
  // not single out.
  vtkNew<vtkMocapReader> kick, kickBk, kickDg;
  kick->SetFileName((data + "/hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc").c_str());
  kickBk->SetFileName((data + "/hdm05/kickLFront1Reps/HDM_bk_kickLFront1Reps_007_120.amc").c_str());
  kickDg->SetFileName((data + "/hdm05/kickLFront1Reps/HDM_dg_kickLFront1Reps_013_120.amc").c_str());
  vtkNew<vtkMocapQueryFilter> kicks;
  kicks->SetInputConnection(kick->GetOutputPort());
  kicks->SetIndex(index);
  kicks->SetSearches(1);
  kicks->SetMaximumAutomaticFeatures(3);
  kicks->Update();
  Check(matched(kicks->GetOutput()).rfind("A.footLeftLift,", 0) == 0,
    ("one kick by activity: the kicking foot, chose " + matched(kicks->GetOutput())).c_str());
  kicks->SetAutomaticFeatureOrder(vtkMocapQueryFilter::STEADINESS);
  kicks->Update();
  const std::string alone = matched(kicks->GetOutput());
  Check(alone.find("A.footLeftLift") == std::string::npos, "one kick: not the kicking leg");
  kicks->AddMoreExampleConnection(kickBk->GetOutputPort());
  kicks->AddMoreExampleConnection(kickDg->GetOutputPort());
  kicks->Update();
  const std::string together = matched(kicks->GetOutput());
  Check(together.find("A.footLeftLift") != std::string::npos &&
      together.find("A.kneeLeftAngle") != std::string::npos,
    ("three kicks: the kicking leg, chose " + together).c_str());
  Check(kicks->GetNumberOfInputConnections(1) == 2, "two further examples");
  // Mirrored, a kick also matches on the other leg; hits of the mirrored example are marked.
  vtkNew<vtkMocapQueryFilter> eitherLeg;
  eitherLeg->SetInputConnection(kick->GetOutputPort());
  eitherLeg->SetIndex(index);
  eitherLeg->MirrorOn();
  eitherLeg->SetTop(0);
  eitherLeg->SetMinimumRelevance(0); // every candidate of both legs
  eitherLeg->Update();
  int mirroredHits = 0;
  for (vtkIdType row = 0; row < eitherLeg->GetOutput()->GetNumberOfRows(); ++row)
  {
    mirroredHits += eitherLeg->GetOutput()->GetValueByName(row, "Mirrored").ToInt();
  }
  Check(mirroredHits > 0, "mirrored hits marked");
  eitherLeg->Print(std::cout);
  kicks->Print(std::cout);

  vtkNew<vtkTest::ErrorObserver> kickObserver;
  kicks->AddObserver(vtkCommand::ErrorEvent, kickObserver);
  kicks->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, kickObserver);
  kicks->SetMoreExampleFrames(1, 0, 5000);
  Check(kicks->GetMoreExampleFirstFrame(1) == 0 && kicks->GetMoreExampleLastFrame(1) == 5000 &&
      kicks->GetMoreExampleLastFrame(0) == -1,
    "frames per further example");
  kicks->Update();
  Check(kickObserver->CheckErrorMessage("expected example frames within 0..") == 0,
    "a further example's frames out of range reported");
  kickObserver->Clear();
  kicks->SetMoreExampleFrames(1, 0, -1);
  kicks->SetFeatures("A.lower");
  kicks->Update();
  Check(kickObserver->CheckErrorMessage("Features: expected none with further examples") == 0,
    "further examples without the automatic choice reported");
  kickObserver->Clear();
  kicks->SetFeatures(nullptr);
  kicks->SetInputConnection(1, nullptr);
  kicks->Update();
  Check(kicks->GetNumberOfInputConnections(1) == 0 && kicks->GetOutput()->GetNumberOfRows() > 0,
    "further examples removed");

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
