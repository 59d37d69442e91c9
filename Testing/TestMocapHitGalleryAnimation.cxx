// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapHitGallery as an animation's frame: HDM05 left kicks, the example and three hits, one
// pose a tile at AnimationTime 0.8 s (each tile at its own frame of its recording), compared
// with Data/Baseline/TestMocapHitGalleryAnimation.png; the duration is the longest tile's.
#include "MocapImageTest.h"
#include "MocapTestCheck.h"
#include "vtkImageData.h"
#include "vtkMocapHitGallery.h"
#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
std::string Pixels(vtkImageData* image)
{
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  return scalars ? std::string(reinterpret_cast<const char*>(scalars->GetPointer(0)),
                     static_cast<std::size_t>(scalars->GetNumberOfValues()))
                 : std::string();
}
}

int TestMocapHitGalleryAnimation(int argc, char* argv[])
{
  const std::string data = MOCAP_DATA_DIR;
  vtkNew<vtkMocapIndex> index;
  index->AddPath((data + "/hdm05/kickLFront1Reps").c_str());
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((data + "/hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc").c_str());
  vtkNew<vtkMocapQueryFilter> query;
  query->SetInputConnection(reader->GetOutputPort());
  query->SetIndex(index);
  query->SetFeatures("A.footLeftLift,A.kneeLeftAngle");
  query->SetTop(3);
  query->SetMinimumRelevance(0); // three tiles, however likely relevant
  query->Update();
  vtkNew<vtkMocapHitGallery> gallery;
  gallery->SetInputConnection(0, query->GetOutputPort());
  gallery->SetInputConnection(1, reader->GetOutputPort());
  gallery->SetIndex(index);
  gallery->SetMaximumHits(3);
  gallery->SetColumns(4);
  gallery->SetTileSize(240, 300);
  gallery->SetAnimationTime(0.0);
  gallery->Update();
  const std::string first = Pixels(gallery->GetOutput());

  // The longest tile: the example's 161 frames or a hit's, at 120 Hz.
  vtkTable* hits = query->GetOutput();
  double longest = 161 / 120.0;
  for (vtkIdType row = 0; row < hits->GetNumberOfRows(); ++row)
  {
    const int frames = hits->GetValueByName(row, "EndFrame").ToInt() -
      hits->GetValueByName(row, "StartFrame").ToInt() + 1;
    longest = std::max(longest, frames / 120.0);
  }
  Check(std::abs(gallery->GetAnimationDuration() - longest) < 1e-9,
    "the duration is the longest tile's");
  gallery->SetAnimationTime(0.8);
  gallery->Update();
  Check(Pixels(gallery->GetOutput()) != first, "the poses move");
  int dimensions[3];
  gallery->GetOutput()->GetDimensions(dimensions);
  Check(dimensions[0] == 4 * 240 && dimensions[1] == 300, "four tiles in a row");
  gallery->Print(std::cout);
  return MocapTestResult() == EXIT_SUCCESS ? MocapCompareWithBaseline(gallery, argc, argv)
                                           : EXIT_FAILURE;
}
