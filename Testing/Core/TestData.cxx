// SPDX-License-Identifier: BSD-3-Clause
#include "TestData.h"

#include "Index/IndexBuilder.h"
#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace mocap
{
namespace test
{

std::string DataPath(const std::string& relative)
{
  return std::string(MOCAP_DATA_DIR) + "/" + relative;
}

MotionDatabase IndexOf(
  const std::vector<std::string>& relativePaths, int threads, IndexBuildReport* reportOut)
{
  MotionDatabase database;
  Diagnostics diagnostics;
  EXPECT_TRUE(database.Configure(
    MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics));
  IndexBuildOptions build;
  for (const std::string& path : relativePaths)
  {
    build.Paths.push_back(DataPath(path));
  }
  build.Threads = threads;
  IndexBuildReport report;
  EXPECT_TRUE(AddMotionFiles(database, build, report, diagnostics)) << diagnostics.Report();
  // The shared data's only unindexable files are the AMC files without their ASF.
  for (const SkippedFile& skipped : report.Skipped)
  {
    EXPECT_NE(skipped.Reason.find("expected a skeleton (ASF)"), std::string::npos)
      << skipped.Reason;
  }
  if (reportOut)
  {
    *reportOut = report;
  }
  return database;
}

const MotionDatabase& Hdm05Database()
{
  static const MotionDatabase database = IndexOf({ "hdm05" });
  return database;
}

Motion Load(const std::string& relative, const std::string& skeletonRelative)
{
  return LoadFile(DataPath(relative), skeletonRelative.empty() ? "" : DataPath(skeletonRelative));
}

Motion LoadFile(const std::string& path, const std::string& skeletonPath)
{
  LoadOptions options;
  options.Path = path;
  options.SkeletonPath = skeletonPath;
  Motion motion;
  Diagnostics diagnostics;
  EXPECT_TRUE(LoadMotion(options, motion, diagnostics)) << diagnostics.Report();
  return motion;
}

PositionRows ParsePositionCsv(std::istream& in, std::string* header)
{
  PositionRows rows;
  std::string line;
  std::getline(in, line);
  if (header)
  {
    *header = line;
  }
  while (std::getline(in, line))
  {
    std::stringstream stream(line);
    std::string fileColumn, frame, joint, x, y, z;
    std::getline(stream, fileColumn, ',');
    std::getline(stream, frame, ',');
    std::getline(stream, joint, ',');
    std::getline(stream, x, ',');
    std::getline(stream, y, ',');
    std::getline(stream, z, ',');
    rows[{ std::stoi(frame), joint }] = Eigen::Vector3d(std::stod(x), std::stod(y), std::stod(z));
  }
  return rows;
}

PositionRows ReadFkref(const std::string& csvName)
{
  std::ifstream file(DataPath("fkref/" + csvName));
  EXPECT_TRUE(file) << "cannot open fkref/" << csvName;
  return ParsePositionCsv(file);
}

std::vector<std::map<std::string, std::string>> ReadLabels()
{
  std::ifstream file(DataPath("labels.tsv"));
  EXPECT_TRUE(file) << "cannot open labels.tsv";
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  const auto split = [](const std::string& text)
  {
    std::vector<std::string> fields;
    std::stringstream stream(text);
    std::string field;
    while (std::getline(stream, field, '\t'))
    {
      fields.push_back(field);
    }
    if (!text.empty() && text.back() == '\t')
    {
      fields.emplace_back();
    }
    return fields;
  };
  std::getline(file, line);
  columns = split(line);
  while (std::getline(file, line))
  {
    const std::vector<std::string> fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < columns.size(); ++i)
    {
      row[columns[i]] = i < fields.size() ? fields[i] : "";
    }
    rows.push_back(row);
  }
  return rows;
}

std::string MakeTemporaryFolder(const std::string& name)
{
  // Removed when the test process ends, so that runs leave nothing behind.
  struct Folders
  {
    std::vector<std::filesystem::path> Made;
    ~Folders()
    {
      for (const std::filesystem::path& folder : this->Made)
      {
        std::error_code ignored;
        std::filesystem::remove_all(folder, ignored);
      }
    }
  };
  static Folders folders;
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
    ("mocap-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  folders.Made.push_back(folder);
  return folder.string();
}

std::string FileBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

}
}
