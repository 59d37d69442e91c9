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

namespace mocap
{
class Diagnostics;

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

/// Wrong or conflicting options: printed with a pointer to --help, exit code 1.
class UsageError : public CommandError
{
public:
  using CommandError::CommandError;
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
  /// Runs the command; returns the exit code. Throws CommandError on failure.
  virtual int Execute(std::ostream& out, std::ostream& err) = 0;
};

/// Throws CommandError with every error of `diagnostics` when there is one.
void ThrowIfErrors(const Diagnostics& diagnostics);
/// Prints warnings of `diagnostics` to `err` as "warning: path:line: ...".
void PrintWarnings(const Diagnostics& diagnostics, std::ostream& err);

/// A progress callback for long work: rewrites "<verb> done/total <unit>" on one line of `err`,
/// ending it with a newline when done == total.
std::function<void(std::size_t, std::size_t)> ProgressLine(
  std::ostream& err, const std::string& verb, const std::string& unit);

} // namespace apps
} // namespace mocap

#endif
