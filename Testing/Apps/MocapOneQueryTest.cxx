// SPDX-License-Identifier: BSD-3-Clause
// One query, one answer, wherever it runs: `mocap query`, the hit table of `mocap gallery` and
// of a scripted `mocap view` (--hits), and a default vtkMocapQueryFilter give the same hits,
// scores and relevances, with the features chosen from the example and with named features.
// (mocap.query in Python: Testing/TestMocapOneQuery.py.)
#include "Common/Csv.h"
#include "Common/Json.h"
#include "RunMocap.h"
#include "TestData.h"

#include "vtkMocapIndex.h"
#include "vtkMocapQueryFilter.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>

namespace mocap
{
namespace
{
using test::DataPath;
using test::RunMocap;

const std::string Squat = "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";

std::string FileText(const std::string& path)
{
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The filter's hit table in the columns and number formats of `mocap query --format csv`.
std::string AsCsv(vtkTable* table)
{
  std::ostringstream out;
  out << "rank,document,start_frame,end_frame,start_time,end_time,segments,mismatches,score,"
         "relevance\n";
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    const auto value = [&](const char* name) { return table->GetValueByName(r, name); };
    out << value("Rank").ToInt() << ',' << apps::CsvField(value("Document").ToString()) << ','
        << value("StartFrame").ToInt() << ',' << value("EndFrame").ToInt() << ','
        << apps::FormatNumber("%.4f", value("StartTime").ToDouble()) << ','
        << apps::FormatNumber("%.4f", value("EndTime").ToDouble()) << ','
        << value("Segments").ToInt() << ',' << value("Mismatches").ToInt() << ','
        << apps::FormatNumber("%.4f", value("Score").ToDouble()) << ','
        << apps::FormatNumber("%.3f", value("Relevance").ToDouble()) << '\n';
  }
  return out.str();
}

struct Route
{
  const char* Options;  // on the command line
  const char* Features; // the filter's Features
  int Mismatches;
};

class MocapOneQueryTest : public ::testing::TestWithParam<Route>
{
protected:
  static void SetUpTestSuite()
  {
    Index = "/tmp/mocap-one-query-" + std::to_string(::getpid()) + ".mocapidx";
    const auto run = RunMocap("index -q -o " + Index + " '" + DataPath("hdm05") + "'");
    ASSERT_EQ(run.ExitCode, 0) << run.Err;
  }
  static void TearDownTestSuite() { std::remove(Index.c_str()); }
  static std::string Index;
};
std::string MocapOneQueryTest::Index;

TEST_P(MocapOneQueryTest, EveryRouteGivesTheSameHits)
{
  const Route route = GetParam();
  const std::string example = " --example '" + DataPath(Squat) + "' " + route.Options;
  const auto query = RunMocap("query " + Index + example + " --format csv");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  EXPECT_GT(std::count(query.Out.begin(), query.Out.end(), '\n'), 5) << query.Out;

  const std::string galleryHits = Index + ".gallery.csv", image = Index + ".png";
  const auto gallery =
    RunMocap("gallery -q " + Index + example + " -o " + image + " --hits " + galleryHits);
  ASSERT_EQ(gallery.ExitCode, 0) << gallery.Err;
  EXPECT_EQ(FileText(galleryHits), query.Out) << "mocap gallery --hits";

  const std::string viewHits = Index + ".view.csv";
  const auto view = RunMocap(
    "view " + Index + example + " --keys space --screenshot " + image + " --hits " + viewHits);
  ASSERT_EQ(view.ExitCode, 0) << view.Err;
  EXPECT_EQ(FileText(viewHits), query.Out) << "mocap view --hits";

  vtkNew<vtkMocapIndex> index;
  ASSERT_EQ(index->Load(Index.c_str()), 1);
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName(DataPath(Squat).c_str());
  reader->SetIndex(index);            // read as indexed, as the command reads an indexed example
  vtkNew<vtkMocapQueryFilter> filter; // its defaults: mocap query's
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetIndex(index);
  filter->SetFeatures(route.Features);
  filter->SetMismatches(route.Mismatches);
  filter->Update();
  EXPECT_EQ(AsCsv(filter->GetOutput()), query.Out) << "a default vtkMocapQueryFilter";

  for (const std::string& path : { galleryHits, viewHits, image })
  {
    std::remove(path.c_str());
  }
}

INSTANTIATE_TEST_SUITE_P(Queries, MocapOneQueryTest,
  ::testing::Values(Route{ "", "", 0 },
    Route{ "--features A.kneeRightAngle,A.kneeLeftAngle --mismatches 1",
      "A.kneeRightAngle,A.kneeLeftAngle", 1 }),
  [](const ::testing::TestParamInfo<Route>& info)
  { return info.index == 0 ? std::string("Automatic") : std::string("NamedFeatures"); });

} // namespace
} // namespace mocap
