// The field-trial report: no data is not zero, lost messages are said first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "agri_machine_stack/quality/seed_spacing.hpp"
#include "agri_machine_stack/quality/trial_report.hpp"
#include "test_dir.hpp"

using namespace agri_machine_stack::quality;

TEST(TrialReport, NoSpacingGivesNullIndicesAndSaysSoFirst) {
  TrialReport r;
  r.bag = "empty.bag";
  const auto j = r.reportJson();
  EXPECT_EQ(j["planter"]["count"], 0);
  for (const char* k : {"qualified_index", "multiple_index", "miss_index", "cv_qualified_percent",
                        "precision_percent", "singulation_percent", "mean_m"}) {
    EXPECT_TRUE(j["planter"][k].is_null()) << k;
  }
  EXPECT_FALSE(j.contains("seedbed"));
  const std::string md = r.markdown();
  const auto first = md.substr(0, md.find("## Seed spacing"));
  EXPECT_NE(first.find("No seed spacings were measured"), std::string::npos) << md;
  EXPECT_NE(first.find("No surface profile lines were measured"), std::string::npos) << md;
  EXPECT_NE(md.find("| planter | all | (per row) | 0 | — | — | — | — | — |"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("0.00"), std::string::npos) << md;
}

TEST(TrialReport, IndicesOverFewQualifiedSpacingsAndLostMessages) {
  TrialReport r;
  // Row 1 (Xr 0.1 m): 0.1 qualified, 0.3 a miss: indices defined, the CV over one
  // qualified spacing is not.
  r.rows[1] = {"corn", 0.1, {0.1, 0.3}};
  r.seedbed = SeedbedFigures{};
  r.seedbed->profile_lines = 4;
  r.seedbed->flatness_mm = 7.5;
  r.messages["/seed_drops"] = {120, 100};
  r.messages["/implement/odom"] = {50, 50};
  const auto j = r.reportJson();
  const auto& row = j["rows"]["1"];
  EXPECT_DOUBLE_EQ(row["qualified_index"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(row["miss_index"].get<double>(), 50.0);
  EXPECT_TRUE(row["cv_qualified_percent"].is_null());
  EXPECT_TRUE(row["precision_percent"].is_null());
  EXPECT_DOUBLE_EQ(j["seedbed"]["flatness_mm"].get<double>(), 7.5);
  EXPECT_TRUE(j["seedbed"]["tillage_depth_mean_m"].is_null());  // no depth reading
  EXPECT_EQ(j["messages"]["/seed_drops"]["lost"], 20);
  EXPECT_FALSE(j["messages"]["/implement/odom"].contains("lost"));
  const std::string md = r.markdown();
  const auto first = md.substr(0, md.find("## Seed spacing"));
  EXPECT_NE(first.find("20 messages of the bag were not received"), std::string::npos) << md;
  EXPECT_EQ(first.find("No seed spacings"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | corn | 100.00 | 2 | 50.00 | 0.00 | 50.00 | — | — |"), std::string::npos)
      << md;
}

TEST(TrialReport, WritesItsFilesOrSaysWhyNot) {
  TrialReport r;
  r.rows[2] = {"soybean", 0.08, {0.08, 0.081, 0.079}};
  const std::string dir = agri_test::tempDir() + "/trial_report_files";
  std::filesystem::remove_all(dir);
  r.write(dir);
  for (const char* f :
       {"report.json", "plot_data.json", "report.md", "spacings.csv", "spacing_histogram.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }
  std::ifstream csv(dir + "/spacings.csv");
  std::string line;
  size_t lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 4u);  // the header and the three spacings
  // A folder under a file cannot be made: the error names it.
  try {
    r.write(dir + "/report.md/sub");
    FAIL();
  } catch (const QualityError& e) {
    EXPECT_NE(std::string(e.what()).find("report.md/sub"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(TrialReport, PlotDataCountsTheHistogramInBinsOfXr) {
  TrialReport r;
  // Xr 80 mm: 84 and 81.2 mm are 1.05 and 1.015 Xr (bin 1.0-1.1), 76 mm is 0.95 Xr (bin
  // 0.9-1.0), 400 mm is 5 Xr, beyond the last bin (4 Xr).
  r.rows[3] = {"soybean", 0.08, {0.084, 0.0812, 0.076, 0.4}};
  const auto h = r.plotData()["rows"]["3"];
  EXPECT_EQ(h["count"], 4);
  ASSERT_EQ(h["histogram_xr"]["counts"].size(), 40u);
  EXPECT_EQ(h["histogram_xr"]["bin"], 0.1);
  for (size_t k = 0; k < 40; ++k) {
    const int want = k == 10 ? 2 : (k == 9 ? 1 : 0);
    EXPECT_EQ(h["histogram_xr"]["counts"][k], want) << k;
  }
  EXPECT_EQ(h["histogram_xr"]["outside"], 1);
}
