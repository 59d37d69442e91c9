// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Csv.h"

namespace mocap
{
namespace apps
{

std::string CsvField(std::string_view text)
{
  if (text.find_first_of(",\"\r\n") == std::string_view::npos)
  {
    return std::string(text);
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
