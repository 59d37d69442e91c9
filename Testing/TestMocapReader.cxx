// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapReader on real recordings: BVH and ASF/AMC (skeleton found by subject prefix), the
// skeleton-sequence layout, and a malformed file reported through vtkErrorMacro.
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
int failures = 0;
#define CHECK(condition)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (false)

const std::string Data = MOCAP_DATA_DIR;

std::string FieldString(vtkPolyData* data, const char* name, vtkIdType index)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && index < array->GetNumberOfValues() ? array->GetValue(index) : "<missing>";
}

void TestBvh()
{
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((Data + "/cmu-bvh/07/07_01.bvh").c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  constexpr vtkIdType joints = 38, frames = 317;
  CHECK(output->GetNumberOfPoints() == joints * frames);
  CHECK(output->GetNumberOfLines() == joints);
  CHECK(FieldString(output, "JointNames", 0) == "Hips");
  CHECK(FieldString(output, "JointRoles", 0) == "root");
  auto* rate = vtkDoubleArray::SafeDownCast(output->GetFieldData()->GetArray("FrameRate"));
  CHECK(rate && rate->GetValue(0) == 120.0);
  auto* frameIndex = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("FrameIndex"));
  auto* jointIndex = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("JointIndex"));
  CHECK(frameIndex && jointIndex);
  if (frameIndex && jointIndex)
  {
    const vtkIdType id = 100 * joints + 5;
    CHECK(frameIndex->GetValue(id) == 100 && jointIndex->GetValue(id) == 5);
  }
  // fkref/cmu_bvh_07_01.csv, frame 100: Hips at (9.46, 16.8796, -12.061).
  double p[3];
  output->GetPoint(100 * joints + 0, p);
  CHECK(std::abs(p[0] - 9.46) < 1e-9 && std::abs(p[1] - 16.8796) < 1e-9 &&
    std::abs(p[2] + 12.061) < 1e-9);
  // The polyline of joint 5 visits that joint in every frame, in order.
  vtkNew<vtkIdList> ids;
  output->GetLines()->GetCellAtId(5, ids);
  CHECK(ids->GetNumberOfIds() == frames && ids->GetId(2) == 2 * joints + 5);
}

void TestAmcFindsSkeleton()
{
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((Data + "/hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc").c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  CHECK(reader->GetErrorCode() == vtkErrorCode::NoError);
  CHECK(output->GetNumberOfPoints() == 31 * 161);
  CHECK(FieldString(output, "JointNames", 1) == "lhipjoint");
  CHECK(FieldString(output, "JointRoles", 13) == "neck,lclavicle,rclavicle");
  reader->Print(std::cout);
}

void TestMalformed(const std::string& temporary)
{
  const std::string path = temporary + "/TestMocapReader-truncated.bvh";
  {
    std::ofstream file(path);
    file << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition "
            "Zposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n1 2 3\n4 5\n";
  }
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkMocapReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->SetFileName(path.c_str());
  reader->Update();
  CHECK(observer->GetError());
  CHECK(observer->CheckErrorMessage(
          path + ":11: expected 3 values in frame 1 (2 given), found end of line") == 0);
  CHECK(reader->GetErrorCode() == vtkErrorCode::FileFormatError);
  std::remove(path.c_str());
}

// The input limits are properties; a file over one fails with the core's message.
void TestLimits()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkMocapReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  CHECK(reader->GetMaximumJoints() == 10000 && reader->GetMaximumFrames() == 10000000);
  const std::string walk = Data + "/cmu-bvh/07/07_01.bvh";
  reader->SetFileName(walk.c_str());
  reader->SetMaximumFrames(100);
  reader->Update();
  CHECK(observer->GetError());
  CHECK(observer->CheckErrorMessage(walk +
          ":186: expected a frame count of at most 100 frames (raise with MaximumFrames), found "
          "'317'") == 0);
  observer->Clear();
  reader->SetMaximumFrames(317);
  reader->Update();
  CHECK(!observer->GetError());
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 317 * 38);
  // The walk is at 120 Hz: a rate limit below it refuses the file, an override above it too.
  CHECK(reader->GetMaximumFrameRate() == 10000.0 && reader->GetMaximumExpansion() == 32);
  reader->SetMaximumFrameRate(100);
  reader->Update();
  CHECK(observer->CheckErrorMessage(walk +
          ":187: expected a frame time giving 1 to 100 frames per second (raise the upper bound "
          "with MaximumFrameRate), found '0.0083333' s ('120' Hz)") == 0);
  observer->Clear();
  reader->SetMaximumFrameRate(10000);
  reader->SetFrameRate(20000);
  reader->Update();
  CHECK(observer->CheckErrorMessage("expected a frame rate override giving 1 to 10000 frames "
                                    "per second") == 0);
  observer->Clear();
  reader->SetFrameRate(0);
}
}

int TestMocapReader(int argc, char* argv[])
{
  std::string temporary = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      temporary = argv[i + 1];
    }
  }
  TestBvh();
  TestAmcFindsSkeleton();
  TestMalformed(temporary);
  TestLimits();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
