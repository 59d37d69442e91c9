// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Csv.h"

#include "Common/PrintableText.h"

namespace mocap
{
namespace apps
{

std::string CsvField(std::string_view raw)
{
  // Line breaks and tabs are data a quoted field carries; other control characters are not.
  const std::string text = EscapeControls(raw, "\t\r\n");
  if (text.find_first_of(",\"\r\n") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (char c : text)
  {
    quoted += c;
    if (c == '"')
    {
      quoted += '"';
    }
  }
  return quoted + '"';
}

}
}
