// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapPolyData: a real motion converted to a skeleton sequence and back keeps its skeleton,
// roles, rate and every position; a polydata without the field data is rejected with a message.
#include "vtkMocapPolyData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include "Readers/MotionLoader.h"

#include "MocapTestCheck.h"

#include <iostream>

int TestMocapPolyData(int, char*[])
{
  const auto check = Check;
  mocap::LoadOptions options;
  options.Path = std::string(MOCAP_DATA_DIR) + "/bandai-ds1/data/dataset-1_kick_normal_001.bvh";
  mocap::Motion motion;
  mocap::Diagnostics diagnostics;
  check(mocap::LoadMotion(options, motion, diagnostics), "Bandai kick loads");

  vtkNew<vtkPolyData> sequence;
  vtkMocapPolyData::FromMotion(motion, sequence);
  mocap::Motion back;
  check(vtkMocapPolyData::ToMotion(sequence, back, diagnostics), "round trip succeeds");
  check(back.FrameCount == motion.FrameCount && back.JointCount() == motion.JointCount(),
    "frame and joint counts survive");
  check(back.FrameRate == 30.0 && back.SourcePath == options.Path, "rate and source survive");
  check(back.Positions == motion.Positions, "positions survive exactly");
  check(back.Skel.Roles == motion.Skel.Roles, "role table survives");
  for (int j = 0; j < motion.JointCount(); ++j)
  {
    check(back.Skel.Joints[j].Name == motion.Skel.Joints[j].Name &&
        back.Skel.Joints[j].Parent == motion.Skel.Joints[j].Parent,
      "joint names and parents survive");
  }

  vtkNew<vtkPolyData> empty;
  mocap::Diagnostics rejected;
  check(!vtkMocapPolyData::ToMotion(empty, back, rejected), "plain polydata is rejected");
  check(rejected.FirstError().find("expected field data JointNames") != std::string::npos,
    "the rejection names the missing field data");
  return MocapTestResult();
}
