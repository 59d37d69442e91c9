// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapFeatureFilter and vtkMocapSegmentationFilter on a real squat: per-point feature arrays
// and the per-frame table agree with the core, segments tile every joint's trajectory, and bad
// feature names or inputs are reported through vtkErrorMacro.
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapReader.h"
#include "vtkMocapSegmentationFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkTestErrorObserver.h"

#include "MocapTestCheck.h"

#include "Features/RelationalFeatures.h"
#include "Readers/MotionLoader.h"
#include "Segmentation/Segment.h"

#include <iostream>
#include <string>

int TestMocapFeatureFilter(int, char*[])
{
  const std::string path =
    std::string(MOCAP_DATA_DIR) + "/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputConnection(reader->GetOutputPort());
  features->SetFeatureGroup("A.lower");
  vtkNew<vtkMocapSegmentationFilter> segmentation;
  segmentation->SetInputConnection(features->GetOutputPort());
  segmentation->Update();
  features->Print(std::cout);
  segmentation->Print(std::cout);

  // The core's answer for the same file.
  mocap::LoadOptions options;
  options.Path = path;
  mocap::Motion motion;
  mocap::Diagnostics diagnostics;
  mocap::FeatureSelection selection;
  mocap::FeatureMatrix matrix;
  Check(mocap::LoadMotion(options, motion, diagnostics) &&
      mocap::ParseFeatureSelection("A.lower", 'A', selection, diagnostics) &&
      mocap::ComputeFeatures(motion, selection, matrix, diagnostics),
    "core computes the same features");
  const std::vector<mocap::Segment> segments = mocap::SegmentCodes(matrix.Codes);

  vtkPolyData* featured = features->GetOutput();
  vtkTable* frames = features->GetFrameTable();
  const vtkIdType joints = motion.JointCount();
  Check(frames->GetNumberOfRows() == motion.FrameCount, "one table row per frame");
  Check(frames->GetNumberOfColumns() == 2 + 11 + 1, "Frame, Time, 11 features, FeatureCode");
  vtkDataArray* code = featured->GetPointData()->GetArray("FeatureCode");
  vtkDataArray* knee = featured->GetPointData()->GetArray("A.kneeRightAngle");
  Check(code && knee, "point arrays FeatureCode and A.kneeRightAngle");
  int kneeFrames = 0;
  for (int t = 0; code && knee && t < motion.FrameCount; ++t)
  {
    const vtkIdType id = t * joints + 5;
    Check(code->GetTuple1(id) == static_cast<double>(matrix.Codes[t]), "codes match the core");
    Check(knee->GetTuple1(id) == matrix.Bit(t, 6), "knee bits match the core");
    Check(frames->GetValueByName(t, "A.kneeRightAngle").ToInt() == matrix.Bit(t, 6),
      "table bits match the core");
    kneeFrames += matrix.Bit(t, 6);
  }
  Check(kneeFrames > 50, "the squat bends the right knee");

  vtkPolyData* pieces = segmentation->GetOutput();
  vtkTable* segmentTable = segmentation->GetSegmentTable();
  Check(segmentTable->GetNumberOfRows() == static_cast<vtkIdType>(segments.size()),
    "one table row per segment");
  Check(pieces->GetNumberOfLines() == joints * static_cast<vtkIdType>(segments.size()),
    "one polyline per joint and segment");
  vtkDataArray* start = pieces->GetCellData()->GetArray("StartFrame");
  vtkDataArray* end = pieces->GetCellData()->GetArray("EndFrame");
  vtkDataArray* joint = pieces->GetCellData()->GetArray("JointIndex");
  vtkDataArray* segmentIndex = pieces->GetCellData()->GetArray("SegmentIndex");
  Check(start && end && joint && segmentIndex, "cell data of segments");
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; start && end && joint && cell < pieces->GetNumberOfLines(); ++cell)
  {
    pieces->GetLines()->GetCellAtId(cell, ids);
    const int s = static_cast<int>(segmentIndex->GetTuple1(cell));
    const vtkIdType j = static_cast<vtkIdType>(joint->GetTuple1(cell));
    Check(start->GetTuple1(cell) == segments[s].StartFrame &&
        end->GetTuple1(cell) == segments[s].EndFrame(),
      "cell frames are the segment's");
    Check(ids->GetId(0) == segments[s].StartFrame * joints + j, "polyline starts at its frame");
  }
  Check(segmentTable->GetValueByName(1, "StartFrame").ToInt() == segments[1].StartFrame,
    "segment table start frames");

  // 64 features (set A's and most of B's): codes past a double's 53 bits stay exact, so the
  // filters segment as the core does.
  mocap::FeatureSelection setA, setB;
  Check(mocap::ParseFeatureSelection("A", 'A', setA, diagnostics) &&
      mocap::ParseFeatureSelection("B", 'B', setB, diagnostics),
    "sets A and B");
  std::string wide;
  std::vector<std::string> wideIds = setA.Ids();
  for (const std::string& id : setB.Ids())
  {
    wideIds.push_back(id);
  }
  wideIds.resize(64);
  for (const std::string& id : wideIds)
  {
    wide += (wide.empty() ? "" : ",") + id;
  }
  mocap::FeatureSelection wideSelection;
  mocap::FeatureMatrix wideMatrix;
  Check(mocap::ParseFeatureSelection(wide, 'A', wideSelection, diagnostics) &&
      mocap::ComputeFeatures(motion, wideSelection, wideMatrix, diagnostics),
    "core computes 64 features");
  const std::vector<mocap::Segment> wideSegments = mocap::SegmentCodes(wideMatrix.Codes);
  bool beyondDouble = false;
  for (const std::uint64_t frameCode : wideMatrix.Codes)
  {
    beyondDouble |= static_cast<std::uint64_t>(static_cast<double>(frameCode)) != frameCode;
  }
  Check(beyondDouble, "some code of the squat is not a double");
  features->SetFeatureGroup(nullptr);
  features->SetFeatureNames(wide.c_str());
  segmentation->Update();
  vtkTable* wideTable = segmentation->GetSegmentTable();
  Check(wideTable->GetNumberOfRows() == static_cast<vtkIdType>(wideSegments.size()),
    "64 features: the core's segments");
  for (vtkIdType s = 0;
       s < wideTable->GetNumberOfRows() && s < static_cast<vtkIdType>(wideSegments.size()); ++s)
  {
    Check(wideTable->GetValueByName(s, "FeatureCode").ToTypeUInt64() == wideSegments[s].Code &&
        wideTable->GetValueByName(s, "StartFrame").ToInt() == wideSegments[s].StartFrame,
      "64 features: each segment's exact code and start");
  }
  vtkDataArray* wideCodes = features->GetOutput()->GetPointData()->GetArray("FeatureCode");
  Check(wideCodes && vtkMocapPolyData::FeatureCode(wideCodes, 40 * joints) == wideMatrix.Codes[40],
    "64 features: point codes exact");

  // Errors: an unknown feature name and an input that is not a skeleton sequence.
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkMocapFeatureFilter> broken;
  broken->AddObserver(vtkCommand::ErrorEvent, observer);
  broken->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  broken->SetInputConnection(reader->GetOutputPort());
  broken->SetFeatureNames("A.kneeRightBent");
  broken->Update();
  Check(observer->CheckErrorMessage("found 'A.kneeRightBent'") == 0, "unknown feature reported");
  observer->Clear();
  vtkNew<vtkPolyData> plain;
  broken->SetFeatureNames(nullptr);
  broken->SetInputData(plain);
  broken->Update();
  Check(
    observer->CheckErrorMessage("expected field data JointNames") == 0, "plain polydata reported");
  return MocapTestResult();
}
