/*=========================================================================

  Program:   mocap
  Module:    vtkMocapQueryFilter.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapQueryFilter
 * @brief   query by example: ranked hits of a skeleton sequence in a vtkMocapIndex
 *
 * Input 0: a skeleton sequence (the example, e.g. vtkMocapReader's output). Input 1, optional and
 * repeatable: further examples of the same class, which the automatic feature choice must agree
 * with (AddMoreExampleConnection; SetMoreExampleFrames crops them). Output: a vtkTable,
 * one row per hit, best first: `Rank`, `Document` (path as indexed), `StartFrame`, `EndFrame`
 * (inclusive), `StartTime`, `EndTime`, `Segments`, `Mismatches`, `Score` (DTW cost, 0 best),
 * `Mirrored` (1 for a hit of the mirrored example, with Mirror on);
 * field data `MatchedFeatures` (what was matched on; empty for every feature) and
 * `MatchedMismatches`.
 * See `mocap query` and Documentation/Commands/query.md for the method.
 *
 * The numbers have the command line's ranges (the core's QueryRanges: Top 0 to 1000000,
 * Mismatches 0 to 1000, ...); a value outside is not clamped but refused when the filter runs,
 * with an error naming the property, as `mocap query` refuses it naming the option.
 */
#ifndef vtkMocapQueryFilter_h
#define vtkMocapQueryFilter_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <utility> // For std::pair
#include <vector>  // For std::vector

class vtkMocapIndex;

class MOCAPFILTERS_EXPORT vtkMocapQueryFilter : public vtkTableAlgorithm
{
public:
  static vtkMocapQueryFilter* New();
  vtkTypeMacro(vtkMocapQueryFilter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The index to query. Default: none (an error).
   */
  void SetIndex(vtkMocapIndex* index);
  vtkGetObjectMacro(Index, vtkMocapIndex);
  ///@}

  ///@{
  /**
   * The example's frames, 0-based and inclusive; LastFrame -1 is the last frame. Default: 0, -1.
   */
  vtkSetMacro(FirstFrame, int);
  vtkGetMacro(FirstFrame, int);
  vtkSetMacro(LastFrame, int);
  vtkGetMacro(LastFrame, int);
  ///@}

  ///@{
  /**
   * Groups or feature identifiers to match on, comma-separated. Default: none (every feature).
   */
  vtkSetStringMacro(Features);
  vtkGetStringMacro(Features);
  ///@}

  ///@{
  /**
   * Choose the features from the example instead of Features, widening to more mismatches while
   * fewer than 20 hits are found (Documentation/Retrieval.md, "Automatic feature selection").
   * The output's field data `MatchedFeatures` and `MatchedMismatches` say what was used.
   * Default: off.
   */
  vtkSetMacro(AutomaticFeatures, bool);
  vtkGetMacro(AutomaticFeatures, bool);
  vtkBooleanMacro(AutomaticFeatures, bool);
  ///@}

  ///@{
  /**
   * With AutomaticFeatures: the most features the choice keeps for one search. They only find
   * the candidates, which RankOnAllFeatures orders. Default: 1.
   */
  vtkSetMacro(MaximumAutomaticFeatures, int);
  vtkGetMacro(MaximumAutomaticFeatures, int);
  ///@}

  ///@{
  /**
   * With AutomaticFeatures: this many searches, each on the next MaximumAutomaticFeatures
   * features of the choice; the union of their candidates is ranked. `MatchedFeatures` lists
   * them with ';' between searches. Default: 5.
   */
  vtkSetMacro(Searches, int);
  vtkGetMacro(Searches, int);
  ///@}

  ///@{
  /**
   * Rank the hits by their DTW cost against the example on every feature of every index group
   * (on), or on the matched features only (off). Default: on.
   */
  vtkSetMacro(RankOnAllFeatures, bool);
  vtkGetMacro(RankOnAllFeatures, bool);
  vtkBooleanMacro(RankOnAllFeatures, bool);
  ///@}

  ///@{
  /**
   * With RankOnAllFeatures: rank on the index's feature traces (how decisively each feature
   * holds, every feature of sets A and B) where it has them (on), or on the groups' codes (off).
   * Default: on.
   */
  vtkSetMacro(RankOnTraces, bool);
  vtkGetMacro(RankOnTraces, bool);
  vtkBooleanMacro(RankOnTraces, bool);
  ///@}

  ///@{
  /**
   * Ranking on traces: each feature counts (its activity / the highest)^ActivityWeighting, its
   * activity how fast its body parts move in the example, times (its variation / the
   * highest)^VariationWeighting, its variation the standard deviation of its trace over the
   * example; both 0 count all alike. Defaults: 2.5 and 0.5.
   */
  vtkSetMacro(ActivityWeighting, double);
  vtkGetMacro(ActivityWeighting, double);
  vtkSetMacro(VariationWeighting, double);
  vtkGetMacro(VariationWeighting, double);
  ///@}

  ///@{
  /**
   * With AutomaticFeatures: which decisive features are kept first, ACTIVITY (those whose body
   * parts move most in the example) or STEADINESS (the longest shortest run). Default: ACTIVITY.
   */
  enum FeatureOrders
  {
    ACTIVITY = 0,
    STEADINESS = 1
  };
  vtkSetClampMacro(AutomaticFeatureOrder, int, ACTIVITY, STEADINESS);
  vtkGetMacro(AutomaticFeatureOrder, int);
  ///@}

  ///@{
  /**
   * Also query with the example mirrored left to right, so a left kick finds right kicks too;
   * the hits of both are ranked together. Default: off.
   */
  vtkSetMacro(Mirror, bool);
  vtkGetMacro(Mirror, bool);
  vtkBooleanMacro(Mirror, bool);
  ///@}

  ///@{
  /**
   * Added to a hit's ranking cost per unit of |log(hit length / example length)|: snippets far
   * shorter or longer than the example rank lower; 0 turns it off. Default: 0.04.
   */
  vtkSetMacro(LengthPenalty, double);
  vtkGetMacro(LengthPenalty, double);
  ///@}

  /**
   * Adds a further example of the example's class on input 1: with AutomaticFeatures, only
   * features decisive in every example are kept (the search itself uses input 0). Further
   * examples without AutomaticFeatures are an error. `SetInputConnection(1, nullptr)` removes
   * them all.
   */
  void AddMoreExampleConnection(vtkAlgorithmOutput* output);

  ///@{
  /**
   * The frames of further example `connection` (0-based, in the order added), inclusive; last
   * -1 is the last frame. Default for every further example: 0, -1 (all of it).
   */
  void SetMoreExampleFrames(int connection, int first, int last);
  int GetMoreExampleFirstFrame(int connection) const;
  int GetMoreExampleLastFrame(int connection) const;
  ///@}

  enum Modes
  {
    EXACT = 0,
    FUZZY = 1,
    ADAPTIVE = 2
  };

  ///@{
  /**
   * EXACT, FUZZY or ADAPTIVE (fuzzy hits with the database segmentation merged to the query).
   * Default: ADAPTIVE.
   */
  vtkSetClampMacro(Mode, int, EXACT, ADAPTIVE);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /**
   * Query segments that may disagree completely (m-mismatch search). Default: 0.
   */
  vtkSetMacro(Mismatches, int);
  vtkGetMacro(Mismatches, int);
  ///@}

  ///@{
  /**
   * On: more Mismatches than the example's longest query can spend (its segments - 2) is an
   * error; off: each group's search clamps them (for evaluations over many examples).
   * Default: off.
   */
  vtkSetMacro(RefuseExcessMismatches, bool);
  vtkGetMacro(RefuseExcessMismatches, bool);
  vtkBooleanMacro(RefuseExcessMismatches, bool);
  ///@}

  ///@{
  /**
   * Query segments that may not mismatch, comma-separated; negative counts from the end
   * ("0,-1": first and last). Default: none.
   */
  vtkSetStringMacro(FixedPositions);
  vtkGetStringMacro(FixedPositions);
  ///@}

  ///@{
  /**
   * Hits kept; 0 keeps all. Default: 20.
   */
  vtkSetMacro(Top, int);
  vtkGetMacro(Top, int);
  ///@}

  ///@{
  /**
   * Hits less likely relevant than this are dropped: the output's `Relevance` column, the
   * probability that a hit is relevant calibrated on the shared data (Retrieval.md, "Calibrated
   * scores"). 0.5 keeps what is likely relevant. Default: 0 (every candidate, up to Top).
   */
  vtkSetMacro(MinimumRelevance, double);
  vtkGetMacro(MinimumRelevance, double);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkMocapQueryFilter();
  ~vtkMocapQueryFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkMocapIndex* Index = nullptr;
  int FirstFrame = 0;
  int LastFrame = -1;
  char* Features = nullptr;
  bool AutomaticFeatures = false;
  int MaximumAutomaticFeatures = 1;
  int Searches; // mocap::DefaultSearches, set in the constructor
  bool RankOnAllFeatures = true;
  bool RankOnTraces = true;
  double ActivityWeighting = 2.5;
  double VariationWeighting = 0.5;
  double LengthPenalty = 0.04;
  int AutomaticFeatureOrder = ACTIVITY;
  bool Mirror = false;
  int Mode = ADAPTIVE;
  int Mismatches = 0;
  bool RefuseExcessMismatches = false;
  char* FixedPositions = nullptr;
  int Top = 20;
  double MinimumRelevance = 0;
  std::vector<std::pair<int, int>> MoreExampleFrames; // per further example; missing: 0, -1

private:
  vtkMocapQueryFilter(const vtkMocapQueryFilter&) = delete;
  void operator=(const vtkMocapQueryFilter&) = delete;
};

#endif
