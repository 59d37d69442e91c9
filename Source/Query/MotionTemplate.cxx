// SPDX-License-Identifier: BSD-3-Clause
#include "Query/MotionTemplate.h"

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
  int count = 0;
  for (const std::vector<std::string>& features : this->GroupFeatures)
  {
    count += static_cast<int>(features.size());
  }
  return count;
}

double MotionTemplate::Seconds() const
{
  return this->Columns / TraceRate;
}

double MotionTemplate::MaskedFraction() const
{
  if (this->Weights.empty())
  {
    return 0;
  }
  const auto masked = std::count(this->Weights.begin(), this->Weights.end(), 0.0f);
  return static_cast<double>(masked) / this->Weights.size();
}

namespace
{
// Frames [First, Last] of an example as 0-1 values over every group's features, column-major.
std::vector<float> ExampleMatrix(const ExampleFeatures& example, int& columns)
{
  int features = 0;
  for (const FeatureTrace& trace : example.Traces)
  {
    features += trace.Features;
  }
  const int from = TraceColumn(example.First, example.FrameRate);
  const int to = TraceColumn(example.Last, example.FrameRate);
  columns = to - from + 1;
  std::vector<float> values(static_cast<std::size_t>(columns) * features);
  for (int c = 0; c < columns; ++c)
  {
    int offset = 0;
    for (const FeatureTrace& trace : example.Traces)
    {
      const int column = std::min(from + c, trace.Columns - 1);
      for (int f = 0; f < trace.Features; ++f)
      {
        values[static_cast<std::size_t>(c) * features + offset + f] =
          trace.Column(column)[f] / 255.0f;
      }
      offset += trace.Features;
    }
  }
  return values;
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
  const int features = learnt.FeatureCount();
  learnt.SearchFeatures = ChooseFeatures(described, options.Choice).Features;
  learnt.Examples = static_cast<int>(described.size());

  std::vector<std::vector<float>> matrices(described.size());
  std::vector<int> columns(described.size());
  for (std::size_t e = 0; e < described.size(); ++e)
  {
    matrices[e] = ExampleMatrix(described[e], columns[e]);
  }
  // The reference: the example of median length, so the template keeps a typical duration.
  std::vector<std::size_t> byLength(described.size());
  for (std::size_t e = 0; e < byLength.size(); ++e)
  {
    byLength[e] = e;
  }
  std::sort(byLength.begin(), byLength.end(),
    [&](std::size_t a, std::size_t b) { return columns[a] < columns[b]; });
  const std::size_t reference = byLength[byLength.size() / 2];
  learnt.Columns = columns[reference];
  learnt.Values = matrices[reference];
  learnt.Weights.assign(learnt.Values.size(), 1.0f);

  const std::size_t cells = learnt.Values.size();
  for (int round = 0; round < std::max(1, options.Iterations); ++round)
  {
    // Each example's values warped onto the template's columns: the mean of the example columns
    // the path pairs with each template column.
    std::vector<double> sum(cells, 0.0), squares(cells, 0.0);
    for (std::size_t e = 0; e < described.size(); ++e)
    {
      const TraceSpan onto{ nullptr, learnt.Values.data(), nullptr, learnt.Columns, features };
      const TraceSpan example{ nullptr, matrices[e].data(), nullptr, columns[e], features };
      std::vector<double> warped(cells, 0.0);
      std::vector<int> pairs(learnt.Columns, 0);
      for (const auto& [i, j] : TracePath(onto, example))
      {
        for (int f = 0; f < features; ++f)
        {
          warped[static_cast<std::size_t>(i) * features + f] +=
            matrices[e][static_cast<std::size_t>(j) * features + f];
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
    const double count = static_cast<double>(described.size());
    for (std::size_t cell = 0; cell < cells; ++cell)
    {
      const double mean = sum[cell] / count;
      const double deviation = std::sqrt(std::max(0.0, squares[cell] / count - mean * mean));
      learnt.Values[cell] = static_cast<float>(mean);
      learnt.Weights[cell] = static_cast<float>(
        std::clamp(1.0 - deviation / std::max(1e-9, options.MaskDeviation), 0.0, 1.0));
    }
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
  bool same = motionTemplate.Groups.size() == database.Groups.size();
  for (std::size_t g = 0; g < database.Groups.size(); ++g)
  {
    ours += (g ? ";" : "") + database.Groups[g].Name;
    same = same && g < motionTemplate.GroupFeatures.size() &&
      motionTemplate.GroupFeatures[g] == database.Groups[g].Selection.Ids();
  }
  if (!same)
  {
    diagnostics.Expected(path, 0,
      "a template of the index's feature groups (" + ours + "; learn it on this index)",
      "one of " + theirs);
  }
  return same;
}

namespace
{
constexpr std::string_view TemplateMagic = "mocap-template";
constexpr int TemplateVersion = 1;

std::string JoinedIds(const std::vector<std::string>& ids)
{
  std::string text;
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    text += (i ? "," : "") + ids[i];
  }
  return text;
}

void AppendMatrix(
  std::string& text, const char* name, const std::vector<float>& values, int columns, int features)
{
  text += name;
  text += '\n';
  char number[16];
  for (int c = 0; c < columns; ++c)
  {
    for (int f = 0; f < features; ++f)
    {
      std::snprintf(number, sizeof(number), f ? " %.3f" : "%.3f",
        values[static_cast<std::size_t>(c) * features + f]);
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
  const int features = motionTemplate.FeatureCount();
  AppendMatrix(text, "values", motionTemplate.Values, motionTemplate.Columns, features);
  AppendMatrix(text, "weights", motionTemplate.Weights, motionTemplate.Columns, features);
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
    std::vector<std::string> features;
    for (std::size_t start = 0; start <= ids.size();)
    {
      const std::size_t comma = std::min(ids.find(',', start), ids.size());
      features.emplace_back(ids.substr(start, comma - start));
      start = comma + 1;
    }
    if (ids.empty() || features.size() > static_cast<std::size_t>(MaximumIndexFeatures))
    {
      in.Fail("a group name and 1 to " + std::to_string(MaximumIndexFeatures) +
          " comma-separated features",
        ids.empty() ? "none" : std::to_string(features.size()) + " features");
      return false;
    }
    motionTemplate.GroupFeatures.push_back(std::move(features));
  }
  const int features = motionTemplate.FeatureCount();
  const std::size_t cells = static_cast<std::size_t>(columns) * features;
  for (auto [name, matrix] : { std::pair{ "values", &motionTemplate.Values },
         std::pair{ "weights", &motionTemplate.Weights } })
  {
    if (!keyword(name))
    {
      return false;
    }
    matrix->resize(cells);
    for (std::size_t cell = 0; cell < cells; ++cell)
    {
      if (cell % features == 0)
      {
        in.SkipWhitespace();
      }
      double value = 0;
      if (!in.Number(value, std::string("a value from 0 to 1 of the ") + name))
      {
        return false;
      }
      if (value < 0 || value > 1)
      {
        in.Fail(std::string("a value from 0 to 1 of the ") + name, std::to_string(value));
        return false;
      }
      (*matrix)[cell] = static_cast<float>(value);
      if (cell % features == static_cast<std::size_t>(features - 1) && !in.AtLineEnd())
      {
        in.FailAtWord(std::to_string(features) + " values a line");
        return false;
      }
    }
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
  std::string target;
  return ResolveOutputPath(path, target, diagnostics) &&
    WriteFileAtomically(target, SerializeTemplate(motionTemplate), diagnostics, "the template");
}

bool LoadTemplate(const std::string& path, MotionTemplate& motionTemplate, Diagnostics& diagnostics)
{
  std::string text;
  return ReadFileText(path, text, diagnostics) &&
    ParseTemplate(text, path, motionTemplate, diagnostics);
}

} // namespace mocap
