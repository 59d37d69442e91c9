/*=========================================================================

  Program:   mocap
  Module:    vtkMocapHitSequences.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapHitSequences
 * @brief   the skeleton sequences of query hits: each hit's frames read from its recording
 *
 * Input: the hit table of vtkMocapQueryFilter (`Document`, `StartFrame`, `EndFrame`, and `Rank`,
 * `Score` when present). The Index property names the index the hits come from: each hit's
 * recording is read as it was indexed (its ASF, its roles), once per recording. Output: a
 * vtkMultiBlockDataSet, one block per hit (rows FirstHit .. FirstHit + MaximumHits - 1), each a
 * skeleton sequence (vtkMocapPolyData) of the hit's frames, `FrameIndex` counting from the
 * recording's start; block field data `Rank`, `Score`, `Document`; the block's NAME says rank,
 * file, frames and score. vtkMocapHitGallery draws what this reads.
 */
#ifndef vtkMocapHitSequences_h
#define vtkMocapHitSequences_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <functional> // For std::function
#include <memory>     // For std::shared_ptr
#include <string>     // For std::string
#include <vector>     // For std::vector

class vtkMocapIndex;
class vtkTable;
namespace mocap
{
class Diagnostics;
struct Motion;
}

class MOCAPFILTERS_EXPORT vtkMocapHitSequences : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkMocapHitSequences* New();
  vtkTypeMacro(vtkMocapHitSequences, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The index the hits come from. Required.
   */
  virtual void SetIndex(vtkMocapIndex* index);
  vtkGetObjectMacro(Index, vtkMocapIndex);
  ///@}

  ///@{
  /**
   * Hits read: rows FirstHit .. FirstHit + MaximumHits - 1 of the table. Default: 0 and 100.
   */
  vtkSetClampMacro(FirstHit, int, 0, VTK_INT_MAX);
  vtkGetMacro(FirstHit, int);
  vtkSetClampMacro(MaximumHits, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumHits, int);
  ///@}

#ifndef __VTK_WRAP__
  /// A hit's motion (shared by the hits of one recording), its frames and a label.
  struct Hit
  {
    std::shared_ptr<const mocap::Motion> Motion;
    int First = 0;
    int Last = 0;
    int Rank = 0;
    double Score = 0;
    std::string Document;
    std::string Label;
  };
  /// Reads rows [first, first + count) of a hit table as `Index` indexed them (C++ only: what the
  /// filter and vtkMocapHitGallery share). Reports what is missing or unreadable.
  static bool ReadHits(vtkMocapIndex* index, vtkTable* hits, vtkIdType first, vtkIdType count,
    std::vector<Hit>& read, mocap::Diagnostics& diagnostics,
    const std::function<void(double)>& progress = {});
#endif

protected:
  vtkMocapHitSequences();
  ~vtkMocapHitSequences() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  vtkMTimeType GetMTime() override;

  vtkMocapIndex* Index = nullptr;
  int FirstHit = 0;
  int MaximumHits = 100;

private:
  vtkMocapHitSequences(const vtkMocapHitSequences&) = delete;
  void operator=(const vtkMocapHitSequences&) = delete;
};

#endif
