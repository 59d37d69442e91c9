// SPDX-License-Identifier: BSD-3-Clause
#include "Query/HitSearch.h"

#include <algorithm>
#include <limits>

namespace mocap
{
namespace
{
// Calls visit(v) for every code of the set within the index's feature width.
template <typename Visit>
void ForEachCode(const InvertedIndex& index, const FuzzySet& set, Visit visit)
{
  const std::uint32_t all = (std::uint32_t(1) << index.FeatureCount()) - 1;
  const std::uint32_t free = ~set.Mask & all;
  const std::uint32_t fixed = set.Code & set.Mask & all;
  for (std::uint32_t sub = free;; sub = (sub - 1) & free)
  {
    visit(fixed | sub);
    if (sub == 0)
    {
      break;
    }
  }
}

std::size_t FuzzyListSize(const InvertedIndex& index, const FuzzySet& set)
{
  std::size_t size = 0;
  ForEachCode(index, set, [&](std::uint32_t code) { size += index.List(code).size(); });
  return size;
}

bool SameDocumentSpan(
  const DocumentStarts& documents, std::uint32_t document, long first, long last)
{
  return first >= static_cast<long>(documents[document]) &&
    last < static_cast<long>(documents[document + 1]);
}

// Mismatches of the non-adaptive alignment of the query at start k; -1 if a position that may
// not mismatch disagrees or the budget is exceeded.
int CountMismatches(
  const InvertedIndex& index, const SegmentQuery& query, std::uint32_t k, int budget)
{
  int mismatches = 0;
  for (std::size_t n = 0; n < query.Positions.size(); ++n)
  {
    const QueryPosition& position = query.Positions[n];
    if (!position.Set.Contains(index.Code(k + static_cast<std::uint32_t>(n))))
    {
      if (!position.Mismatchable || ++mismatches > budget)
      {
        return -1;
      }
    }
  }
  return mismatches;
}

// Adaptive alignment with mismatches: consumes the document's segments from `segment` on with
// positions n.. (a match absorbs a maximal run, a mismatch one segment outside the set; the way is
// forced, so there is one). Returns the mismatches used and the segment after the last consumed
// one, or -1. A loop, not a recursion: every segment start of the database may take one.
struct Alignment
{
  int Mismatches = -1;
  std::uint32_t End = 0;
};

Alignment AlignAdaptive(const InvertedIndex& index, const SegmentQuery& query, std::size_t n,
  std::uint32_t segment, std::uint32_t documentEnd, int budget)
{
  int mismatches = 0;
  for (; n < query.Positions.size(); ++n)
  {
    if (segment >= documentEnd)
    {
      return {};
    }
    const QueryPosition& position = query.Positions[n];
    if (position.Set.Contains(index.Code(segment)))
    {
      ++segment;
      while (segment < documentEnd && position.Set.Contains(index.Code(segment)))
      {
        ++segment;
      }
    }
    else if (position.Mismatchable && mismatches < budget)
    {
      ++mismatches;
      ++segment;
    }
    else
    {
      return {};
    }
  }
  return { mismatches, segment };
}

// The adaptive hit starting at segment k of `document`, if there is one: k must start a maximal
// run of V_0 (inside a run, the run's start is the hit) or be mismatched.
void AddAdaptiveMismatchHit(const InvertedIndex& index, const DocumentStarts& documents,
  const SegmentQuery& query, std::uint32_t document, std::uint32_t k, int budget,
  std::vector<SegmentHit>& hits)
{
  const FuzzySet& first = query.Positions[0].Set;
  if (k > documents[document] && first.Contains(index.Code(k)) && first.Contains(index.Code(k - 1)))
  {
    return;
  }
  const Alignment alignment = AlignAdaptive(index, query, 0, k, documents[document + 1], budget);
  if (alignment.Mismatches >= 0)
  {
    hits.push_back({ document, k, alignment.End - 1, alignment.Mismatches });
  }
}

// Calls visit(segment, document) for every segment whose bit is set, in increasing order.
template <typename Visit>
void ForEachMarked(
  const std::vector<std::uint64_t>& bits, const DocumentStarts& documents, const Visit& visit)
{
  std::uint32_t document = 0;
  for (std::size_t word = 0; word < bits.size(); ++word)
  {
    for (std::uint64_t rest = bits[word]; rest != 0; rest &= rest - 1)
    {
      const auto segment = static_cast<std::uint32_t>(64 * word + __builtin_ctzll(rest));
      while (segment >= documents[document + 1])
      {
        ++document;
      }
      visit(segment, document);
    }
  }
}

// The positions whose lists give the candidates of a search with mismatches: the budget + 1
// with the shortest lists (a hit mismatches at most `budget` of them), or one that may not
// mismatch if its list is shorter still. An entry past position 0 costs about twice one of
// position 0: an alignment forwards from it before the few that pass are walked back.
std::vector<std::size_t> AnchorPositions(
  const InvertedIndex& index, const SegmentQuery& query, int budget)
{
  std::vector<std::pair<double, std::size_t>> costs;
  for (std::size_t n = 0; n < query.Positions.size(); ++n)
  {
    const double weight = n == 0 ? 1.0 : 2.0;
    costs.emplace_back(
      weight * static_cast<double>(FuzzyListSize(index, query.Positions[n].Set)), n);
  }
  std::sort(costs.begin(), costs.end());
  double anchoredCost = 0;
  std::vector<std::size_t> anchors;
  for (std::size_t i = 0; i <= static_cast<std::size_t>(budget); ++i)
  {
    anchoredCost += costs[i].first;
    anchors.push_back(costs[i].second);
  }
  for (const auto& [cost, n] : costs)
  {
    if (!query.Positions[n].Mismatchable && cost < anchoredCost)
    {
      return { n };
    }
  }
  return anchors;
}

// A step of AnchoredStarts: position `Position` ends one segment before `Next`, where the
// position after it begins; with MustMismatch, it consumed only that segment, as a mismatch.
struct BackStep
{
  int Position = 0;
  std::uint32_t Next = 0;
  int Mismatches = 0;
  bool MustMismatch = false;
};

// Walks back from segment t, where position q of a hit begins (matched), through positions
// q - 1 .. 0, calling mark(k) for every start k from which the adaptive alignment could reach t
// so: a superset of the hits' starts, each then checked forwards. A matched position n ends where
// n + 1 begins and began at the start of its run, or later when position n - 1 mismatched on a
// segment of that run; a mismatched one consumed the one segment before, outside its set.
template <typename Mark>
void AnchoredStarts(const InvertedIndex& index, const SegmentQuery& query, std::size_t q,
  std::uint32_t t, std::uint32_t documentStart, int budget, std::vector<BackStep>& stack,
  const Mark& mark)
{
  // Whether the segment before `segment` lies in t's document.
  const auto inDocument = [&](std::uint32_t segment) { return segment > documentStart; };
  stack.clear();
  stack.push_back({ static_cast<int>(q) - 1, t, 0, false });
  while (!stack.empty())
  {
    const BackStep step = stack.back();
    stack.pop_back();
    if (!inDocument(step.Next))
    {
      continue;
    }
    const QueryPosition& position = query.Positions[step.Position];
    const std::uint32_t before = step.Next - 1;
    const auto reach = [&](std::uint32_t begin, int mismatches)
    {
      if (step.Position == 0)
      {
        mark(begin);
      }
      else
      {
        stack.push_back({ step.Position - 1, begin, mismatches, false });
      }
    };
    const bool inSet = position.Set.Contains(index.Code(before));
    if (!inSet || step.MustMismatch)
    {
      if (!inSet && position.Mismatchable && step.Mismatches < budget)
      {
        reach(before, step.Mismatches + 1);
      }
      continue;
    }
    // A run of this position's set ends at `before`; the run ends there only if the segment
    // after it (where the next position begins) lies outside the set.
    if (position.Set.Contains(index.Code(step.Next)))
    {
      continue;
    }
    std::uint32_t begin = before;
    while (inDocument(begin) && position.Set.Contains(index.Code(begin - 1)))
    {
      --begin;
    }
    reach(begin, step.Mismatches);
    if (step.Position > 0 && step.Mismatches < budget &&
      query.Positions[step.Position - 1].Mismatchable)
    {
      for (std::uint32_t later = begin + 1; later <= before; ++later)
      {
        stack.push_back({ step.Position - 1, later, step.Mismatches, true });
      }
    }
  }
}
}

std::vector<SegmentHit> FindAdaptiveHitsByScan(const InvertedIndex& index,
  const DocumentStarts& documents, const SegmentQuery& query, int mismatches)
{
  std::vector<SegmentHit> hits;
  const int budget = MismatchBudget(mismatches, query.Positions.size());
  for (std::uint32_t document = 0; !query.Positions.empty() && document + 1 < documents.size();
       ++document)
  {
    for (std::uint32_t k = documents[document]; k < documents[document + 1]; ++k)
    {
      AddAdaptiveMismatchHit(index, documents, query, document, k, budget, hits);
    }
  }
  return hits;
}

int MismatchBudget(int mismatches, std::size_t positions)
{
  return std::max(0, std::min(mismatches, static_cast<int>(positions) - 2));
}

std::uint32_t DocumentOf(const DocumentStarts& documents, std::uint32_t segment)
{
  const auto after = std::upper_bound(documents.begin(), documents.end(), segment);
  return static_cast<std::uint32_t>(after - documents.begin()) - 1;
}

std::vector<std::uint32_t> FuzzyList(const InvertedIndex& index, const FuzzySet& set)
{
  std::vector<std::uint32_t> list;
  std::size_t lists = 0;
  ForEachCode(index, set,
    [&](std::uint32_t code)
    {
      const ArrayView<std::uint32_t> part = index.List(code);
      list.insert(list.end(), part.begin(), part.end());
      lists += part.empty() ? 0 : 1;
    });
  if (lists > 1)
  {
    std::sort(list.begin(), list.end());
  }
  return list;
}

Runs RunsOf(const std::vector<std::uint32_t>& list, const DocumentStarts& documents)
{
  Runs runs;
  std::uint32_t document = 0;
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    const std::uint32_t segment = list[i];
    while (segment >= documents[document + 1])
    {
      ++document;
    }
    const bool continues = i > 0 && list[i - 1] + 1 == segment && segment != documents[document];
    if (continues)
    {
      ++runs.Lengths.back();
    }
    else
    {
      runs.Starts.push_back(segment);
      runs.Lengths.push_back(1);
    }
  }
  return runs;
}

std::vector<SegmentHit> FindFuzzyHits(const InvertedIndex& index, const DocumentStarts& documents,
  const SegmentQuery& query, int mismatches)
{
  std::vector<SegmentHit> hits;
  const std::size_t count = query.Positions.size();
  if (count == 0)
  {
    return hits;
  }
  const int budget = MismatchBudget(mismatches, count);
  // Anchors: with no budget the rarest position; otherwise the rarest position that may not
  // mismatch, or else budget + 1 rarest positions, one of which every hit matches.
  std::vector<std::pair<std::size_t, std::size_t>> bySize; // (list size, position)
  for (std::size_t n = 0; n < count; ++n)
  {
    bySize.emplace_back(FuzzyListSize(index, query.Positions[n].Set), n);
  }
  std::sort(bySize.begin(), bySize.end());
  std::vector<std::size_t> anchors;
  const auto fixed = std::find_if(bySize.begin(), bySize.end(),
    [&](const auto& entry) { return !query.Positions[entry.second].Mismatchable; });
  if (budget == 0 || fixed != bySize.end())
  {
    anchors.push_back(budget == 0 ? bySize.front().second : fixed->second);
  }
  else
  {
    for (int a = 0; a <= budget; ++a)
    {
      anchors.push_back(bySize[a].second);
    }
  }

  // Candidate starts straight from the anchors' lists (no union is materialised), checked
  // against the stored codes as they come; the index knows each segment's document.
  hits.reserve(bySize.front().first);
  const auto verify = [&](std::uint32_t k)
  {
    const int used = CountMismatches(index, query, k, budget);
    if (used >= 0)
    {
      hits.push_back({ index.Document(k), k, k + static_cast<std::uint32_t>(count) - 1, used });
    }
  };
  std::size_t lists = 0;
  for (std::size_t anchor : anchors)
  {
    ForEachCode(index, query.Positions[anchor].Set,
      [&](std::uint32_t code)
      {
        const ArrayView<std::uint32_t> list = index.List(code);
        lists += list.empty() ? 0 : 1;
        // Candidates are scattered over the segment arrays: fetch a few ahead of their check.
        constexpr std::size_t ahead = 8;
        for (std::size_t i = 0; i < list.size(); ++i)
        {
          if (i + ahead < list.size() && list[i + ahead] >= anchor)
          {
            index.Prefetch(list[i + ahead] - static_cast<std::uint32_t>(anchor));
          }
          const std::uint32_t segment = list[i];
          const long k = static_cast<long>(segment) - static_cast<long>(anchor);
          if (SameDocumentSpan(
                documents, index.Document(segment), k, k + static_cast<long>(count) - 1))
          {
            verify(static_cast<std::uint32_t>(k));
          }
        }
      });
  }
  if (lists > 1)
  {
    // Several lists: sort by start, and with several anchors drop the starts found twice.
    std::sort(hits.begin(), hits.end());
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  }
  return hits;
}

std::vector<SegmentHit> FindAdaptiveHits(const InvertedIndex& index,
  const DocumentStarts& documents, const SegmentQuery& query, int mismatches)
{
  std::vector<SegmentHit> hits;
  const std::size_t count = query.Positions.size();
  if (count == 0)
  {
    return hits;
  }
  const int budget = MismatchBudget(mismatches, count);
  if (budget > 0)
  {
    // Every hit matches one of any budget + 1 positions (and every position that may not
    // mismatch), beginning at a segment of that position's lists: the hits' starts are among
    // those the positions before it reach backwards from there (AnchoredStarts). Marked in a bit
    // per segment and checked in order as the scan checks every start, they give the scan's
    // hits. Each pass goes through segments in increasing order, knowing their document: reads
    // of the arrays at random would cost more than the scan's sequential ones.
    const std::uint32_t segments = index.SegmentCount();
    const std::size_t words = (segments + 63) / 64;
    std::vector<std::uint64_t> starts(words, 0), anchored(words);
    std::vector<BackStep> stack;
    for (const std::size_t q : AnchorPositions(index, query, budget))
    {
      // Position 0's entries are candidate starts themselves; the others' are walked back from.
      std::vector<std::uint64_t>& marked = q == 0 ? starts : anchored;
      if (q != 0)
      {
        std::fill(anchored.begin(), anchored.end(), 0);
      }
      ForEachCode(index, query.Positions[q].Set,
        [&](std::uint32_t code)
        {
          for (const std::uint32_t t : index.List(code))
          {
            marked[t / 64] |= std::uint64_t(1) << (t % 64);
          }
        });
      if (q == 0)
      {
        continue;
      }
      ForEachMarked(anchored, documents,
        [&](std::uint32_t t, std::uint32_t document)
        {
          // The positions from q on align from t as in any hit through it (the way is forced):
          // most anchors fail there, and the walk back gets what budget they leave.
          const Alignment after =
            AlignAdaptive(index, query, q, t, documents[document + 1], budget);
          if (after.Mismatches >= 0)
          {
            AnchoredStarts(index, query, q, t, documents[document], budget - after.Mismatches,
              stack, [&](std::uint32_t k) { starts[k / 64] |= std::uint64_t(1) << (k % 64); });
          }
        });
    }
    ForEachMarked(starts, documents,
      [&](std::uint32_t k, std::uint32_t document)
      { AddAdaptiveMismatchHit(index, documents, query, document, k, budget, hits); });
    return hits;
  }

  // Candidates: run starts of L(V_0) (a segment in V_0 whose predecessor in the document is
  // not), straight from the lists of V_0's codes; each absorbs its run, then the following
  // positions' runs, by the stored codes.
  const FuzzySet& firstSet = query.Positions[0].Set;
  std::size_t lists = 0;
  ForEachCode(index, firstSet,
    [&](std::uint32_t code)
    {
      const ArrayView<std::uint32_t> list = index.List(code);
      lists += list.empty() ? 0 : 1;
      for (std::uint32_t k : list)
      {
        const std::uint32_t document = index.Document(k);
        if (k > documents[document] && firstSet.Contains(index.Code(k - 1)))
        {
          continue;
        }
        const Alignment alignment = AlignAdaptive(index, query, 0, k, documents[document + 1], 0);
        if (alignment.Mismatches == 0)
        {
          hits.push_back({ document, k, alignment.End - 1, 0 });
        }
      }
    });
  if (lists > 1)
  {
    std::sort(hits.begin(), hits.end());
  }
  return hits;
}

std::vector<SegmentHit> FindAdaptiveHitsByRuns(const InvertedIndex& index,
  const DocumentStarts& documents, const SegmentQuery& query, std::vector<Runs>* steps)
{
  std::vector<SegmentHit> hits;
  const std::size_t count = query.Positions.size();
  if (count == 0)
  {
    return hits;
  }
  // Seed §3.4: P = run ends (one past), Q = absorbed lengths, S = hit starts.
  const Runs first = RunsOf(FuzzyList(index, query.Positions[0].Set), documents);
  std::vector<std::uint32_t> p, q, s;
  for (std::size_t i = 0; i < first.Starts.size(); ++i)
  {
    p.push_back(first.Starts[i] + first.Lengths[i]);
    q.push_back(first.Lengths[i]);
    s.push_back(first.Starts[i]);
  }
  if (steps)
  {
    steps->push_back({ p, q });
  }
  for (std::size_t n = 1; n < count && !p.empty(); ++n)
  {
    const Runs next = RunsOf(FuzzyList(index, query.Positions[n].Set), documents);
    std::vector<std::uint32_t> p2, q2, s2;
    std::size_t j = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      while (j < next.Starts.size() && next.Starts[j] < p[i])
      {
        ++j;
      }
      if (j < next.Starts.size() && next.Starts[j] == p[i] &&
        DocumentOf(documents, p[i]) == DocumentOf(documents, s[i]))
      {
        p2.push_back(next.Starts[j] + next.Lengths[j]);
        q2.push_back(q[i] + next.Lengths[j]);
        s2.push_back(s[i]);
      }
    }
    p.swap(p2);
    q.swap(q2);
    s.swap(s2);
    if (steps)
    {
      steps->push_back({ p, q });
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    hits.push_back({ DocumentOf(documents, s[i]), p[i] - q[i], p[i] - 1, 0 });
  }
  return hits;
}

std::vector<SegmentHit> FindFuzzyHitsByListIntersection(
  const InvertedIndex& index, const DocumentStarts& documents, const SegmentQuery& query)
{
  std::vector<SegmentHit> hits;
  const std::size_t count = query.Positions.size();
  if (count == 0)
  {
    return hits;
  }
  std::vector<std::uint32_t> current = FuzzyList(index, query.Positions[0].Set);
  for (std::uint32_t& segment : current)
  {
    ++segment;
  }
  for (std::size_t n = 1; n < count; ++n)
  {
    const std::vector<std::uint32_t> list = FuzzyList(index, query.Positions[n].Set);
    std::vector<std::uint32_t> both;
    std::set_intersection(
      current.begin(), current.end(), list.begin(), list.end(), std::back_inserter(both));
    for (std::uint32_t& segment : both)
    {
      ++segment;
    }
    current.swap(both);
  }
  for (std::uint32_t end : current)
  {
    const std::uint32_t k = end - static_cast<std::uint32_t>(count);
    const std::uint32_t document = DocumentOf(documents, k);
    if (SameDocumentSpan(documents, document, k, end - 1))
    {
      hits.push_back({ document, k, end - 1, 0 });
    }
  }
  return hits;
}

} // namespace mocap
