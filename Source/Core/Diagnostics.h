// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Diagnostics.h
 * @brief The one error and warning funnel of the mocap core.
 *
 * Core functions never throw: they report into a Diagnostics and return a status. Every message
 * names where it happened (`path:line:` or `path:` when no line applies) and, for malformed input,
 * reads "expected ..., found ...". VTK adapters turn errors into vtkErrorMacro; the command line
 * prints them.
 */
#ifndef mocap_Diagnostics_h
#define mocap_Diagnostics_h

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

enum class Severity
{
  Warning,
  Error
};

struct Diagnostic
{
  Severity Level = Severity::Error;
  std::string Path;
  std::size_t Line = 0; // 1-based; 0 when the message is about the whole file
  std::string Message;

  /// "path:line: message", or "path: message" when Line is 0.
  std::string ToString() const;
};

class Diagnostics
{
public:
  void Error(std::string_view path, std::size_t line, std::string message);
  void Warning(std::string_view path, std::size_t line, std::string message);
  /// Error reading "expected <expected>, found <found>".
  void Expected(
    std::string_view path, std::size_t line, std::string_view expected, std::string_view found);

  /// Adds every entry of `other`, in order (work done apart, on another thread, reported here).
  void Append(const Diagnostics& other);

  bool HasErrors() const { return this->ErrorCount > 0; }
  const std::vector<Diagnostic>& Entries() const { return this->Items; }
  /// The first error as a string; empty when there is none.
  std::string FirstError() const;
  /// Every error and warning, one per line, warnings prefixed "warning: ".
  std::string Report() const;
  void Clear();

private:
  std::vector<Diagnostic> Items;
  std::size_t ErrorCount = 0;
};

/// A token quoted for a message: 'abc', or "end of line" / "end of file" when empty.
std::string Quote(std::string_view token, bool atEndOfFile = false);
/// A number quoted for a message in its shortest exact form: '-10', '0.0083'.
std::string QuoteNumber(double value);

} // namespace mocap

#endif
