// SPDX-License-Identifier: BSD-3-Clause
// The query and template parameters are declared once (Query/QueryParameters.h): every command
// that queries declares them from the table, with the table's defaults unless it overrides one,
// and the pages (Documentation/Commands/*.md, Documentation/Filters/*.md) say what the tables
// say: every parameter, its default and its range or spellings.
#include "Commands/CommandList.h"
#include "Commands/EvalCommand.h"
#include "Commands/GalleryCommand.h"
#include "Commands/QueryCommand.h"
#include "Commands/TemplateCommand.h"
#include "Commands/ViewCommand.h"
#include "Query/QueryParameters.h"

#include "vtkMocapQueryFilter.h"
#include "vtkMocapTemplateFilter.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mocap
{
namespace apps
{
namespace
{
using Entry = Parameter<QueryOptions>;

std::string Page(const std::string& relative)
{
  std::ifstream in(std::string(MOCAP_SOURCE_DIR) + "/Documentation/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The rows of a page's Markdown tables: their first cell, and the whole row.
std::vector<std::pair<std::string, std::string>> TableRows(const std::string& page)
{
  std::vector<std::pair<std::string, std::string>> rows;
  std::istringstream lines(page);
  std::string line;
  while (std::getline(lines, line))
  {
    if (line.rfind("| `", 0) == 0)
    {
      const std::size_t end = line.find(" | ", 2);
      rows.emplace_back(line.substr(2, end == std::string::npos ? line.size() : end - 2), line);
    }
  }
  return rows;
}

// The row whose first cell names `name` (between backticks, maybe with a value after a space).
const std::string* RowOf(
  const std::vector<std::pair<std::string, std::string>>& rows, const std::string& name)
{
  for (const auto& [cell, row] : rows)
  {
    for (std::size_t at = cell.find("`" + name); at != std::string::npos;
         at = cell.find("`" + name, at + 1))
    {
      const char after = at + 1 + name.size() < cell.size() ? cell[at + 1 + name.size()] : '`';
      if (after == '`' || after == ' ')
      {
        return &row;
      }
    }
  }
  return nullptr;
}

// What a row's "[Default: ...]" says; empty without one.
std::string CommandPageDefault(const std::string& row)
{
  const std::size_t at = row.rfind("[Default: ");
  return at == std::string::npos ? std::string() : row.substr(at + 10);
}

// True when `stated` begins with `value` as a whole word ("0" is not "0.5").
bool States(const std::string& stated, const std::string& value)
{
  if (stated.rfind(value, 0) != 0)
  {
    return false;
  }
  const char next = stated.size() > value.size() ? stated[value.size()] : ' ';
  return !(std::isdigit(static_cast<unsigned char>(next)) || next == '.');
}

std::string Upper(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

// The default a command's option shows (the text of its default_value), or "" for none.
std::string DeclaredDefault(const po::options_description& options, const std::string& key)
{
  const po::option_description* option = options.find_nothrow(key, false);
  boost::any value;
  if (!option || !option->semantic()->apply_default(value))
  {
    return "";
  }
  if (const auto* text = boost::any_cast<std::string>(&value))
  {
    return *text;
  }
  if (const auto* on = boost::any_cast<bool>(&value))
  {
    return ParameterSwitch(*on);
  }
  return "?";
}

po::options_description Declared(Command& command)
{
  po::options_description options;
  po::positional_options_description positional;
  command.AddOptions(options, positional);
  return options;
}

// How a command page states an entry's default: the table's text, "off", or the empty default.
template <typename Options>
std::string StatedDefault(const Parameter<Options>& entry, const std::string& declared)
{
  return declared.empty() ? entry.EmptyDefault : declared;
}

// The command page `page` states each entry of `table` it documents (every entry when `every`):
// its short option, the default `options` declare, the range of a number, a choice's spellings.
template <typename Options>
void ExpectCommandPage(const ParameterTable<Options>& table, const std::string& page,
  const po::options_description& options, bool every)
{
  const auto rows = TableRows(Page("Commands/" + page));
  for (const Parameter<Options>& entry : table)
  {
    const std::string* row = RowOf(rows, "--" + entry.Key);
    ASSERT_NE(row, nullptr) << page << " documents --" << entry.Key;
    const std::string stated = CommandPageDefault(*row);
    if (!every && stated.empty())
    {
      continue; // "as for mocap query"
    }
    if (entry.Letter)
    {
      EXPECT_NE(row->find(std::string("`-") + entry.Letter + "`"), std::string::npos)
        << page << ": -" << entry.Letter << " beside --" << entry.Key;
    }
    EXPECT_TRUE(States(stated, StatedDefault(entry, DeclaredDefault(options, entry.Key))))
      << page << " --" << entry.Key << " says " << stated << ", the command "
      << DeclaredDefault(options, entry.Key);
    if (entry.Kind == ParameterKind::Integer || entry.Kind == ParameterKind::Real)
    {
      EXPECT_NE(row->find(entry.Allowed()), std::string::npos)
        << page << " --" << entry.Key << ": the range " << entry.Allowed();
    }
    for (const std::string& spelling : entry.Choices)
    {
      EXPECT_NE(row->find(spelling), std::string::npos)
        << page << " --" << entry.Key << ": " << spelling;
    }
  }
}

// The filter page `page` has a row per entry of `table`, by its property: the default (a
// choice as the filter's constant, empty text as "none"), the range of a number, a choice's
// constants; and the filter holds the defaults (`value` reads one by key).
template <typename Options>
void ExpectFilterPage(const ParameterTable<Options>& table, const std::string& page,
  const std::function<std::string(const std::string&)>& value)
{
  const auto rows = TableRows(Page("Filters/" + page));
  for (const Parameter<Options>& entry : table)
  {
    const std::string* row = RowOf(rows, entry.Property);
    ASSERT_NE(row, nullptr) << page << " documents " << entry.Property;
    // The last cell is the default.
    const std::size_t last = row->rfind(" | ", row->size() - 3);
    std::string stated = row->substr(last + 3, row->size() - last - 5);
    stated.erase(std::remove(stated.begin(), stated.end(), '`'), stated.end());
    const std::string byDefault = entry.Default();
    const std::string expected = entry.Kind == ParameterKind::Choice ? Upper(byDefault)
      : byDefault.empty()                                            ? "none"
                                                                     : byDefault;
    EXPECT_TRUE(States(stated, expected))
      << page << " " << entry.Property << " says " << stated << ", the table " << expected;
    if (entry.Kind == ParameterKind::Integer || entry.Kind == ParameterKind::Real)
    {
      EXPECT_NE(row->find(entry.Allowed()), std::string::npos)
        << page << " " << entry.Property << ": the range " << entry.Allowed();
    }
    for (const std::string& spelling : entry.Choices)
    {
      EXPECT_NE(row->find("`" + Upper(spelling) + "`"), std::string::npos)
        << page << " " << entry.Property << ": " << Upper(spelling);
    }
    EXPECT_EQ(value(entry.Key), byDefault) << "a default filter's " << entry.Property;
  }
}
}

TEST(MocapParametersTest, EveryQueryingCommandDeclaresTheTable)
{
  QueryCommand query;
  GalleryCommand gallery;
  ViewCommand view;
  EvalCommand eval;
  const po::options_description queried = Declared(query);
  for (Command* command : std::vector<Command*>{ &gallery, &view, &eval })
  {
    const po::options_description options = Declared(*command);
    for (const Entry& entry : QueryParameters())
    {
      const po::option_description* option = options.find_nothrow(entry.Key, false);
      ASSERT_NE(option, nullptr) << command->Name() << " --" << entry.Key;
      EXPECT_NE(option->description().find(entry.Meaning), std::string::npos)
        << command->Name() << " --" << entry.Key << ": the table's meaning";
      if (entry.Letter)
      {
        EXPECT_EQ(options.find_nothrow(std::string("-") + entry.Letter, false), option)
          << command->Name() << " -" << entry.Letter;
      }
      const bool evalsOwn =
        command == &eval && (entry.Key == "top" || entry.Key == "min-relevance");
      if (!evalsOwn)
      {
        // One command line shows the same hits in query, gallery and view.
        EXPECT_EQ(DeclaredDefault(options, entry.Key), DeclaredDefault(queried, entry.Key))
          << command->Name() << " --" << entry.Key;
      }
    }
  }
  // mocap query's defaults are the table's, QueryOptions' own.
  for (const Entry& entry : QueryParameters())
  {
    EXPECT_EQ(DeclaredDefault(queried, entry.Key),
      entry.Kind == ParameterKind::Text ? std::string() : entry.Default())
      << "--" << entry.Key;
  }
  // eval ranks every candidate: its own defaults, declared where its --help shows them.
  const po::options_description evaluated = Declared(eval);
  EXPECT_EQ(DeclaredDefault(evaluated, "top"), "0");
  EXPECT_EQ(DeclaredDefault(evaluated, "min-relevance"), "0");
}

TEST(MocapParametersTest, CommandPagesStateTheTables)
{
  QueryCommand query;
  EvalCommand eval;
  TemplateCommand templates;
  ExpectCommandPage(QueryParameters(), "query.md", Declared(query), true);
  ExpectCommandPage(QueryParameters(), "eval.md", Declared(eval), false);
  ExpectCommandPage(TemplateParameters(), "template.md", Declared(templates), true);
}

TEST(MocapParametersTest, FilterPagesAndDefaultFiltersStateTheTables)
{
  vtkNew<vtkMocapQueryFilter> query;
  ExpectFilterPage(QueryParameters(), "vtkMocapQueryFilter.md",
    [&](const std::string& key) { return query->GetParameter(key.c_str()); });
  vtkNew<vtkMocapTemplateFilter> templates;
  ExpectFilterPage(TemplateParameters(), "vtkMocapTemplateFilter.md",
    [&](const std::string& key) { return templates->GetParameter(key.c_str()); });
}

} // namespace apps
} // namespace mocap

namespace mocap
{
namespace apps
{

// One meaning per short option across commands: -j threads, -f features, ... (a joint list or
// a frame list takes its long option only).
TEST(MocapParametersTest, AShortOptionMeansOneThingInEveryCommand)
{
  std::map<std::string, std::set<std::string>> meanings; // "-j" -> {"threads"}
  for (const auto& command : MakeCommands())
  {
    const po::options_description options = Declared(*command);
    for (const auto& option : options.options())
    {
      const std::string letter =
        option->canonical_display_name(po::command_line_style::allow_dash_for_short);
      if (letter.size() == 2 && letter[0] == '-')
      {
        meanings[letter].insert(option->long_name());
      }
    }
  }
  for (const auto& [letter, names] : meanings)
  {
    EXPECT_EQ(names.size(), 1u) << letter << " means " << names.size() << " things";
  }
  EXPECT_EQ(meanings["-j"], std::set<std::string>{ "threads" });
  EXPECT_EQ(meanings["-f"], std::set<std::string>{ "features" });
  EXPECT_EQ(meanings["-k"], std::set<std::string>{ "top" });
}

} // namespace apps
} // namespace mocap
