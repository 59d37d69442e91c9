// SPDX-License-Identifier: BSD-3-Clause
#include "Core/FileText.h"

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/TextCursor.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace mocap
{

bool ReadFileText(const std::string& path, std::string& text, Diagnostics& diagnostics,
  std::uint64_t maximumBytes, const char* limitOption)
{
  std::error_code code;
  if (std::filesystem::is_directory(path, code))
  {
    diagnostics.Error(path, 0, "expected a file, found a directory");
    return false;
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file)
  {
    diagnostics.Error(path, 0, std::string("cannot open: ") + std::strerror(errno));
    return false;
  }
  // One allocation of the file's size, then one read; loop for files that grow or lie about it.
  std::error_code sizeError;
  const auto size = std::filesystem::file_size(path, sizeError);
  const auto tooLarge = [&](std::uint64_t bytes)
  {
    diagnostics.Expected(path, 0,
      InputLimits::Describe(static_cast<std::int64_t>(maximumBytes), "bytes", limitOption),
      "a file of " + std::to_string(bytes) + " bytes");
    return false;
  };
  if (!sizeError && size > maximumBytes)
  {
    return tooLarge(size);
  }
  text.assign(sizeError ? 0 : static_cast<std::size_t>(size), '\0');
  std::size_t filled = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), file.get());
  text.resize(filled);
  char buffer[1 << 16];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof(buffer), file.get())) > 0)
  {
    if (text.size() + count > maximumBytes)
    {
      return tooLarge(text.size() + count);
    }
    text.append(buffer, count);
  }
  if (std::ferror(file.get()))
  {
    diagnostics.Error(path, 0, std::string("cannot read: ") + std::strerror(errno));
    return false;
  }
  return true;
}

std::string LowerExtension(const std::string& path)
{
  return ToLower(std::filesystem::path(path).extension().string());
}

} // namespace mocap
