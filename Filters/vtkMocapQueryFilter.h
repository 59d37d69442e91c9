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
 * The query's properties are the core's query parameters (QueryParameters.h), the filter's state
 * a QueryOptions: their defaults are `mocap query`'s and their ranges the command line's (Top 0 to
 * 1000000, Mismatches 0 to 1000, ...); a value outside is not clamped but refused when the
 * filter runs, with an error naming the property, as `mocap query` refuses it naming the option.
 */
#ifndef vtkMocapQueryFilter_h
#define vtkMocapQueryFilter_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string>  // For std::string
#include <utility> // For std::pair
#include <vector>  // For std::vector

class vtkMocapIndex;
class vtkTable;
namespace mocap
{
class MotionDatabase;
struct QueryResult;
}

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
   * Every query parameter, as `mocap query` has it: the properties below are the core's query
   * parameters (Source/Query/QueryParameters.h: their meanings, defaults and ranges are
   * declared there once, for the command line and this filter alike), so a default filter runs
   * `mocap query`'s default query. SetParameter sets one by the command line's key and text
   * ("rank", "all"; "mirror", "on"), GetParameter reads it as text; an unknown key or a value
   * out of range is refused (false) with an error.
   */
  bool SetParameter(const char* key, const char* value);
  std::string GetParameter(const char* key);
  ///@}

  ///@{
  /**
   * Groups or feature identifiers to match on, comma-separated (';' between searches ranked
   * together), or "all" for every feature of every index group. Default: empty, the features
   * chosen from the example (Documentation/Retrieval.md, "Automatic feature selection"),
   * widening to more mismatches while fewer than 20 hits are found; the output's field data
   * `MatchedFeatures` and `MatchedMismatches` say what was used.
   */
  void SetFeatures(const char* features);
  const char* GetFeatures();
  ///@}

  ///@{
  /**
   * With automatic features: the most features the choice keeps for one search. They only find
   * the candidates, which the ranking orders. Default: 1.
   */
  void SetMaximumAutomaticFeatures(int features);
  int GetMaximumAutomaticFeatures();
  ///@}

  ///@{
  /**
   * With automatic features: this many searches, each on the next MaximumAutomaticFeatures
   * features of the choice; the union of their candidates is ranked. `MatchedFeatures` lists
   * them with ';' between searches. Default: 5.
   */
  void SetSearches(int searches);
  int GetSearches();
  ///@}

  enum Rankings
  {
    TRACES = 0, ///< a DTW on every feature's traces where the index has them, else on codes
    ALL = 1,    ///< a DTW on every feature's codes
    CHOSEN = 2  ///< a DTW on the matched features' codes only
  };
  ///@{
  /**
   * What orders the hits: TRACES, ALL or CHOSEN (`mocap query --rank`). Default: TRACES.
   */
  void SetRanking(int ranking);
  int GetRanking();
  ///@}

  ///@{
  /**
   * Ranking on traces: each feature counts (its activity / the highest)^ActivityWeighting, its
   * activity how fast its body parts move in the example, times (its variation / the
   * highest)^VariationWeighting, its variation the standard deviation of its trace over the
   * example; both 0 count all alike. Defaults: 2.5 and 0.5.
   */
  void SetActivityWeighting(double weighting);
  double GetActivityWeighting();
  void SetVariationWeighting(double weighting);
  double GetVariationWeighting();
  ///@}

  enum FeatureOrders
  {
    ACTIVITY = 0,
    STEADINESS = 1
  };
  ///@{
  /**
   * With automatic features: which decisive features are kept first, ACTIVITY (those whose
   * body parts move most in the example) or STEADINESS (the longest shortest run). Default:
   * ACTIVITY.
   */
  void SetAutomaticFeatureOrder(int order);
  int GetAutomaticFeatureOrder();
  ///@}

  ///@{
  /**
   * Also query with the example mirrored left to right, so a left kick finds right kicks too;
   * the hits of both are ranked together. Default: off.
   */
  void SetMirror(bool mirror);
  bool GetMirror();
  vtkBooleanMacro(Mirror, bool);
  ///@}

  ///@{
  /**
   * Added to a hit's ranking cost per unit of |log(hit length / example length)|: snippets far
   * shorter or longer than the example rank lower; 0 turns it off. Default: 0.04.
   */
  void SetLengthPenalty(double penalty);
  double GetLengthPenalty();
  ///@}

  /**
   * Adds a further example of the example's class on input 1: with automatic features, only
   * features decisive in every example are kept (the search itself uses input 0). Further
   * examples with Features set are an error. `SetInputConnection(1, nullptr)` removes them all.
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
  void SetMode(int mode);
  int GetMode();
  ///@}

  ///@{
  /**
   * Query segments that may disagree completely (m-mismatch search). Default: 0.
   */
  void SetMismatches(int mismatches);
  int GetMismatches();
  ///@}

  ///@{
  /**
   * On: more Mismatches than the example's longest query can spend (its segments - 2) is an
   * error, as in `mocap query`; off: each group's search clamps them (for evaluations over many
   * examples). Default: off.
   */
  void SetRefuseExcessMismatches(bool refuse);
  bool GetRefuseExcessMismatches();
  vtkBooleanMacro(RefuseExcessMismatches, bool);
  ///@}

  ///@{
  /**
   * Query segments that may not mismatch, comma-separated; negative counts from the end
   * ("0,-1": first and last). Default: none.
   */
  void SetFixedPositions(const char* positions);
  const char* GetFixedPositions();
  ///@}

  ///@{
  /**
   * Hits kept; 0 keeps all. Default: 20.
   */
  void SetTop(int top);
  int GetTop();
  ///@}

  ///@{
  /**
   * Hits less likely relevant than this are dropped: the output's `Relevance` column, the
   * probability that a hit is relevant calibrated on the shared data (Retrieval.md, "Calibrated
   * scores"); 0 keeps every candidate, up to Top. Default: 0.5, as every command that shows
   * hits.
   */
  void SetMinimumRelevance(double relevance);
  double GetMinimumRelevance();
  ///@}

  /**
   * The hits of a core query (RunQuery) as this filter's output: the columns and field data
   * above, into `table` (emptied first). C++ only: the drawing commands hand the core's hits to
   * the drawing filters this way.
   */
  static void FillHitTable(
    const mocap::MotionDatabase& database, const mocap::QueryResult& result, vtkTable* table);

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
  std::vector<std::pair<int, int>> MoreExampleFrames; // per further example; missing: 0, -1

private:
  // The core's QueryOptions, the filter's state (vtkMocapQueryFilter.cxx).
  class vtkInternals;
  vtkInternals* Internals;

  vtkMocapQueryFilter(const vtkMocapQueryFilter&) = delete;
  void operator=(const vtkMocapQueryFilter&) = delete;
};

#endif
