// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace mocap
{
namespace apps
{

std::string JsonString(std::string_view text)
{
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const auto byte = static_cast<unsigned char>(text[i]);
    switch (byte)
    {
      case '"':
        out += "\\\"";
        continue;
      case '\\':
        out += "\\\\";
        continue;
      case '\n':
        out += "\\n";
        continue;
      case '\t':
        out += "\\t";
        continue;
      default:
        break;
    }
    if (byte < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", byte);
      out += escaped;
    }
    else if (byte < 0x80)
    {
      out += static_cast<char>(byte);
    }
    else
    {
      // Copy a well-formed UTF-8 sequence; replace anything else (e.g. Latin-1 bytes).
      const std::size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC2 ? 2 : 0;
      bool valid = length > 0 && byte < 0xF5 && i + length <= text.size();
      for (std::size_t k = 1; valid && k < length; ++k)
      {
        valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
      }
      if (valid)
      {
        out.append(text.substr(i, length));
        i += length - 1;
      }
      else
      {
        out += "\xEF\xBF\xBD";
      }
    }
  }
  return out + "\"";
}

std::string FormatNumber(const char* format, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string JsonNumber(double value)
{
  return std::isfinite(value) ? FormatNumber("%.10g", value) : "null";
}

std::string ShellWord(std::string_view text)
{
  const bool plain = !text.empty() &&
    std::all_of(text.begin(), text.end(),
      [](char c)
      {
        return std::isalnum(static_cast<unsigned char>(c)) ||
          std::string_view("@%+=:,./_-").find(c) != std::string_view::npos;
      });
  if (plain)
  {
    return std::string(text);
  }
  std::string quoted = "'";
  for (char c : text)
  {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}
}
}
