// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Diagnostics.h"

#include <charconv>

namespace mocap
{

std::string Diagnostic::ToString() const
{
  std::string text = this->Path;
  if (this->Line > 0)
  {
    text += ':' + std::to_string(this->Line);
  }
  text += ": ";
  text += this->Message;
  return text;
}

void Diagnostics::Error(std::string_view path, std::size_t line, std::string message)
{
  this->Items.push_back({ Severity::Error, std::string(path), line, std::move(message) });
  ++this->ErrorCount;
}

void Diagnostics::Warning(std::string_view path, std::size_t line, std::string message)
{
  this->Items.push_back({ Severity::Warning, std::string(path), line, std::move(message) });
}

void Diagnostics::Append(const Diagnostics& other)
{
  this->Items.insert(this->Items.end(), other.Items.begin(), other.Items.end());
  this->ErrorCount += other.ErrorCount;
}

void Diagnostics::Expected(
  std::string_view path, std::size_t line, std::string_view expected, std::string_view found)
{
  this->Error(path, line, "expected " + std::string(expected) + ", found " + std::string(found));
}

std::string Diagnostics::FirstError() const
{
  for (const Diagnostic& item : this->Items)
  {
    if (item.Level == Severity::Error)
    {
      return item.ToString();
    }
  }
  return {};
}

std::string Diagnostics::Report() const
{
  std::string text;
  for (const Diagnostic& item : this->Items)
  {
    if (item.Level == Severity::Warning)
    {
      text += "warning: ";
    }
    text += item.ToString();
    text += '\n';
  }
  return text;
}

void Diagnostics::Clear()
{
  this->Items.clear();
  this->ErrorCount = 0;
}

std::string QuoteNumber(double value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return "'" + std::string(text, result.ptr) + "'";
}

std::string Quote(std::string_view token, bool atEndOfFile)
{
  if (token.empty())
  {
    return atEndOfFile ? "end of file" : "end of line";
  }
  constexpr std::size_t maxShown = 40;
  std::string shown(token.substr(0, maxShown));
  for (char& c : shown)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7f)
    {
      c = '?';
    }
  }
  return "'" + shown + (token.size() > maxShown ? "...'" : "'");
}

} // namespace mocap
