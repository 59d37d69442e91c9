// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionDatabase.h
 * @brief Indexed motions: a document table and one inverted index per feature group (the paper,
 * §4.1: groups of at most 16 features, each queried separately).
 */
#ifndef mocap_MotionDatabase_h
#define mocap_MotionDatabase_h

#include "Core/Diagnostics.h"
#include "Features/FeatureSelection.h"
#include "Features/RelationalFeatures.h"
#include "Index/DocumentTable.h"
#include "Index/IndexStorage.h"
#include "Index/InvertedIndex.h"
#include "Index/RecordingStamp.h"
#include "Readers/MotionLoader.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mocap
{
struct Motion;

/// How to read an indexed document again as it was indexed: its path, its ASF, its roles.
LoadOptions DocumentLoadOptions(const IndexedDocument& document, LoadOptions base = LoadOptions());

struct FeatureGroupIndex
{
  std::string Name; ///< "A.lower", or the feature list of a custom group
  FeatureSelection Selection;
  InvertedIndex Index;
  DocumentStarts Starts{ 0 }; ///< first segment of each document, then the segment count
  /// Of an index file: the IndexStorage section of the group's arrays, checked on first use.
  std::size_t Section = NoSection;
  static constexpr std::size_t NoSection = ~std::size_t(0);
};

/// Feature groups one index may hold.
constexpr std::size_t MaximumIndexGroups = 64;

class MotionDatabase
{
public:
  QuirkVariant Variant = QuirkVariant::BodyRelative;
  DocumentTable Documents;
  std::vector<FeatureGroupIndex> Groups;
  /// The features whose traces rank hits, whatever the groups search on: every feature of sets A,
  /// B and C (79), so that ranking sees more of the motion than the search needs.
  FeatureSelection TraceFeatures;
  /// Per document, how decisively each trace feature holds at TraceRate (FeatureTrace.h), for
  /// ranking; empty when the index was built without them.
  std::vector<FeatureTrace> Traces;
  /// In step with Traces, TraceEnvelopes of each trace (empty beside an empty one): what bounds a
  /// hit's ranking cost before its trace is read.
  std::vector<FeatureTrace> Envelopes;
  /// The checksum stored in the index file this was read from (IndexFile.h), which names the
  /// exact index a query ran on; 0 for a database built in memory.
  std::uint64_t FileChecksum = 0;
  /// The bytes of the index file the groups and traces view; null for a database in memory.
  std::shared_ptr<const IndexStorage> Storage;

  /// True when group `g` may be read: built in memory, or its bytes and values in the file have
  /// been checked (now, if not before); else reports the damage.
  bool CheckGroup(std::size_t g, Diagnostics& diagnostics) const;
  /// As CheckGroup, for the traces of these documents (their blocks of the file).
  bool CheckTraces(const std::vector<std::uint32_t>& documents, Diagnostics& diagnostics) const;
  /// The same of the documents' envelopes.
  bool CheckEnvelopes(const std::vector<std::uint32_t>& documents, Diagnostics& diagnostics) const;
  /// As CheckGroup, for these documents' entries (DocumentTable::Check).
  bool CheckDocuments(const std::vector<std::size_t>& documents, Diagnostics& diagnostics) const;
  /// Every group and every byte of the file.
  bool CheckAll(Diagnostics& diagnostics) const;

  /// Sets up empty groups. Each spec is a group name (A.lower) or comma-separated features, at
  /// most MaximumIndexFeatures each. Reports bad specs and returns false.
  bool Configure(const std::vector<std::string>& groupSpecs, char defaultSet, QuirkVariant variant,
    Diagnostics& diagnostics);

  /// Default groups: set A's lower/upper/mix, or set B's upper/lower/mix, and set C's travel.
  static std::vector<std::string> DefaultGroups(char set);
  /// Group specs from ';'-separated text ("A.lower;A.kneeRightAngle,A.kneeLeftAngle"); the
  /// set's default groups when the text names none.
  static std::vector<std::string> ParseGroups(const std::string& text, char set);

  /// Evaluates every group's features on a motion: one matrix per group.
  /// With `trace`, the trace of the trace features too.
  bool ComputeGroupFeatures(const Motion& motion, std::vector<FeatureMatrix>& matrices,
    Diagnostics& diagnostics, FeatureTrace* trace = nullptr) const;
  /// Features in all groups.
  int FeatureCount() const;
  /// The index of trace feature `id`, or -1.
  int TraceFeatureIndex(std::string_view id) const;
  /// Evaluates every group on a motion: one segmentation per group.
  bool Segment(const Motion& motion, std::vector<std::vector<mocap::Segment>>& perGroup,
    Diagnostics& diagnostics, FeatureTrace* trace = nullptr) const;
  /// Appends a document with its per-group segmentations and its trace (from Segment; an empty
  /// trace leaves the database without traces).
  void Append(IndexedDocument document, const std::vector<std::vector<mocap::Segment>>& perGroup,
    FeatureTrace trace = {});
  /// True when every document has its trace.
  bool HasTraces() const;
  /// Appends the documents of `other` from index `first` on that this database lacks (by path),
  /// with their segments; `other` must have the same groups (Fingerprint). Returns how many.
  std::size_t AppendDocumentsOf(const MotionDatabase& other, std::size_t first);
  /// Appends document `d` of `other` with its segments and trace (same groups).
  void AppendDocumentOf(const MotionDatabase& other, std::size_t d);
  /// Segment + Append.
  bool Add(const Motion& motion, const std::string& skeletonPath, Diagnostics& diagnostics);

  /// Index of the document with this path, as stored or as its canonical spelling, or -1
  /// (DocumentTable::Find: Check it before reading it).
  int FindDocument(const std::string& path) const;
  std::size_t SegmentCount() const;
  long FrameCount() const;

  /// The feature definitions the groups were built with, as text: a query must use the same.
  std::string Fingerprint() const;

  /// First and last frame (inclusive) of segments [first, last] of a group.
  std::pair<int, int> FrameSpan(std::size_t group, std::uint32_t first, std::uint32_t last) const;
  /// Appends to `runs` the maximal runs, on the bits of `mask`, of one group's codes over frames
  /// [first, last] of a document (RunDtw.h): the database side of ranking a hit.
  void SpanRuns(std::size_t group, std::uint32_t document, int first, int last, std::uint64_t mask,
    std::vector<mocap::Segment>& runs) const;
};

} // namespace mocap

#endif
