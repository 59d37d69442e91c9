// SPDX-License-Identifier: BSD-3-Clause
#include "Common/PrintableText.h"

#include <algorithm>

namespace mocap
{
namespace apps
{
namespace
{
bool Escaped(char c, std::string_view kept)
{
  const auto byte = static_cast<unsigned char>(c);
  return (byte < 0x20 || byte == 0x7f) && kept.find(c) == std::string_view::npos;
}
}

bool HasControls(std::string_view text, std::string_view kept)
{
  return std::any_of(text.begin(), text.end(), [kept](char c) { return Escaped(c, kept); });
}

std::string EscapeControls(std::string_view text, std::string_view kept)
{
  static const char Hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text)
  {
    if (!Escaped(c, kept))
    {
      out += c;
      continue;
    }
    const auto byte = static_cast<unsigned char>(c);
    out += "\\x";
    out += Hex[byte >> 4];
    out += Hex[byte & 15];
  }
  return out;
}
}
}
