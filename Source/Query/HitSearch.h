// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HitSearch.h
 * @brief Exact, fuzzy, adaptive fuzzy and m-mismatch hits of a segment query in one inverted
 * index. Hits never cross document boundaries.
 *
 * "The paper" is Müller, Röder and Clausen, "Efficient indexing and retrieval of motion capture
 * data based on adaptive segmentation" (2006), whose sections 3.2-3.4 define the hits and give
 * the list algorithms kept here as baselines; Documentation/Retrieval.md describes the search.
 */
#ifndef mocap_HitSearch_h
#define mocap_HitSearch_h

#include "Index/InvertedIndex.h"
#include "Query/SegmentQuery.h"

#include <cstdint>
#include <vector>

namespace mocap
{

/// L(V) = union of L(v) over v in V, increasing.
std::vector<std::uint32_t> FuzzyList(const InvertedIndex& index, const FuzzySet& set);

/// Maximal runs of consecutive segment numbers in a list, split at document boundaries:
/// R(V) and T(V) of the paper's §3.4.
struct Runs
{
  std::vector<std::uint32_t> Starts;
  std::vector<std::uint32_t> Lengths;
};
Runs RunsOf(const std::vector<std::uint32_t>& list, const DocumentStarts& documents);

/// Fuzzy hits (the paper's eq. 7; exact hits, eq. 4, when every set is one vector): k with
/// w_{k+n} in V_n for all n. Anchors on the position with the shortest list and checks the
/// others against the stored segment codes. With mismatches > 0: up to that many mismatchable
/// positions may disagree (counted per candidate start).
std::vector<SegmentHit> FindFuzzyHits(const InvertedIndex& index, const DocumentStarts& documents,
  const SegmentQuery& query, int mismatches = 0);

/// Adaptive fuzzy hits (the paper's §3.4): the database segmentation coarsens to the query; each
/// position absorbs a maximal run of consecutive segments in its set. Candidates are the run
/// starts of L(V_0), each followed through the stored segment codes, which needs one list union
/// instead of N + 1. With mismatches > 0, a mismatchable position may instead consume exactly
/// one segment outside its set; the candidates then come from the lists of
/// the m + 1 positions with the shortest (every hit matches one of them), each entry aligned
/// forwards and walked back to the starts that could reach it.
std::vector<SegmentHit> FindAdaptiveHits(const InvertedIndex& index,
  const DocumentStarts& documents, const SegmentQuery& query, int mismatches = 0);

/// The same hits, with or without mismatches, by trying every segment of every document as a
/// start: the oracle of tests and the baseline of `mocap bench query`.
std::vector<SegmentHit> FindAdaptiveHitsByScan(const InvertedIndex& index,
  const DocumentStarts& documents, const SegmentQuery& query, int mismatches = 0);

/// Adaptive fuzzy hits by the paper's R/T algorithm over merged unions of every L(V_n), as the
/// authors' toolbox computes them: a baseline for benchmarks and a second implementation for
/// tests (FindAdaptiveHits walks the stored segment codes from the runs of L(V_0) instead).
/// `steps`, when given, receives (R_n, T_n) after each step n = 0..N, as the paper prints them.
std::vector<SegmentHit> FindAdaptiveHitsByRuns(const InvertedIndex& index,
  const DocumentStarts& documents, const SegmentQuery& query, std::vector<Runs>* steps = nullptr);

/// The paper's literal fuzzy algorithm: L_0 = L(V_0) + 1, L_{n+1} = (L_n cap L(V_{n+1})) + 1,
/// intersecting merged unions pairwise, as the authors' toolbox does. A baseline for benchmarks
/// and a second implementation for tests; no mismatches.
std::vector<SegmentHit> FindFuzzyHitsByListIntersection(
  const InvertedIndex& index, const DocumentStarts& documents, const SegmentQuery& query);

/// The mismatches a query of `positions` sets may use: at most positions - 2 (the paper's m < N
/// for N + 1 sets, so at least two sets always match), never negative.
int MismatchBudget(int mismatches, std::size_t positions);

/// The document of a global segment number.
std::uint32_t DocumentOf(const DocumentStarts& documents, std::uint32_t segment);

} // namespace mocap

#endif
