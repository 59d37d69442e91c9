// SPDX-License-Identifier: BSD-3-Clause
#include "Query/MotionTemplate.h"

#include "Core/AtomicOutput.h"
#include "Core/FileText.h"
#include "Core/Motion.h"
#include "Core/TextCursor.h"
#include "Index/IndexFile.h"
#include "Query/TraceDtw.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace mocap
{

int MotionTemplate::FeatureCount() const
{
  return static_cast<int>(this->Features.size());
}

double MotionTemplate::Seconds() const
{
  return this->Columns / TraceRate;
}

double MotionTemplate::MaskedFraction() const
{
  if (this->Reliable.empty())
  {
    return 0;
  }
  const auto masked = std::count(this->Reliable.begin(), this->Reliable.end(), std::uint8_t(0));
  return static_cast<double>(masked) / this->Reliable.size();
}

FeatureTrace MotionTemplate::AsTrace() const
{
  const int features = this->FeatureCount();
  FeatureTrace trace = FeatureTrace::Zero(features, this->Columns);
  for (int c = 0; c < this->Columns; ++c)
  {
    for (int f = 0; f < features; ++f)
    {
      trace.Column(c)[f] = static_cast<std::uint8_t>(
        std::lround(this->Values[static_cast<std::size_t>(c) * features + f] * 255.0f));
    }
  }
  return trace;
}

std::vector<std::uint8_t> MotionTemplate::Mask() const
{
  const int features = this->FeatureCount();
  FeatureTrace mask = FeatureTrace::Zero(features, this->Columns);
  for (int c = 0; c < this->Columns; ++c)
  {
    for (int f = 0; f < features; ++f)
    {
      mask.Column(c)[f] = this->Reliable[static_cast<std::size_t>(c) * features + f] ? 255 : 0;
    }
  }
  return mask.Values;
}

namespace
{
// Frames [First, Last] of an example: their trace columns, every group's features.
FeatureTrace ExampleColumns(const ExampleFeatures& example)
{
  const FeatureTrace& trace = example.Trace;
  const int from = std::min(TraceColumn(example.First, example.FrameRate), trace.Columns - 1);
  const int to = std::min(TraceColumn(example.Last, example.FrameRate), trace.Columns - 1);
  FeatureTrace columns = FeatureTrace::Zero(trace.Features, std::max(0, to - from + 1));
  std::copy(trace.Column(from), trace.Column(from) + columns.Values.size(), columns.Values.begin());
  return columns;
}

TraceSpan SpanOf(const FeatureTrace& trace)
{
  return { trace.Data(), nullptr, trace.Columns, trace.Stride, trace.Features };
}
}

bool LearnTemplate(const MotionDatabase& database, const std::vector<TemplateExample>& examples,
  const TemplateOptions& options, MotionTemplate& learnt, Diagnostics& diagnostics)
{
  learnt = MotionTemplate();
  if (examples.empty())
  {
    diagnostics.Error("template", 0, "expected at least one example, found none");
    return false;
  }
  std::vector<ExampleFeatures> described(examples.size());
  for (std::size_t e = 0; e < examples.size(); ++e)
  {
    if (!DescribeExample(database, *examples[e].Clip, examples[e].First, examples[e].Last,
          described[e], diagnostics))
    {
      return false;
    }
  }
  LearnTemplateOf(database, described, options, learnt);
  return true;
}

void LearnTemplateOf(const MotionDatabase& database, const std::vector<ExampleFeatures>& described,
  const TemplateOptions& options, MotionTemplate& learnt)
{
  learnt = MotionTemplate();
  for (const FeatureGroupIndex& group : database.Groups)
  {
    learnt.Groups.push_back(group.Name);
    learnt.GroupFeatures.push_back(group.Selection.Ids());
  }
  learnt.Features = database.TraceFeatures.Ids();
  const int features = learnt.FeatureCount();
  learnt.SearchFeatures = ChooseSearches(described, options.Choice, options.Searches).Features;
  learnt.Activity.assign(features, 0.0);
  for (const ExampleFeatures& example : described)
  {
    for (int f = 0; f < features && f < static_cast<int>(example.TraceActivity.size()); ++f)
    {
      learnt.Activity[f] += example.TraceActivity[f] / described.size();
    }
  }
  learnt.Examples = static_cast<int>(described.size());

  std::vector<FeatureTrace> examples;
  for (const ExampleFeatures& example : described)
  {
    examples.push_back(ExampleColumns(example));
  }
  // The reference: the example of median length, so the template keeps a typical duration.
  std::vector<std::size_t> byLength(examples.size());
  for (std::size_t e = 0; e < byLength.size(); ++e)
  {
    byLength[e] = e;
  }
  std::sort(byLength.begin(), byLength.end(),
    [&](std::size_t a, std::size_t b) { return examples[a].Columns < examples[b].Columns; });
  FeatureTrace reference = examples[byLength[byLength.size() / 2]];
  learnt.Columns = reference.Columns;
  const std::size_t cells = static_cast<std::size_t>(learnt.Columns) * features;
  learnt.Values.assign(cells, 0.0f);
  learnt.Reliable.assign(cells, 1);
  for (int round = 0; round < std::max(1, options.Iterations); ++round)
  {
    // Each example's values warped onto the reference's columns: the mean of the example columns
    // the path pairs with each reference column.
    std::vector<double> sum(cells, 0.0), squares(cells, 0.0);
    for (const FeatureTrace& example : examples)
    {
      std::vector<double> warped(cells, 0.0);
      std::vector<int> pairs(learnt.Columns, 0);
      for (const auto& [i, j] : TracePath(SpanOf(reference), SpanOf(example)))
      {
        for (int f = 0; f < features; ++f)
        {
          warped[static_cast<std::size_t>(i) * features + f] += example.Column(j)[f] / 255.0;
        }
        ++pairs[i];
      }
      for (std::size_t cell = 0; cell < cells; ++cell)
      {
        const double value = warped[cell] / std::max(1, pairs[cell / features]);
        sum[cell] += value;
        squares[cell] += value * value;
      }
    }
    const double count = static_cast<double>(examples.size());
    for (std::size_t cell = 0; cell < cells; ++cell)
    {
      const double mean = sum[cell] / count;
      const double deviation = std::sqrt(std::max(0.0, squares[cell] / count - mean * mean));
      learnt.Values[cell] = static_cast<float>(mean);
      learnt.Reliable[cell] = deviation < options.MaskDeviation;
    }
    // The next round aligns to the mean.
    reference = learnt.AsTrace();
  }
}

bool CheckTemplateMatches(const MotionTemplate& motionTemplate, const MotionDatabase& database,
  const std::string& path, Diagnostics& diagnostics)
{
  std::string theirs, ours;
  for (std::size_t g = 0; g < motionTemplate.Groups.size(); ++g)
  {
    theirs += (g ? ";" : "") + motionTemplate.Groups[g];
  }
  bool same = motionTemplate.Groups.size() == database.Groups.size() &&
    motionTemplate.Features == database.TraceFeatures.Ids();
  for (std::size_t g = 0; g < database.Groups.size(); ++g)
  {
    ours += (g ? ";" : "") + database.Groups[g].Name;
    same = same && g < motionTemplate.GroupFeatures.size() &&
      motionTemplate.GroupFeatures[g] == database.Groups[g].Selection.Ids();
  }
  if (!same)
  {
    diagnostics.Expected(path, 0,
      "a template of the index's feature groups and trace features (" + ours +
        "; learn it on this index)",
      "one of " + theirs);
  }
  return same;
}

namespace
{
constexpr std::string_view TemplateMagic = "mocap-template";
constexpr int TemplateVersion = 1;

std::vector<std::string> SplitIds(std::string_view ids)
{
  std::vector<std::string> split;
  for (std::size_t start = 0; !ids.empty() && start <= ids.size();)
  {
    const std::size_t comma = std::min(ids.find(',', start), ids.size());
    split.emplace_back(ids.substr(start, comma - start));
    start = comma + 1;
  }
  return split;
}

std::string JoinedIds(const std::vector<std::string>& ids)
{
  std::string text;
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    text += (i ? "," : "") + ids[i];
  }
  return text;
}

// A matrix a column a line; `format` prints one cell.
template <typename T>
void AppendMatrix(std::string& text, const char* name, const std::vector<T>& values, int columns,
  int features, const char* format)
{
  text += name;
  text += '\n';
  char number[16];
  for (int c = 0; c < columns; ++c)
  {
    for (int f = 0; f < features; ++f)
    {
      std::snprintf(
        number, sizeof(number), format, values[static_cast<std::size_t>(c) * features + f]);
      text += f ? " " : "";
      text += number;
    }
    text += '\n';
  }
}
}

std::string SerializeTemplate(const MotionTemplate& motionTemplate)
{
  std::string text = std::string(TemplateMagic) + " " + std::to_string(TemplateVersion) + "\n";
  text +=
    "label " + (motionTemplate.Label.empty() ? std::string("-") : motionTemplate.Label) + "\n";
  text += "examples " + std::to_string(motionTemplate.Examples) + "\n";
  text += "search " + motionTemplate.SearchFeatures + "\n";
  text += "rate " + std::to_string(static_cast<int>(TraceRate)) + "\n";
  text += "columns " + std::to_string(motionTemplate.Columns) + "\n";
  text += "groups " + std::to_string(motionTemplate.Groups.size()) + "\n";
  for (std::size_t g = 0; g < motionTemplate.Groups.size(); ++g)
  {
    text +=
      "group " + motionTemplate.Groups[g] + " " + JoinedIds(motionTemplate.GroupFeatures[g]) + "\n";
  }
  text += "features " + JoinedIds(motionTemplate.Features) + "\n";
  const int features = motionTemplate.FeatureCount();
  AppendMatrix(text, "activity", motionTemplate.Activity, 1, features, "%.4g");
  AppendMatrix(text, "values", motionTemplate.Values, motionTemplate.Columns, features, "%.3f");
  AppendMatrix(text, "reliable", motionTemplate.Reliable, motionTemplate.Columns, features, "%d");
  char checksum[40];
  std::snprintf(checksum, sizeof(checksum), "checksum %016" PRIx64 "\n", IndexChecksum(text));
  return text + checksum;
}

bool ParseTemplate(std::string_view text, const std::string& path, MotionTemplate& motionTemplate,
  Diagnostics& diagnostics)
{
  motionTemplate = MotionTemplate();
  // The checksum line first: a damaged or edited file is refused before any value is read.
  const std::size_t lastLine = text.rfind("\nchecksum ");
  if (lastLine == std::string_view::npos)
  {
    diagnostics.Expected(path, 0, "a motion template ending in a checksum line", "none");
    return false;
  }
  const std::string_view body = text.substr(0, lastLine + 1);
  char expected[17];
  std::snprintf(expected, sizeof(expected), "%016" PRIx64, IndexChecksum(body));
  const std::size_t lineOfChecksum = std::count(body.begin(), body.end(), '\n') + 1;
  std::string_view written = text.substr(lastLine + 10);
  while (!written.empty() && (written.back() == '\n' || written.back() == '\r'))
  {
    written.remove_suffix(1);
  }
  if (written != expected)
  {
    diagnostics.Expected(path, lineOfChecksum,
      "the checksum of the lines before it (the file is damaged or was edited)",
      std::string(written));
    return false;
  }

  TextCursor in(body, path, diagnostics);
  const auto keyword = [&](std::string_view word)
  {
    in.SkipWhitespace();
    return in.Keyword(word);
  };
  long version = 0, examples = 0, rate = 0, columns = 0, groups = 0;
  if (!keyword(TemplateMagic) || !in.Integer(version, "the template format version"))
  {
    return false;
  }
  if (version != TemplateVersion)
  {
    in.Fail("template format version " + std::to_string(TemplateVersion), std::to_string(version));
    return false;
  }
  if (!keyword("label"))
  {
    return false;
  }
  motionTemplate.Label = std::string(in.RestOfLine());
  if (motionTemplate.Label == "-")
  {
    motionTemplate.Label.clear();
  }
  if (!keyword("examples") || !in.Integer(examples, "the number of examples") || !keyword("search"))
  {
    return false;
  }
  motionTemplate.SearchFeatures = std::string(in.RestOfLine());
  if (!keyword("rate") || !in.Integer(rate, "the column rate"))
  {
    return false;
  }
  if (rate != static_cast<long>(TraceRate))
  {
    in.Fail("a column rate of " + std::to_string(static_cast<int>(TraceRate)) + " Hz",
      std::to_string(rate));
    return false;
  }
  if (!keyword("columns") || !in.Integer(columns, "the number of columns") || !keyword("groups") ||
    !in.Integer(groups, "the number of groups"))
  {
    return false;
  }
  // Bounds before anything is allocated: a template is a few seconds of one motion.
  constexpr long MaximumColumns = 100000;
  if (examples < 1 || columns < 1 || columns > MaximumColumns || groups < 1 ||
    groups > static_cast<long>(MaximumIndexGroups))
  {
    in.Fail("at least one example, 1 to " + std::to_string(MaximumColumns) + " columns and 1 to " +
        std::to_string(MaximumIndexGroups) + " groups",
      std::to_string(examples) + " examples, " + std::to_string(columns) + " columns, " +
        std::to_string(groups) + " groups");
    return false;
  }
  motionTemplate.Examples = static_cast<int>(examples);
  motionTemplate.Columns = static_cast<int>(columns);
  for (long g = 0; g < groups; ++g)
  {
    if (!keyword("group"))
    {
      return false;
    }
    motionTemplate.Groups.emplace_back(in.Word());
    const std::string_view ids = in.Word();
    std::vector<std::string> features = SplitIds(ids);
    if (ids.empty() || features.size() > static_cast<std::size_t>(MaximumIndexFeatures))
    {
      in.Fail("a group name and 1 to " + std::to_string(MaximumIndexFeatures) +
          " comma-separated features",
        ids.empty() ? "none" : std::to_string(features.size()) + " features");
      return false;
    }
    motionTemplate.GroupFeatures.push_back(std::move(features));
  }
  if (!keyword("features"))
  {
    return false;
  }
  motionTemplate.Features = SplitIds(in.Word());
  const int features = motionTemplate.FeatureCount();
  if (features < 1 || features > 64 * 64)
  {
    in.Fail("the values' features, comma-separated", "none");
    return false;
  }
  const std::size_t cells = static_cast<std::size_t>(columns) * features;
  // The features' activity (speeds, not negative), a line.
  const auto readActivity = [&]
  {
    if (!keyword("activity"))
    {
      return false;
    }
    in.SkipWhitespace();
    for (int f = 0; f < features; ++f)
    {
      double value = 0;
      if (!in.Number(value, "a feature's activity (a speed, at least 0)"))
      {
        return false;
      }
      if (value < 0)
      {
        in.Fail("a feature's activity (a speed, at least 0)", QuoteNumber(value));
        return false;
      }
      motionTemplate.Activity[f] = value;
    }
    if (!in.AtLineEnd())
    {
      in.FailAtWord(std::to_string(features) + " values a line");
      return false;
    }
    return true;
  };
  // Values 0 to 1, then the mask: 1 reliable, 0 masked.
  const auto readMatrix = [&](const char* name, bool binary, auto store)
  {
    if (!keyword(name))
    {
      return false;
    }
    const std::string what = binary ? std::string("0 or 1 in the mask") : "a value from 0 to 1";
    for (std::size_t cell = 0; cell < cells; ++cell)
    {
      if (cell % features == 0)
      {
        in.SkipWhitespace();
      }
      double value = 0;
      if (!in.Number(value, what))
      {
        return false;
      }
      if (value < 0 || value > 1 || (binary && value != 0 && value != 1))
      {
        in.Fail(what, QuoteNumber(value));
        return false;
      }
      store(cell, value);
      if (cell % features == static_cast<std::size_t>(features - 1) && !in.AtLineEnd())
      {
        in.FailAtWord(std::to_string(features) + " values a line");
        return false;
      }
    }
    return true;
  };
  motionTemplate.Values.resize(cells);
  motionTemplate.Reliable.resize(cells);
  motionTemplate.Activity.resize(features);
  if (!readActivity() ||
    !readMatrix("values", false,
      [&](std::size_t cell, double value)
      { motionTemplate.Values[cell] = static_cast<float>(value); }) ||
    !readMatrix("reliable", true,
      [&](std::size_t cell, double value) { motionTemplate.Reliable[cell] = value == 1; }))
  {
    return false;
  }
  in.SkipWhitespace();
  if (!in.AtEnd())
  {
    in.FailAtWord("the checksum line after the weights");
    return false;
  }
  return true;
}

bool SaveTemplate(
  const MotionTemplate& motionTemplate, const std::string& path, Diagnostics& diagnostics)
{
  return WriteFileAtomically(path, SerializeTemplate(motionTemplate), diagnostics, "the template");
}

bool LoadTemplate(const std::string& path, MotionTemplate& motionTemplate, Diagnostics& diagnostics)
{
  std::string text;
  return ReadFileText(path, text, diagnostics) &&
    ParseTemplate(text, path, motionTemplate, diagnostics);
}

} // namespace mocap
