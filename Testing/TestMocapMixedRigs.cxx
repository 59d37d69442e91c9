// SPDX-License-Identifier: BSD-3-Clause
// A mixed-rig index from C++: HDM05 ASF/AMC, CMU BVH, Bandai and the rigs folder (its glTF skin
// included), a Poser role map given once at indexing; a Mixamo walk as the example finds hits on
// several rigs, which the gallery renders; a reader given the index reuses the stored roles.
#include "vtkImageData.h"
#include "vtkMocapHitGallery.h"
#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include "MocapTestCheck.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <string>

int TestMocapMixedRigs(int argc, char* argv[])
{
  std::string temporary = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    temporary = std::string(argv[i]) == "-T" ? argv[i + 1] : temporary;
  }
  const std::string data = MOCAP_DATA_DIR;
  const std::string roleMap = temporary + "/TestMocapMixedRigs.roles";
  std::ofstream(roleMap) << "[poser_*.bvh]\nheadtop head\n";
  vtkNew<vtkMocapIndex> index;
  index->SetRoleMapFileName(roleMap.c_str());
  for (const char* folder : { "/rigs", "/hdm05/kickLFront1Reps", "/bandai-ds1", "/cmu-bvh" })
  {
    Check(index->AddPath((data + folder).c_str()) == 1, (std::string("index ") + folder).c_str());
    Check(
      index->GetNumberOfSkippedFiles() == 0, (std::string("nothing skipped in ") + folder).c_str());
  }
  std::remove(roleMap.c_str());
  std::set<std::string> conventions;
  int poser = -1;
  for (vtkIdType d = 0; d < index->GetNumberOfDocuments(); ++d)
  {
    conventions.insert(index->GetDocumentRoleConvention(d));
    poser = std::string(index->GetDocumentPath(d)).find("poser_sl_musclebeach") != std::string::npos
      ? static_cast<int>(d)
      : poser;
  }
  Check(conventions.count("asf") && conventions.count("cmu-bvh") &&
      conventions.count("bandai-bvh") && conventions.count("inferred (names)") &&
      conventions.count("inferred (topology)") && conventions.count("role-map"),
    "documents of six role mappings");
  Check(poser >= 0 && std::string(index->GetDocumentRoleJoint(poser, "headtop")) == "head",
    "the role map's head top stored");

  vtkNew<vtkMocapReader> stored;
  stored->SetFileName((data + "/rigs/poser_sl_musclebeach.bvh").c_str());
  stored->SetIndex(index);
  stored->Update();
  Check(std::string(stored->GetRoleConvention()) == "role-map", "the reader reuses stored roles");

  vtkNew<vtkMocapReader> example;
  example->SetFileName((data + "/rigs/mixamo_freebvh.bvh").c_str());
  example->SetIndex(index);
  vtkNew<vtkMocapQueryFilter> query;
  query->SetInputConnection(example->GetOutputPort());
  query->SetIndex(index);
  query->SetMinimumRelevance(0); // the best six, likely relevant or not
  query->SetTop(6);
  query->Update();
  vtkTable* hits = query->GetOutput();
  std::set<std::string> rigs;
  for (vtkIdType row = 0; row < hits->GetNumberOfRows(); ++row)
  {
    const std::string document = hits->GetValueByName(row, "Document").ToString();
    rigs.insert(document.find("/rigs/") != std::string::npos ? "rigs"
        : document.find("/bandai-ds1/") != std::string::npos ? "bandai"
        : document.find("/cmu-bvh/") != std::string::npos    ? "cmu"
                                                             : "other");
  }
  Check(hits->GetNumberOfRows() == 6, "six hits");
  Check(rigs.count("rigs") && rigs.count("bandai") && rigs.count("cmu"),
    "hits from the Mixamo, Bandai and CMU rigs");

  vtkNew<vtkMocapHitGallery> gallery;
  gallery->SetInputConnection(0, query->GetOutputPort());
  gallery->SetInputConnection(1, example->GetOutputPort());
  gallery->SetIndex(index);
  gallery->SetMaximumHits(6);
  gallery->SetTileSize(600, 100);
  gallery->Update();
  int dimensions[3];
  gallery->GetOutput()->GetDimensions(dimensions);
  Check(dimensions[0] == 600 && dimensions[1] == 7 * 100, "the example and six hits rendered");
  return MocapTestResult();
}
