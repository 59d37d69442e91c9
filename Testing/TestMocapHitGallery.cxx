// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapHitGallery on real hits: HDM05 squats and kicks indexed, a squat as the example, the
// example and the top four hits as rows of poses, compared with
// Data/Baseline/TestMocapHitGallery.png; a tile for each hit, none blank.
#include "MocapImageTest.h"
#include "vtkImageData.h"
#include "vtkMocapHitGallery.h"
#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"

#include <iostream>
#include <string>

int TestMocapHitGallery(int argc, char* argv[])
{
  const std::string data = MOCAP_DATA_DIR;
  vtkNew<vtkMocapIndex> index;
  index->AddPath((data + "/hdm05/squat1Reps").c_str());
  index->AddPath((data + "/hdm05/kickLFront1Reps").c_str());
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((data + "/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc").c_str());
  vtkNew<vtkMocapQueryFilter> query;
  query->SetInputConnection(reader->GetOutputPort());
  query->SetIndex(index);
  query->SetFeatures("A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent");
  query->SetMismatches(1);
  query->SetTop(4);
  vtkNew<vtkMocapHitGallery> gallery;
  gallery->SetInputConnection(0, query->GetOutputPort());
  gallery->SetInputConnection(1, reader->GetOutputPort());
  gallery->SetIndex(index);
  gallery->SetMaximumHits(4);
  gallery->SetPosesPerHit(7);
  gallery->SetTileSize(760, 130);
  gallery->Update();
  gallery->Print(std::cout);
  int dimensions[3];
  gallery->GetOutput()->GetDimensions(dimensions);
  if (dimensions[0] != 760 || dimensions[1] != 5 * 130)
  {
    std::cerr << "unexpected size " << dimensions[0] << " x " << dimensions[1] << "\n";
    return EXIT_FAILURE;
  }
  // No blank tiles: a tile for each hit there is, however many MaximumHits allows.
  vtkNew<vtkMocapHitGallery> roomy;
  roomy->SetInputConnection(0, query->GetOutputPort());
  roomy->SetIndex(index);
  roomy->SetMaximumHits(50);
  roomy->SetTileSize(200, 100);
  roomy->SetColumns(2);
  roomy->Update();
  roomy->GetOutput()->GetDimensions(dimensions);
  if (dimensions[0] != 2 * 200 || dimensions[1] != 2 * 100)
  {
    std::cerr << "four hits in 2 x 2 tiles expected, found " << dimensions[0] << " x "
              << dimensions[1] << "\n";
    return EXIT_FAILURE;
  }
  return MocapCompareWithBaseline(gallery, argc, argv);
}
