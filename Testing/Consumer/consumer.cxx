// SPDX-License-Identifier: BSD-3-Clause
// Reads a recording with the installed core and with the installed VTK reader, and prints what
// each found: the frames of the one, the points of the other.
#include "Readers/MotionLoader.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: consumer RECORDING\n";
    return 2;
  }
  mocap::LoadOptions options;
  options.Path = argv[1];
  mocap::Motion motion;
  mocap::Diagnostics diagnostics;
  if (!mocap::LoadMotion(options, motion, diagnostics))
  {
    std::cerr << diagnostics.FirstError() << "\n";
    return 1;
  }
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  std::cout << motion.FrameCount << " frames, " << motion.JointCount() << " joints; "
            << reader->GetOutput()->GetNumberOfPoints() << " points\n";
  return 0;
}
