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
#include "Core/InputLimitParameters.h"
#include "Features/FeatureSelectionParameters.h"
#include "Query/QueryParameters.h"
#include "Readers/ReadParameters.h"

#include "vtkMocapFeatureFilter.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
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

// A choice's spelling as a filter's constant: "body-relative" is BODY_RELATIVE.
std::string Upper(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return c == '-' ? '_' : static_cast<char>(std::toupper(c)); });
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
  // Numbers: the text --help shows, "arg (=3)".
  const std::string shown = option->format_parameter();
  const std::size_t at = shown.find("(=");
  return at == std::string::npos ? "?" : shown.substr(at + 2, shown.rfind(')') - at - 2);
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

TEST(MocapParametersTest, ReaderAndFeatureFilterPagesStateTheirTables)
{
  vtkNew<vtkMocapReader> reader;
  const LoadOptions read = reader->GetLoadOptions();
  ExpectFilterPage(ReadParameters(), "vtkMocapReader.md",
    [&](const std::string& key)
    { return FindParameter(ReadParameters(), key, ParameterSpelling::Key)->Get(read); });
  ExpectFilterPage(InputLimitParameters(), "vtkMocapReader.md",
    [&](const std::string& key) {
      return FindParameter(InputLimitParameters(), key, ParameterSpelling::Key)->Get(read.Limits);
    });
  vtkNew<vtkMocapFeatureFilter> features;
  const FeatureSelectionOptions named = features->GetSelectionOptions();
  ExpectFilterPage(FeatureSelectionParameters(), "vtkMocapFeatureFilter.md",
    [&](const std::string& key) {
      return FindParameter(FeatureSelectionParameters(), key, ParameterSpelling::Key)->Get(named);
    });
}

namespace
{
// The spellings of every choice the tables declare, by key.
std::map<std::string, std::vector<std::string>> ChoicesByKey()
{
  std::map<std::string, std::vector<std::string>> choices;
  const auto add = [&](const auto& table)
  {
    for (const auto& entry : table)
    {
      if (entry.Kind == ParameterKind::Choice)
      {
        choices[entry.Key] = entry.Choices;
      }
    }
  };
  add(QueryParameters());
  add(TemplateParameters());
  add(ReadParameters());
  add(InputLimitParameters());
  add(FeatureSelectionParameters());
  return choices;
}

// The range a declared option's help ends its meaning with, "(1 to 64)", or "".
std::string DeclaredRange(const std::string& help)
{
  const std::size_t open = help.rfind(" (");
  const std::size_t to = open == std::string::npos ? open : help.find(" to ", open);
  const std::size_t close = to == std::string::npos ? to : help.find(')', to);
  if (close == std::string::npos)
  {
    return "";
  }
  const std::string range = help.substr(open + 2, close - open - 2);
  const bool numbers = range.find_first_not_of("0123456789.- to") == std::string::npos;
  return numbers ? range : "";
}

// The command named after `phrase` ("as for `mocap ") at `at` of `text`: "info".
std::string CommandAt(const std::string& text, std::size_t at, const std::string& phrase)
{
  const std::size_t name = at + phrase.size();
  return text.substr(name, text.find('`', name) - name);
}

// "info" of a row whose meaning begins (after a few words) "as for `mocap info`", or "".
std::string DelegatedTo(const std::string& row)
{
  const std::string phrase = "as for `mocap ";
  const std::size_t meaning = row.find(" | ", 2);
  const std::size_t at = row.find(phrase, meaning);
  return meaning == std::string::npos || at == std::string::npos || at > meaning + 40
    ? ""
    : CommandAt(row, at, phrase);
}

// "query" of a page that takes "every option of `mocap query`", or "".
std::string EveryOptionOf(const std::string& page)
{
  const std::string phrase = "every option of `mocap ";
  const std::size_t at = page.find(phrase);
  return at == std::string::npos ? "" : CommandAt(page, at, phrase);
}

// The row of a page documenting --key: its own, or the `--max-*` row of the input limits.
const std::string* OptionRow(
  const std::vector<std::pair<std::string, std::string>>& rows, const std::string& key)
{
  const std::string* row = RowOf(rows, "--" + key);
  return row || key.rfind("max-", 0) != 0 ? row : RowOf(rows, "--max-*");
}

// The command whose page states --key for `command`'s page: the page itself when a row of its
// own does, else where its "as for" rows and "every option of" lead; "" when none does.
std::string StatingPage(const std::string& command, const std::string& key, int depth = 0)
{
  const std::string text = Page("Commands/" + command + ".md");
  const auto rows = TableRows(text);
  const std::string* row = OptionRow(rows, key);
  const std::string other = row ? DelegatedTo(*row) : EveryOptionOf(text);
  if (row && other.empty())
  {
    return command;
  }
  return other.empty() || depth > 4 ? "" : StatingPage(other, key, depth + 1);
}

// Every `--option` a page's table rows name in their first cell.
std::set<std::string> DocumentedOptions(const std::string& page)
{
  std::set<std::string> named;
  for (const auto& [cell, row] : TableRows(page))
  {
    for (std::size_t at = cell.find("`--"); at != std::string::npos; at = cell.find("`--", at + 1))
    {
      const std::size_t end = cell.find_first_of(" `", at + 3);
      named.insert(cell.substr(at + 3, end - at - 3));
    }
  }
  return named;
}
}

// Every command's page documents each option the command declares, and no other: its short
// option, its default as declared, the range a number's help states, a choice's spellings. A
// row that says "as for `mocap X`" states nothing itself, nor does a page that takes "every
// option of `mocap X`" for the options it has no row of: X's page documents the option, and X
// declares the same default.
TEST(MocapParametersTest, EveryCommandPageDocumentsEveryOptionAsDeclared)
{
  const auto choices = ChoicesByKey();
  std::map<std::string, po::options_description> declared;
  std::map<std::string, std::set<std::string>> positional;
  for (const auto& command : MakeCommands())
  {
    po::options_description options;
    po::positional_options_description places;
    command->AddOptions(options, places);
    for (unsigned k = 0; k < 2 && k < places.max_total_count(); ++k)
    {
      positional[command->Name()].insert(places.name_for_position(k));
    }
    declared.emplace(command->Name(), std::move(options));
  }
  for (const auto& [name, options] : declared)
  {
    const std::string page = "Commands/" + name + ".md";
    const std::string text = Page(page);
    ASSERT_FALSE(text.empty()) << page;
    const auto rows = TableRows(text);
    std::set<std::string> names;
    for (const auto& option : options.options())
    {
      const std::string key = option->long_name();
      names.insert(key);
      if (key == "help" || key == "debug" || positional[name].count(key))
      {
        continue; // mocap --help and the Usage line document them
      }
      const std::string stating = StatingPage(name, key);
      ASSERT_FALSE(stating.empty()) << page << " documents --" << key;
      const std::string declaredDefault = DeclaredDefault(options, key);
      if (stating != name)
      {
        // The page that states it must state this command's default.
        ASSERT_TRUE(declared.count(stating)) << page << " --" << key << ": mocap " << stating;
        EXPECT_EQ(declaredDefault, DeclaredDefault(declared.at(stating), key))
          << page << " --" << key << " as for mocap " << stating;
        continue;
      }
      const std::string* row = OptionRow(rows, key);
      const std::string letter =
        option->canonical_display_name(po::command_line_style::allow_dash_for_short);
      if (letter.size() == 2)
      {
        EXPECT_NE(row->find("`" + letter + "`"), std::string::npos)
          << page << ": " << letter << " beside --" << key;
      }
      if (!declaredDefault.empty())
      {
        EXPECT_TRUE(States(CommandPageDefault(*row), declaredDefault))
          << page << " --" << key << " says [Default: " << CommandPageDefault(*row)
          << ", the command " << declaredDefault;
      }
      const std::string range = DeclaredRange(option->description());
      if (!range.empty())
      {
        EXPECT_NE(row->find(range), std::string::npos)
          << page << " --" << key << ": the range " << range;
      }
      const auto spellings = choices.find(key);
      for (std::size_t k = 0; spellings != choices.end() && k < spellings->second.size(); ++k)
      {
        EXPECT_NE(row->find(spellings->second[k]), std::string::npos)
          << page << " --" << key << ": " << spellings->second[k];
      }
    }
    for (const std::string& documented : DocumentedOptions(text))
    {
      if (documented == "max-*" || documented == "help" || documented == "debug")
      {
        continue;
      }
      EXPECT_TRUE(names.count(documented))
        << page << " documents --" << documented << ", which mocap " << name << " does not declare";
    }
  }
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
