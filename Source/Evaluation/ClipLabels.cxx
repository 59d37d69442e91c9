// SPDX-License-Identifier: BSD-3-Clause
#include "Evaluation/ClipLabels.h"

#include "Core/FileText.h"

#include <filesystem>
#include <sstream>

namespace mocap
{
namespace
{
std::vector<std::string> SplitTabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;)
  {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(
      line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos)
    {
      return fields;
    }
    start = tab + 1;
  }
}

int ColumnOf(const std::vector<std::string>& header, const std::string& name)
{
  for (std::size_t c = 0; c < header.size(); ++c)
  {
    if (header[c] == name)
    {
      return static_cast<int>(c);
    }
  }
  return -1;
}
}

bool ClipLabels::ReadTable(const std::string& tsvPath, Diagnostics& diagnostics)
{
  std::string text;
  if (!ReadFileText(tsvPath, text, diagnostics))
  {
    return false;
  }
  // CRLF and lone CR line ends read as LF.
  std::string unified;
  unified.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] != '\r')
    {
      unified += text[i];
    }
    else if (i + 1 == text.size() || text[i + 1] != '\n')
    {
      unified += '\n';
    }
  }
  text.swap(unified);
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) // a UTF-8 byte order mark, as spreadsheets write
  {
    text.erase(0, 3);
  }
  const std::filesystem::path folder = std::filesystem::path(tsvPath).parent_path();
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> header = SplitTabs(line);
  const int pathColumn = ColumnOf(header, "path");
  const int labelColumn = ColumnOf(header, "label");
  const int subjectColumn = ColumnOf(header, "subject");
  if (pathColumn < 0 || labelColumn < 0)
  {
    diagnostics.Expected(tsvPath, 1, "a tab-separated header naming 'path' and 'label' columns",
      Quote(line, text.empty()));
    return false;
  }
  std::size_t number = 1;
  std::size_t missing = 0;
  std::map<std::string, std::size_t> rows; // the line of each recording's first row
  while (std::getline(lines, line))
  {
    ++number;
    if (line.empty())
    {
      continue;
    }
    const std::vector<std::string> fields = SplitTabs(line);
    const int needed = std::max(pathColumn, labelColumn) + 1;
    if (static_cast<int>(fields.size()) < needed || fields[pathColumn].empty())
    {
      diagnostics.Expected(tsvPath, number,
        "at least " + std::to_string(needed) + " tab-separated fields with a path",
        std::to_string(fields.size()) + " fields");
      return false;
    }
    ClipLabel label;
    label.Label = fields[labelColumn];
    if (subjectColumn >= 0 && subjectColumn < static_cast<int>(fields.size()))
    {
      label.Subject = fields[subjectColumn];
    }
    std::filesystem::path path(fields[pathColumn]);
    if (path.is_relative())
    {
      path = folder / path;
    }
    if (!StampOf(path.string()).Exists)
    {
      diagnostics.Warning(
        tsvPath, number, "the row names " + path.string() + ", which does not exist: ignored");
      ++missing;
      continue;
    }
    const std::string key = CanonicalPath(path.string()); // as documents are stored
    const auto [earlier, added] = rows.emplace(key, number);
    const ClipLabel kept = added ? label : this->Table.at(key);
    if (kept.Label != label.Label || kept.Subject != label.Subject)
    {
      diagnostics.Expected(tsvPath, number, "one label per recording",
        Quote(label.Label) + " for " + fields[pathColumn] + ", which line " +
          std::to_string(earlier->second) + " labels " + Quote(kept.Label) +
          (kept.Subject != label.Subject ? " (subject " + Quote(kept.Subject) + ")" : ""));
      return false;
    }
    this->Table[key] = label;
  }
  if (missing > 0)
  {
    diagnostics.Warning(tsvPath, 0,
      std::to_string(missing) +
        (missing == 1 ? " row names a file that does not exist; it was ignored"
                      : " rows name files that do not exist; they were ignored"));
  }
  return true;
}

bool ClipLabels::SetPattern(const std::string& pattern, Diagnostics& diagnostics)
{
  this->HasPattern = false;
  if (!this->Pattern.Parse(pattern, "label-pattern", diagnostics))
  {
    return false;
  }
  this->LabelPlaceholder = this->Pattern.PlaceholderIndex("label");
  this->SubjectPlaceholder = this->Pattern.PlaceholderIndex("subject");
  if (this->LabelPlaceholder < 0)
  {
    diagnostics.Expected("label-pattern", 0, "a '<label>' placeholder", Quote(pattern));
    return false;
  }
  this->HasPattern = true;
  return true;
}

bool ClipLabels::Find(const std::string& path, ClipLabel& label) const
{
  const auto found = this->Table.find(CanonicalPath(path));
  if (found != this->Table.end())
  {
    label = found->second;
    return true;
  }
  if (!this->HasPattern)
  {
    return false;
  }
  const std::string stem = std::filesystem::path(path).stem().string();
  std::vector<std::string> captures;
  if (!this->Pattern.Match(stem, captures))
  {
    return false;
  }
  label.Label = captures[this->LabelPlaceholder];
  label.Subject =
    this->SubjectPlaceholder >= 0 ? captures[this->SubjectPlaceholder] : std::string();
  return true;
}

} // namespace mocap
