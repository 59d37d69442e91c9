// SPDX-License-Identifier: BSD-3-Clause
#include "Index/MotionDatabase.h"

#include "Core/FileText.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"

#include <algorithm>
#include <unordered_set>

namespace mocap
{

std::vector<std::string> MotionDatabase::DefaultGroups(char set)
{
  // Set C beside either set: what neither sees. Travel is searched when the example travels,
  // the torso's lean when the choice takes it (a bow).
  if (set == 'B')
  {
    return { "B.upper", "B.lower", "B.mix", "C.travel", "C.posture" };
  }
  return { "A.lower", "A.upper", "A.mix", "C.travel", "C.posture" };
}

std::vector<std::string> MotionDatabase::ParseGroups(const std::string& text, char set)
{
  std::vector<std::string> groups;
  std::size_t start = 0;
  while (start <= text.size())
  {
    const std::size_t end = std::min(text.find(';', start), text.size());
    if (end > start)
    {
      groups.push_back(text.substr(start, end - start));
    }
    start = end + 1;
  }
  return groups.empty() ? DefaultGroups(set) : groups;
}

bool MotionDatabase::Configure(const std::vector<std::string>& groupSpecs, char defaultSet,
  QuirkVariant variant, Diagnostics& diagnostics)
{
  this->Variant = variant;
  this->Documents.clear();
  this->Groups.clear();
  // Each group costs a segmentation of every document: a bound keeps a typo from multiplying it.
  if (groupSpecs.size() > MaximumIndexGroups)
  {
    diagnostics.Error("groups", 0,
      "expected at most " + std::to_string(MaximumIndexGroups) + " feature groups, found " +
        std::to_string(groupSpecs.size()));
    return false;
  }
  for (const std::string& spec : groupSpecs)
  {
    FeatureGroupIndex group;
    group.Name = spec;
    if (!ParseFeatureSelection(spec, defaultSet, group.Selection, diagnostics))
    {
      return false;
    }
    const int features = static_cast<int>(group.Selection.Features.size());
    if (features > MaximumIndexFeatures)
    {
      diagnostics.Error("index", 0,
        "expected at most " + std::to_string(MaximumIndexFeatures) +
          " features per index group, found " + std::to_string(features) + " in '" + spec + "'");
      return false;
    }
    group.Selection.Variant = variant;
    group.Index = InvertedIndex(features);
    this->Groups.push_back(std::move(group));
  }
  if (this->Groups.empty())
  {
    diagnostics.Error("index", 0, "expected at least one feature group, found none");
    return false;
  }
  this->TraceFeatures.Features.clear();
  for (const FeatureDefinition& feature : FeatureCatalog())
  {
    this->TraceFeatures.Features.push_back(&feature);
  }
  this->TraceFeatures.Variant = variant;
  return true;
}

bool MotionDatabase::ComputeGroupFeatures(const Motion& motion,
  std::vector<FeatureMatrix>& matrices, Diagnostics& diagnostics, FeatureTrace* trace) const
{
  matrices.assign(this->Groups.size(), FeatureMatrix());
  if (!trace)
  {
    for (std::size_t g = 0; g < this->Groups.size(); ++g)
    {
      if (!ComputeFeatures(motion, this->Groups[g].Selection, matrices[g], diagnostics))
      {
        return false;
      }
    }
    return true;
  }
  // Each feature is evaluated once: the trace features the skeleton has the roles of (all but
  // for rigs without some role; the others' traces stay 0), the groups' bits taken from them.
  FeatureSelection available;
  available.Variant = this->TraceFeatures.Variant;
  for (const FeatureDefinition* feature : this->TraceFeatures.Features)
  {
    if (MissingRoles(motion.Skel, feature->RolesUsed()).empty())
    {
      available.Features.push_back(feature);
    }
  }
  FeatureMatrix traced;
  FeatureTrace some;
  if (!ComputeFeatures(motion, available, traced, diagnostics, &some))
  {
    return false;
  }
  *trace = FeatureTrace::Zero(static_cast<int>(this->TraceFeatures.Features.size()), some.Columns);
  for (std::size_t f = 0; f < available.Features.size(); ++f)
  {
    const int to = this->TraceFeatureIndex(available.Features[f]->Id);
    for (int c = 0; c < some.Columns; ++c)
    {
      trace->Column(c)[to] = some.Column(c)[f];
    }
  }
  for (std::size_t g = 0; g < this->Groups.size(); ++g)
  {
    const FeatureSelection& selection = this->Groups[g].Selection;
    FeatureMatrix& matrix = matrices[g];
    const int count = static_cast<int>(selection.Features.size());
    matrix.Ids = selection.Ids();
    matrix.FrameCount = traced.FrameCount;
    matrix.Bits.assign(static_cast<std::size_t>(traced.FrameCount) * count, 0);
    matrix.Codes.assign(traced.FrameCount, 0);
    for (int f = 0; f < count; ++f)
    {
      const int from = traced.Find(std::string(selection.Features[f]->Id));
      if (from < 0)
      {
        // A group feature the skeleton lacks roles for: its own evaluation reports them.
        return ComputeFeatures(motion, selection, matrix, diagnostics);
      }
      for (int t = 0; t < traced.FrameCount; ++t)
      {
        const std::uint8_t bit = traced.Bit(t, from);
        matrix.Bits[static_cast<std::size_t>(t) * count + f] = bit;
        matrix.Codes[t] |= static_cast<std::uint64_t>(bit) << f;
      }
    }
  }
  return true;
}

int MotionDatabase::TraceFeatureIndex(std::string_view id) const
{
  const auto& features = this->TraceFeatures.Features;
  for (std::size_t f = 0; f < features.size(); ++f)
  {
    if (features[f]->Id == id)
    {
      return static_cast<int>(f);
    }
  }
  return -1;
}

int MotionDatabase::FeatureCount() const
{
  int count = 0;
  for (const FeatureGroupIndex& group : this->Groups)
  {
    count += static_cast<int>(group.Selection.Features.size());
  }
  return count;
}

bool MotionDatabase::Segment(const Motion& motion,
  std::vector<std::vector<mocap::Segment>>& perGroup, Diagnostics& diagnostics,
  FeatureTrace* trace) const
{
  perGroup.clear();
  std::vector<FeatureMatrix> matrices;
  if (!this->ComputeGroupFeatures(motion, matrices, diagnostics, trace))
  {
    return false;
  }
  for (const FeatureMatrix& matrix : matrices)
  {
    perGroup.push_back(SegmentCodes(matrix.Codes));
  }
  return true;
}

void MotionDatabase::Append(IndexedDocument document,
  const std::vector<std::vector<mocap::Segment>>& perGroup, FeatureTrace trace)
{
  for (std::size_t g = 0; g < this->Groups.size(); ++g)
  {
    FeatureGroupIndex& group = this->Groups[g];
    group.Index.AppendDocument(perGroup[g]);
    group.Starts.push_back(group.Index.SegmentCount());
  }
  this->Documents.push_back(std::move(document));
  this->Envelopes.push_back(trace.Columns > 0 ? TraceEnvelopes(trace) : FeatureTrace());
  this->Traces.push_back(std::move(trace));
}

bool MotionDatabase::HasTraces() const
{
  if (this->Traces.size() != this->Documents.size())
  {
    return false;
  }
  const int features = static_cast<int>(this->TraceFeatures.Features.size());
  for (std::size_t d = 0; d < this->Documents.size(); ++d)
  {
    const FeatureTrace& trace = this->Traces[d];
    if (trace.Features != features ||
      trace.Columns != TraceColumns(this->Documents.FrameCount(d), this->Documents.FrameRate(d)))
    {
      return false;
    }
  }
  return true;
}

std::size_t MotionDatabase::AppendDocumentsOf(const MotionDatabase& other, std::size_t first)
{
  // Copies: appending moves this database's documents.
  std::unordered_set<std::string> present;
  for (std::size_t d = 0; d < this->Documents.size(); ++d)
  {
    present.emplace(this->Documents.Path(d));
  }
  std::size_t added = 0;
  for (std::size_t d = first; d < other.Documents.size(); ++d)
  {
    if (present.emplace(other.Documents.Path(d)).second)
    {
      this->AppendDocumentOf(other, d);
      ++added;
    }
  }
  return added;
}

void MotionDatabase::AppendDocumentOf(const MotionDatabase& other, std::size_t d)
{
  std::vector<std::vector<mocap::Segment>> perGroup(other.Groups.size());
  for (std::size_t g = 0; g < other.Groups.size(); ++g)
  {
    const FeatureGroupIndex& group = other.Groups[g];
    const ArrayView<std::uint32_t> starts = group.Index.SegmentStarts();
    const ArrayView<std::uint32_t> codes = group.Index.SegmentCodes();
    for (std::uint32_t i = group.Starts[d]; i < group.Starts[d + 1]; ++i)
    {
      const int end = i + 1 < group.Starts[d + 1] ? static_cast<int>(starts[i + 1])
                                                  : other.Documents.FrameCount(d);
      perGroup[g].push_back(
        { static_cast<int>(starts[i]), end - static_cast<int>(starts[i]), codes[i] });
    }
  }
  // The trace copied: `other`'s file may close before this database does.
  this->Append(other.Documents[d], perGroup,
    d < other.Traces.size() ? other.Traces[d].Owned() : FeatureTrace());
}

bool MotionDatabase::CheckGroup(std::size_t g, Diagnostics& diagnostics) const
{
  const std::size_t section = this->Groups[g].Section;
  return !this->Storage || section == FeatureGroupIndex::NoSection ||
    this->Storage->CheckSection(section, diagnostics);
}

namespace
{
// Checks the blocks of the mapped traces (or envelopes) of `documents` (IndexStorage.h).
bool CheckViewed(const IndexStorage* storage, const std::vector<FeatureTrace>& traces,
  const std::vector<std::uint32_t>& documents, Diagnostics& diagnostics)
{
  for (const std::uint32_t d : documents)
  {
    const FeatureTrace* trace = d < traces.size() ? &traces[d] : nullptr;
    if (storage && trace && trace->Viewed &&
      !storage->Verify(
        storage->OffsetOf(trace->Viewed), std::size_t(trace->Columns) * trace->Stride, diagnostics))
    {
      return false;
    }
  }
  return true;
}
}

bool MotionDatabase::CheckTraces(
  const std::vector<std::uint32_t>& documents, Diagnostics& diagnostics) const
{
  return CheckViewed(this->Storage.get(), this->Traces, documents, diagnostics);
}

bool MotionDatabase::CheckEnvelopes(
  const std::vector<std::uint32_t>& documents, Diagnostics& diagnostics) const
{
  return CheckViewed(this->Storage.get(), this->Envelopes, documents, diagnostics);
}

bool MotionDatabase::CheckDocuments(
  const std::vector<std::size_t>& documents, Diagnostics& diagnostics) const
{
  for (const std::size_t d : documents)
  {
    if (!this->Documents.Check(d, diagnostics))
    {
      return false;
    }
  }
  return true;
}

bool MotionDatabase::CheckAll(Diagnostics& diagnostics) const
{
  if (!this->Storage)
  {
    return true;
  }
  for (std::size_t g = 0; g < this->Groups.size(); ++g)
  {
    if (!this->CheckGroup(g, diagnostics))
    {
      return false;
    }
  }
  return this->Storage->Verify(0, this->Storage->Bytes().size(), diagnostics);
}

bool MotionDatabase::Add(
  const Motion& motion, const std::string& skeletonPath, Diagnostics& diagnostics)
{
  std::vector<std::vector<mocap::Segment>> perGroup;
  FeatureTrace trace;
  if (!this->Segment(motion, perGroup, diagnostics, &trace))
  {
    return false;
  }
  this->Append(
    { motion.SourcePath.empty() ? std::string() : CanonicalPath(motion.SourcePath),
      skeletonPath.empty() ? std::string() : CanonicalPath(skeletonPath), motion.FrameCount,
      motion.FrameRate, std::make_shared<const RoleAssignment>(DescribeRoles(motion.Skel)) },
    perGroup, std::move(trace));
  return true;
}

LoadOptions DocumentLoadOptions(const IndexedDocument& document, LoadOptions base)
{
  base.Path = document.Path;
  base.SkeletonPath = document.SkeletonPath;
  base.StoredRoles = document.Roles ? *document.Roles : RoleAssignment();
  return base;
}

int MotionDatabase::FindDocument(const std::string& path) const
{
  const std::string canonical = CanonicalPath(path);
  for (const std::string* wanted : { &path, &canonical })
  {
    const int found = this->Documents.Find(*wanted);
    if (found >= 0)
    {
      return found;
    }
  }
  return -1;
}

std::size_t MotionDatabase::SegmentCount() const
{
  std::size_t count = 0;
  for (const FeatureGroupIndex& group : this->Groups)
  {
    count += group.Index.SegmentCount();
  }
  return count;
}

long MotionDatabase::FrameCount() const
{
  long frames = 0;
  for (std::size_t d = 0; d < this->Documents.size(); ++d)
  {
    frames += this->Documents.FrameCount(d);
  }
  return frames;
}

std::string MotionDatabase::Fingerprint() const
{
  std::string text = "mocap features v1; native frame rate; velocity windows in ms; quirks " +
    std::string(QuirkVariantName(this->Variant)) + "\n";
  for (const FeatureGroupIndex& group : this->Groups)
  {
    text += "group " + group.Name + "\n";
    for (const FeatureDefinition* feature : group.Selection.Features)
    {
      const Rule& rule = feature->RuleFor(this->Variant);
      text += std::string(feature->Id) + " = " + DescribeScalar(*feature, this->Variant) + "; on " +
        rule.On.ToString() + (rule.Hysteresis ? "; off " + rule.Off.ToString() : "") + "\n";
    }
  }
  text += "traces at " + std::to_string(static_cast<int>(TraceRate)) + " Hz\n";
  for (const FeatureDefinition* feature : this->TraceFeatures.Features)
  {
    const Rule& rule = feature->RuleFor(this->Variant);
    text += std::string(feature->Id) + " = " + DescribeScalar(*feature, this->Variant) + "; on " +
      rule.On.ToString() + "\n";
  }
  return text;
}

std::pair<int, int> MotionDatabase::FrameSpan(
  std::size_t group, std::uint32_t first, std::uint32_t last) const
{
  const FeatureGroupIndex& g = this->Groups[group];
  const std::uint32_t document = g.Index.Document(first);
  const int start = static_cast<int>(g.Index.StartFrame(first));
  const int end = last + 1 < g.Starts[document + 1]
    ? static_cast<int>(g.Index.StartFrame(last + 1)) - 1
    : this->Documents.FrameCount(document) - 1;
  return { start, end };
}

void MotionDatabase::SpanRuns(std::size_t group, std::uint32_t document, int first, int last,
  std::uint64_t mask, std::vector<mocap::Segment>& runs) const
{
  const FeatureGroupIndex& g = this->Groups[group];
  const std::uint32_t begin = g.Starts[document], end = g.Starts[document + 1];
  const ArrayView<std::uint32_t> starts = g.Index.SegmentStarts();
  // The segment holding `first`: the last one starting at or before it.
  std::uint32_t s =
    static_cast<std::uint32_t>(std::upper_bound(starts.begin() + begin, starts.begin() + end,
                                 static_cast<std::uint32_t>(first)) -
      starts.begin());
  s = s > begin ? s - 1 : begin;
  const int documentEnd = this->Documents.FrameCount(document) - 1;
  for (; s < end && static_cast<int>(starts[s]) <= last; ++s)
  {
    const int from = std::max(first, static_cast<int>(starts[s]));
    const int segmentEnd = s + 1 < end ? static_cast<int>(starts[s + 1]) - 1 : documentEnd;
    const int to = std::min(last, segmentEnd);
    AppendRun(runs, { from, to - from + 1, g.Index.Code(s) }, mask);
  }
}

} // namespace mocap
