// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Command.h
 * @brief One `mocap` subcommand: declares its options, validates them, executes.
 *
 * Commands report failure by throwing CommandError; mocap.cxx holds the one catch.
 */
#ifndef mocap_apps_Command_h
#define mocap_apps_Command_h

#include <boost/program_options.hpp>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace mocap
{
class Diagnostics;
struct ParameterRange;

namespace apps
{
namespace po = boost::program_options;

/// A failure the user can act on; its message is printed as "mocap <command>: <message>" and
/// the program exits with ExitCode (1 unless a command documents otherwise).
class CommandError : public std::runtime_error
{
public:
  explicit CommandError(const std::string& message, int exitCode = 1)
    : std::runtime_error(message)
    , ExitCode(exitCode)
  {
  }
  int ExitCode;
};

/// Exit code of a refused command line: unknown, malformed, out-of-range or conflicting options,
/// or an output that would overwrite an input. Refused before any work is done.
constexpr int UsageExit = 2;

/// Wrong or conflicting options: printed with a pointer to --help, exit code UsageExit.
class UsageError : public CommandError
{
public:
  explicit UsageError(const std::string& message)
    : CommandError(message, UsageExit)
  {
  }
};

/// A file a command writes, and the option that names it (for messages); a folder of files
/// (an animation's frames) when Folder is set.
struct NamedOutput
{
  std::string Option;
  std::string Path;
  bool Folder = false;
};

/// Declares the overrides every subcommand implements (Name, Validate and any extra state are
/// declared by the command itself), in the manner of vtkTypeMacro.
#define mocapCommandOverrides()                                                                    \
  std::string Summary() const override;                                                            \
  std::string Usage() const override;                                                              \
  void AddOptions(                                                                                 \
    po::options_description& options, po::positional_options_description& positional) override;    \
  int Execute(std::ostream& out, std::ostream& err) override

class Command
{
public:
  virtual ~Command() = default;
  virtual std::string Name() const = 0;
  /// One line for `mocap --help`.
  virtual std::string Summary() const = 0;
  /// A usage line and an example for `mocap <command> --help`.
  virtual std::string Usage() const = 0;
  virtual void AddOptions(
    po::options_description& options, po::positional_options_description& positional) = 0;
  /// Checks option combinations; throws UsageError.
  virtual void Validate(const po::variables_map&) {}
  /// Every file or folder the command reads, as given (OutputSafety.h checks outputs against
  /// them). Folders count with the recordings and skeletons they hold.
  virtual std::vector<std::string> InputPaths() const { return {}; }
  /// Every file the command writes; empty paths (standard output) are ignored.
  virtual std::vector<NamedOutput> OutputPaths() const { return {}; }
  /// Runs the command; returns the exit code. Throws CommandError on failure.
  virtual int Execute(std::ostream& out, std::ostream& err) = 0;
  /// True when `arguments` (those after the command's name) make a command that mostly computes
  /// draw (`eval --plot`): `mocap` hands such a command line to `mocap-draw` (Drawings.h).
  virtual bool Draws(const std::vector<std::string>& arguments) const
  {
    (void)arguments;
    return false;
  }
};

/// True when `arguments` give the option `--<name>` (or `-<letter>`), with its value or not, or a
/// beginning of its name (`--plo`), which the parser takes when no other option begins so.
bool GivesOption(
  const std::vector<std::string>& arguments, const std::string& name, char letter = 0);

/// Throws UsageError "<option>: expected <low> to <high>, found <value>" unless low <= value <=
/// high (NaN is outside every range).
void RequireRange(const char* option, double value, double low, double high);
/// The same for a range the core or a filter declares, named by its option.
void RequireRange(const ParameterRange& range, double value);
/// The same for integers.
void RequireRange(const char* option, long long value, long long low, long long high);
inline void RequireRange(const char* option, int value, long long low, long long high)
{
  RequireRange(option, static_cast<long long>(value), low, high);
}

/// Throws CommandError with every error of `diagnostics` when there is one.
void ThrowIfErrors(const Diagnostics& diagnostics);
/// Prints warnings of `diagnostics` to `err` as "warning: path:line: ...".
void PrintWarnings(const Diagnostics& diagnostics, std::ostream& err);

/// A progress callback for long work: "<verb> done/total <unit>". On a terminal (`err` is the
/// process's standard error and a tty) it rewrites one line, ending it when done == total;
/// elsewhere (a log, a pipe) it writes a line per tenth of the work or per 5 s, and the last.
std::function<void(std::size_t, std::size_t)> ProgressLine(
  std::ostream& err, const std::string& verb, const std::string& unit);
/// The same for work measured as a fraction (a VTK algorithm's progress): "<verb> 40%".
std::function<void(double)> ProgressPercent(std::ostream& err, const std::string& verb);

/// Says on `err` what a command wrote to a file: "wrote <path>: <what>".
void ReportWritten(std::ostream& err, const std::string& path, const std::string& what);
/// "1 frame", "2 frames", "1 mismatch", "3 mismatches", "2 copies".
std::string Counted(long long count, const std::string& noun);

} // namespace apps
} // namespace mocap

#endif
