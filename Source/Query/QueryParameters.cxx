// SPDX-License-Identifier: BSD-3-Clause
#include "Query/QueryParameters.h"

namespace mocap
{
namespace
{
namespace p = parameters;
using O = QueryOptions;

// The automatic choice's numbers, for queries and templates alike.
constexpr double MostSearches = 64;
constexpr double MostAutomaticFeatures = 64;

// The spellings of `values`, as `name` spells each (QueryModeName, QueryRankingName).
template <typename Value>
std::vector<std::string> Spellings(
  const std::vector<Value>& values, std::string_view (*name)(Value))
{
  std::vector<std::string> spellings;
  for (const Value value : values)
  {
    spellings.emplace_back(name(value));
  }
  return spellings;
}

Parameter<O> FixedPositionsParameter()
{
  Parameter<O> entry{ "fixed-positions", "FixedPositions", 0,
    "query segment positions that may not mismatch, comma-separated; negative from the end "
    "(0,-1: first and last)",
    ParameterKind::Text, 0, 0, {}, "none", {}, {} };
  entry.Get = [](const O& options)
  {
    std::string text;
    for (const int position : options.FixedPositions)
    {
      text += (text.empty() ? "" : ",") + std::to_string(position);
    }
    return text;
  };
  entry.Set =
    [](O& options, const std::string& text, const std::string& name, Diagnostics& diagnostics)
  {
    if (!ParseFixedPositions(text, options.FixedPositions))
    {
      diagnostics.Expected(name, 0, "positions as integers such as 0,-1", "'" + text + "'");
      return false;
    }
    return true;
  };
  return entry;
}

ParameterTable<O> MakeTable()
{
  return {
    p::Text<O>("features", "Features", 'f',
      "groups or feature identifiers to match on, comma-separated (';' between searches ranked "
      "together), or 'all' for every feature of every index group; empty: chosen from the "
      "example, widening to more mismatches while fewer than 20 hits are found (Retrieval.md, "
      "\"Automatic feature selection\")",
      "chosen from the example", [](O& o) -> std::string& { return o.Features; }),
    p::Choice<O, QueryMode>("mode", "Mode", 'm',
      "exact (every feature of the involved groups fixed), fuzzy (others masked) or adaptive "
      "(fuzzy, database segments merged to the query)",
      Spellings({ QueryMode::Exact, QueryMode::Fuzzy, QueryMode::Adaptive }, QueryModeName),
      { QueryMode::Exact, QueryMode::Fuzzy, QueryMode::Adaptive },
      [](O& o) -> QueryMode& { return o.Mode; }),
    p::Integer<O>("mismatches", "Mismatches", 0,
      "query segments that may disagree completely (at most segments - 2)", 0, 1000,
      [](O& o) -> int& { return o.Mismatches; }),
    FixedPositionsParameter(),
    p::Integer<O>("top", "Top", 'k', "hits to keep; 0 keeps all", 0, 1000000,
      [](O& o) -> int& { return o.Top; }),
    p::Real<O>("min-relevance", "MinimumRelevance", 0,
      "keep hits at least this likely relevant (the calibrated relevance, Retrieval.md "
      "\"Calibrated scores\"); 0 keeps every candidate",
      0, 1, [](O& o) -> double& { return o.MinimumRelevance; }),
    p::Integer<O>("auto-features", "MaximumAutomaticFeatures", 0,
      "without features: the automatic choice keeps at most this many features a search (they "
      "find the candidates; ranking on every feature orders them)",
      1, MostAutomaticFeatures, [](O& o) -> int& { return o.Choice.MaximumFeatures; }),
    p::Integer<O>("searches", "Searches", 0,
      "without features: this many searches, each on the next auto-features features of the "
      "automatic choice; the union of their candidates is ranked (more find more, and cost more)",
      1, MostSearches, [](O& o) -> int& { return o.Searches; }),
    p::Real<O>("activity-weighting", "ActivityWeighting", 0,
      "ranking on traces: each feature counts (activity / the highest)^this, its activity how "
      "fast its body parts move in the example, times the variation-weighting factor",
      0, 10, [](O& o) -> double& { return o.ActivityWeighting; }),
    p::Real<O>("variation-weighting", "VariationWeighting", 0,
      "ranking on traces: each feature counts (variation / the highest)^this too, its variation "
      "the standard deviation of its trace over the example (a posture held throughout counts "
      "little); both 0 count every feature alike",
      0, 10, [](O& o) -> double& { return o.VariationWeighting; }),
    p::Choice<O, QueryRanking>("rank", "Ranking", 0,
      "traces (a DTW against the example on how decisively every feature of every index group "
      "holds, the index's traces; on their codes for an index without traces), all (the DTW on "
      "every feature's codes) or chosen (on the matched features' codes only)",
      Spellings({ QueryRanking::Traces, QueryRanking::AllFeatures, QueryRanking::ChosenFeatures },
        QueryRankingName),
      { QueryRanking::Traces, QueryRanking::AllFeatures, QueryRanking::ChosenFeatures },
      [](O& o) -> QueryRanking& { return o.Ranking; }),
    p::Choice<O, FeatureOrder>("auto-order", "AutomaticFeatureOrder", 0,
      "without features: which decisive features the automatic choice keeps first: activity "
      "(those whose body parts move most in the example) or steadiness (the longest shortest "
      "run)",
      { "activity", "steadiness" }, { FeatureOrder::Activity, FeatureOrder::Steadiness },
      [](O& o) -> FeatureOrder& { return o.Choice.Order; }),
    p::Switch<O>("mirror", "Mirror", 0,
      "also query with the example mirrored left to right, so a left kick finds right kicks "
      "too; hits of both are ranked together",
      [](O& o) -> bool& { return o.Mirror; }),
    p::Real<O>("length-penalty", "LengthPenalty", 0,
      "added to a hit's ranking cost per unit of |log(hit length / example length)|: snippets "
      "far shorter or longer than the example rank lower; 0 turns it off (Retrieval.md, "
      "\"Distractors\")",
      0, 1, [](O& o) -> double& { return o.LengthPenalty; }),
  };
}

ParameterTable<TemplateOptions> MakeTemplateTable()
{
  using T = TemplateOptions;
  return {
    p::Real<T>("mask-deviation", "MaskDeviation", 0,
      "learn: a cell whose examples spread (standard deviation) by this much or more is masked", 0,
      1, [](T& o) -> double& { return o.MaskDeviation; }),
    p::Integer<T>("searches", "Searches", 0, "learn: searches the template's candidates come from",
      1, MostSearches, [](T& o) -> int& { return o.Searches; }),
    p::Integer<T>("auto-features", "MaximumAutomaticFeatures", 0, "learn: features a search", 1,
      MostAutomaticFeatures, [](T& o) -> int& { return o.Choice.MaximumFeatures; }),
  };
}
}

const ParameterTable<TemplateOptions>& TemplateParameters()
{
  static const ParameterTable<TemplateOptions> table = MakeTemplateTable();
  return table;
}

const ParameterTable<QueryOptions>& QueryParameters()
{
  static const ParameterTable<QueryOptions> table = MakeTable();
  return table;
}

} // namespace mocap
