// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClipLabels.h
 * @brief Ground truth for retrieval evaluation: which class (label) and subject each recording
 * belongs to, from a TSV table (like ../shared/data/labels.tsv) or from a file-name pattern
 * (HDM05's `HDM_<subject>_<label>_<take>_<rate>`).
 */
#ifndef mocap_ClipLabels_h
#define mocap_ClipLabels_h

#include "Core/Diagnostics.h"
#include "Evaluation/NamePattern.h"

#include <map>
#include <string>
#include <vector>

namespace mocap
{

struct ClipLabel
{
  std::string Label;
  std::string Subject; ///< empty when unknown
};

/// Labels keyed by path as the database stores it (absolute and normalised for table rows).
class ClipLabels
{
public:
  /// Reads a TSV whose header names at least `path` and `label` columns (`subject` optional).
  /// Relative paths are taken from the table's folder. Errors name the file and line. A UTF-8
  /// byte order mark is skipped; a row naming a file that does not exist is ignored with a
  /// warning (and one more counting them); a recording given two different labels (or subjects)
  /// is an error naming both lines.
  bool ReadTable(const std::string& tsvPath, Diagnostics& diagnostics);
  /// Sets the file-name pattern used for paths the table does not hold: literal text with
  /// `<label>`, `<subject>` and any other `<name>` placeholders, matched against the file name
  /// without its extension, e.g. `HDM_<subject>_<label>_<take>_<rate>` (NamePattern.h: two
  /// placeholders are separated by literal text).
  bool SetPattern(const std::string& pattern, Diagnostics& diagnostics);

  /// The label of a recording: from the table, else from the pattern; false when neither has one.
  bool Find(const std::string& path, ClipLabel& label) const;
  std::size_t TableSize() const { return this->Table.size(); }

private:
  std::map<std::string, ClipLabel> Table;
  NamePattern Pattern;
  bool HasPattern = false;
  int LabelPlaceholder = -1;
  int SubjectPlaceholder = -1;
};

} // namespace mocap

#endif
