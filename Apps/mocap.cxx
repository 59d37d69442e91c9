// SPDX-License-Identifier: BSD-3-Clause
// The `mocap` command line: dispatches to one Command per subcommand and holds the one catch.
#include "Commands/CommandList.h"
#include "Common/CheckedFileBuffer.h"
#include "Common/OutputSafety.h"
#include "Common/Programs.h"
#include "Core/Suggestions.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <unistd.h>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#ifndef MOCAP_VERSION
#define MOCAP_VERSION "unknown"
#endif

namespace
{
using mocap::apps::Command;
namespace po = boost::program_options;

// Commands read recording after recording into buffers of a few hundred kilobytes (text,
// channel values, positions). glibc maps buffers that large from the kernel and unmaps them when
// freed (its thresholds adapt, but trimming the heap's top undoes that), so every page of every
// recording faulted in afresh: a third of reading on a virtual machine whose page faults are
// dear (Benchmarks.md). Kept in the heap up to these sizes, a freed buffer serves the next
// recording; buffers over 32 MiB are still mapped and returned at once.
void KeepFreedBuffersForTheNextRecording()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

void PrintHelp(const std::vector<std::unique_ptr<Command>>& commands, std::ostream& out)
{
  out << "Usage: mocap <command> [options]\n\n"
         "Content-based retrieval of motion capture data (BVH, ASF/AMC, FBX, glTF/GLB and "
         "Collada).\n\nCommands:\n";
  for (const auto& command : commands)
  {
    out << "  " << command->Name() << std::string(10 - command->Name().size(), ' ')
        << command->Summary() << '\n';
  }
  out << "\nGlobal options:\n"
         "  -h [ --help ]         this help; `mocap <command> --help` lists a command's options\n"
         "  --version             print the version\n"
         "  --list-commands       print the command names, one per line\n"
         "  --debug               let errors escape uncaught (for a debugger)\n"
         "\nExit codes: 0 done; 2 the command line is wrong (an unknown command, option or "
         "feature,\na value out of range, conflicting options, an output over an input); 1 "
         "what the data,\nfiles or environment cause (an unreadable file, a damaged index, "
         "frames beyond a\nrecording, no X display).\n";
}

// What a command printed must have reached its reader: a full disk or `> /dev/full` fails a
// write, a flush or the close, which is an error of the command (exit 1), not silence.
// Never destroyed: std::cout and std::cerr are flushed after every static destructor has run.
mocap::apps::CheckedFileBuffer& StandardOutput()
{
  static auto* buffer = new mocap::apps::CheckedFileBuffer(stdout);
  return *buffer;
}

// Standard error gets the same escapes (file names fill its messages; the progress line writes
// its carriage returns past them). std::cerr stays unit-buffered: each message is written at once.
mocap::apps::CheckedFileBuffer& StandardError()
{
  static auto* buffer = new mocap::apps::CheckedFileBuffer(stderr);
  return *buffer;
}

// Empty when everything printed reached standard output; otherwise why not.
std::string FinishStandardOutput()
{
  std::cout.flush();
  const bool written = StandardOutput().Finish();
  const int error = StandardOutput().Error();
  errno = 0;
  if (!written || std::fclose(stdout) != 0)
  {
    return std::string("cannot write standard output: ") + std::strerror(written ? errno : error);
  }
  return "";
}

// An option given an empty text ('--features ""') never means its default: refuse it.
void RefuseEmptyValues(const po::variables_map& variables)
{
  for (const auto& [name, variable] : variables)
  {
    if (variable.defaulted())
    {
      continue;
    }
    const auto* text = boost::any_cast<std::string>(&variable.value());
    const auto* texts = boost::any_cast<std::vector<std::string>>(&variable.value());
    bool empty = text && text->empty();
    for (std::size_t i = 0; texts && i < texts->size(); ++i)
    {
      empty = empty || (*texts)[i].empty();
    }
    if (empty)
    {
      throw mocap::apps::UsageError(
        (name.size() > 1 ? "--" : "-") + name + ": expected a value, found an empty text");
    }
  }
}

// A message that starts with an option's key ("groups: ...") names the option ("--groups: ...").
std::string OptionsSpelled(const std::string& message, const po::options_description& options)
{
  for (const auto& option : options.options())
  {
    const std::string& key = option->long_name();
    if (key.size() > 1 && message.size() > key.size() && message.compare(0, key.size(), key) == 0 &&
      message[key.size()] == ':')
    {
      return "--" + message;
    }
  }
  return message;
}

int Run(Command& command, const std::vector<std::string>& arguments, bool& debug)
{
  po::options_description options("Options of 'mocap " + command.Name() + "'");
  po::positional_options_description positional;
  command.AddOptions(options, positional);
  options.add_options()("help,h", "print this help")(
    "debug", po::bool_switch(&debug), "let errors escape uncaught (for a debugger) [Default: off]");
  po::variables_map variables;
  try
  {
    po::store(
      po::command_line_parser(arguments).options(options).positional(positional).run(), variables);
    if (variables.count("help"))
    {
      std::cout << "Usage: " << command.Usage() << "\n\n" << options << '\n';
      return 0;
    }
    po::notify(variables);
  }
  catch (const po::unknown_option& error)
  {
    std::vector<std::string> names;
    for (const auto& option : options.options())
    {
      names.push_back("--" + option->long_name());
    }
    throw mocap::apps::UsageError(
      std::string(error.what()) + mocap::DidYouMean(error.get_option_name(), names));
  }
  catch (const po::error& error)
  {
    throw mocap::apps::UsageError(error.what());
  }
  RefuseEmptyValues(variables);
  // The core names a parameter by its key ("groups: expected ..."); here a key is an option.
  try
  {
    command.Validate(variables);
    mocap::apps::CheckOutputs(command.OutputPaths(), command.InputPaths());
    return command.Execute(std::cout, std::cerr);
  }
  catch (const mocap::apps::UsageError& error)
  {
    throw mocap::apps::UsageError(OptionsSpelled(error.what(), options));
  }
  catch (const mocap::apps::CommandError& error)
  {
    throw mocap::apps::CommandError(OptionsSpelled(error.what(), options), error.ExitCode);
  }
}

#ifndef MOCAP_DRAWS
// `mocap` links no VTK library, so that what only computes starts in milliseconds: a command line
// that draws (a drawing command, a computing one's drawing mode, the help listing them all) runs
// as `mocap-draw`, beside this program in the build tree or in libexec/mocap once installed.
bool HandsOver(
  const std::vector<std::string>& arguments, const std::vector<std::unique_ptr<Command>>& commands)
{
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" ||
    arguments[0] == "--list-commands")
  {
    return true;
  }
  const auto& drawing = mocap::apps::DrawingCommandNames();
  if (std::find(drawing.begin(), drawing.end(), arguments[0]) != drawing.end())
  {
    return true;
  }
  const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
  for (const auto& command : commands)
  {
    if (command->Name() == arguments[0])
    {
      return command->Draws(rest) && !mocap::apps::GivesOption(rest, "help", 'h');
    }
  }
  return false;
}

// Replaces this process with mocap-draw, the same arguments given; returns only on failure.
int RunDrawing(char* argv[])
{
  const std::vector<std::string> places = mocap::apps::DrawingProgramPlaces();
  for (const std::string& candidate : places)
  {
    if (::access(candidate.c_str(), X_OK) == 0)
    {
      std::cout.flush();
      ::execv(candidate.c_str(), argv);
      std::cerr << "mocap: cannot run " << candidate << ", which draws: " << std::strerror(errno)
                << '\n';
      return 1;
    }
  }
  std::cerr << "mocap: expected the drawing program mocap-draw at " << places[0] << " or "
            << places[1] << ", found neither\n";
  return 1;
}
#endif

// Runs the command line; `name` is set to the command's, for messages after it.
int Dispatch(int argc, char* argv[], std::string& name)
{
  const std::vector<std::string> arguments(argv + 1, argv + argc);
#ifdef MOCAP_DRAWS
  const std::vector<std::unique_ptr<Command>> commands = mocap::apps::MakeCommands();
#else
  const std::vector<std::unique_ptr<Command>> commands = mocap::apps::MakeComputingCommands();
  if (HandsOver(arguments, commands))
  {
    return RunDrawing(argv);
  }
#endif
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h")
  {
    PrintHelp(commands, arguments.empty() ? std::cerr : std::cout);
    return arguments.empty() ? 1 : 0;
  }
  if (arguments[0] == "--version")
  {
    std::cout << "mocap " << MOCAP_VERSION << '\n';
    return 0;
  }
  if (arguments[0] == "--list-commands")
  {
    for (const auto& command : commands)
    {
      std::cout << command->Name() << '\n';
    }
    return 0;
  }
  Command* chosen = nullptr;
  for (const auto& command : commands)
  {
    chosen = command->Name() == arguments[0] ? command.get() : chosen;
  }
  if (!chosen)
  {
    std::vector<std::string> names;
    for (const auto& command : commands)
    {
      names.push_back(command->Name());
    }
    names.insert(names.end(), mocap::apps::DrawingCommandNames().begin(),
      mocap::apps::DrawingCommandNames().end());
    std::cerr << "mocap: unknown command '" << arguments[0] << "'"
              << mocap::DidYouMean(arguments[0], names) << "; try 'mocap --help'\n";
    return mocap::apps::UsageExit;
  }
  name = " " + chosen->Name();
  const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
  bool debug = false;
  for (const std::string& argument : rest)
  {
    debug = debug || argument == "--debug";
  }
  if (debug)
  {
    return Run(*chosen, rest, debug);
  }
  try
  {
    return Run(*chosen, rest, debug);
  }
  catch (const mocap::apps::UsageError& error)
  {
    std::cerr << "mocap " << chosen->Name() << ": " << error.what() << "\n(see 'mocap "
              << chosen->Name() << " --help')\n";
    return error.ExitCode;
  }
  catch (const mocap::apps::CommandError& error)
  {
    std::cerr << "mocap " << chosen->Name() << ": " << error.what() << '\n';
    return error.ExitCode;
  }
  catch (const std::exception& error)
  {
    std::cerr << "mocap " << chosen->Name() << ": " << error.what() << '\n';
  }
  return 1;
}
}

int main(int argc, char* argv[])
{
  KeepFreedBuffersForTheNextRecording();
  // Tables, CSV and messages print file names as they are given; a name's control characters
  // (an escape sequence, a carriage return faking a row) are printed as \xNN instead.
  StandardOutput().EscapeControlsBut("\t\n");
  StandardError().EscapeControlsBut("\t\n");
  std::cout.rdbuf(&StandardOutput());
  std::cerr.rdbuf(&StandardError());
  std::string name;
  const int exitCode = Dispatch(argc, argv, name);
  // Whatever ran (a command, help, a list) printed through one buffer, finished here once.
  const std::string problem = FinishStandardOutput();
  if (!problem.empty())
  {
    std::cerr << "mocap" << name << ": " << problem << '\n';
    return exitCode == 0 ? 1 : exitCode;
  }
  return exitCode;
}
