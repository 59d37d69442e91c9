// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/SceneFiles.h"

#include "Core/Diagnostics.h"
#include "Core/FileText.h"
#include "Core/InputLimits.h"

#include <algorithm>
#include <filesystem>

namespace mocap
{
namespace
{
/// The JSON string starting after the quote at `at`, or false when it holds an escape other than
/// \" \\ \/ (a uri never needs one) or is not closed.
bool ReadJsonString(const std::string& text, std::size_t at, std::string& value)
{
  value.clear();
  for (std::size_t i = at; i < text.size(); ++i)
  {
    if (text[i] == '"')
    {
      return true;
    }
    if (text[i] == '\\')
    {
      if (++i == text.size() || std::string("\"\\/").find(text[i]) == std::string::npos)
      {
        return false;
      }
    }
    value += text[i];
  }
  return false;
}

int HexValue(char c)
{
  return c >= '0' && c <= '9' ? c - '0'
    : c >= 'a' && c <= 'f'    ? c - 'a' + 10
    : c >= 'A' && c <= 'F'    ? c - 'A' + 10
                              : -1;
}

std::string PercentDecoded(const std::string& uri)
{
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i)
  {
    if (uri[i] == '%' && i + 2 < uri.size() && HexValue(uri[i + 1]) >= 0 &&
      HexValue(uri[i + 2]) >= 0)
    {
      decoded += static_cast<char>(HexValue(uri[i + 1]) * 16 + HexValue(uri[i + 2]));
      i += 2;
      continue;
    }
    decoded += uri[i];
  }
  return decoded;
}
}

std::vector<std::string> SceneDependencies(const std::string& path)
{
  std::string text;
  Diagnostics ignored; // a .gltf that cannot be read is the reader's to report
  if (LowerExtension(path) != ".gltf" || !CheckReadableFile(path, ignored) ||
    !ReadFileText(path, text, ignored, InputLimits().MaximumFileBytes))
  {
    return {};
  }
  return SceneDependencies(path, text);
}

std::vector<std::string> SceneDependencies(const std::string& path, const std::string& text)
{
  std::vector<std::string> files;
  if (LowerExtension(path) != ".gltf")
  {
    return files;
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (std::size_t at = text.find("\"uri\""); at != std::string::npos;
       at = text.find("\"uri\"", at + 5))
  {
    std::size_t i = text.find_first_not_of(" \t\r\n", at + 5);
    if (i == std::string::npos || text[i] != ':')
    {
      continue;
    }
    i = text.find_first_not_of(" \t\r\n", i + 1);
    std::string uri;
    if (i == std::string::npos || text[i] != '"' || !ReadJsonString(text, i + 1, uri) ||
      uri.empty() || uri.compare(0, 5, "data:") == 0)
    {
      continue;
    }
    for (const std::string& name : { PercentDecoded(uri), uri })
    {
      const std::string file = (folder / name).lexically_normal().string();
      if (StampOf(file).Exists)
      {
        if (std::find(files.begin(), files.end(), file) == files.end())
        {
          files.push_back(file);
        }
        break;
      }
    }
  }
  return files;
}

} // namespace mocap
