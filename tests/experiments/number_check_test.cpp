// The report's number check (experiments/number_check.h): it catches a number typed into
// a sentence, it accepts the run's and the paper's numbers, and a short reproduce and the
// committed results/paper_sim.md pass it, with every paper reference in the catalogue.
#include "experiments/number_check.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiments/paper_values.h"
#include "experiments/reproduce.h"
#include "tests/support/temp_dir.h"

namespace camstick::experiments {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string describe(const std::vector<ReportViolation>& violations) {
  std::string text;
  for (const ReportViolation& v : violations)
    text += "line " + std::to_string(v.line) + ": " + v.token + " in: " + v.sentence + "\n";
  return text;
}

TEST(NumberCheck, CatchesANumberThatIsNeitherInTheResultNorAPaperValue) {
  const nlohmann::json result = {{"mean_mm", 2.8312}, {"nested", {{"ratio", 6.18}, {"share", 0.42}}}, {"n", 28001}};
  const nlohmann::json paper = {{"ukf_mm", 2.44}};
  // Numbers of the result at the printed decimals, a ratio with its "x", a share as a
  // percentage, a paper value, names and code spans are all fine.
  EXPECT_TRUE(unexplained_numbers("Ours is 2.83 mm (2.8 mm at one decimal), 6.2x below, 42 % of it, over 28001 "
                                  "samples; the paper's 2.44 mm. X_1 and H2, `e1_tracking_dataset1.png`.\n",
                                  result, paper)
                  .empty());
  // A number typed into the sentence is caught, with its line.
  const auto v = unexplained_numbers("Intro.\nThe tracker noise at the camera is about 2.9 mm.\n", result, paper);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].token, "2.9");
  EXPECT_EQ(v[0].line, 2);
  // Rounding is checked at the printed digits: 2.831 rounds to 2.83, not to 2.84.
  EXPECT_EQ(unexplained_numbers("It is 2.84 mm.\n", result, paper).size(), 1u);
  // Table rows are printed from the JSON and not checked; prose is.
  EXPECT_TRUE(unexplained_numbers("| 1 | 9.99 |\n", result, paper).empty());
}

TEST(NumberCheck, PaperReferencesMustBeInTheCatalogue) {
  EXPECT_TRUE(unknown_paper_references("As in Table 3 and Fig. 13 (Sec. 4.2).\n").empty());
  const auto v = unknown_paper_references("The paper's Table 6 and its Fig. 14, and Sec. 7.1.\n");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].token, "Table 6");
  EXPECT_EQ(v[1].token, "Fig. 14");
  EXPECT_EQ(v[2].token, "Sec. 7.1");
}

TEST(NumberCheck, TheCatalogueIsThePapersNumbering) {
  // Tables 1..5 and figures 1..13 in order (the paper's table and figure/figure*
  // environments), each reference made from its number.
  ASSERT_EQ(paper::tables().size(), 5u);
  ASSERT_EQ(paper::figures().size(), 13u);
  for (size_t i = 0; i < paper::tables().size(); ++i) {
    EXPECT_EQ(paper::tables()[i].number, static_cast<int>(i + 1));
    EXPECT_EQ(paper::tables()[i].text, "Table " + std::to_string(i + 1));
  }
  for (size_t i = 0; i < paper::figures().size(); ++i) {
    EXPECT_EQ(paper::figures()[i].text, "Fig. " + std::to_string(i + 1));
  }
  EXPECT_EQ(paper::ref(paper::Table::kSimHandEye), "Table 3");
  EXPECT_EQ(paper::ref(paper::Table::kRealCameras), "Table 4");
  EXPECT_EQ(paper::ref(paper::Table::kRealOptical), "Table 5");
  EXPECT_EQ(paper::ref(paper::Figure::kUnderwaterExperiment), "Fig. 12");
  EXPECT_EQ(paper::ref(paper::Figure::kUnderwaterDataset), "Fig. 13");
}

TEST(NumberCheck, AShortReproduceStatesOnlyItsOwnAndThePapersNumbers) {
  const testing::TempDir dir;
  ReproduceOptions o;
  o.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  o.out_dir = dir.path();
  o.max_duration_s = 40.0;  // 308 images: enough for shortened hand-eye sets
  o.max_datasets = 2;
  o.figures = false;
  o.progress = false;
  // Every experiment but the rendered ones (E2R renders every image; V1's prose is
  // checked in its own short mode by the same function in vision_accuracy_test).
  o.only = {"E1", "E2", "E3", "E4", "E5", "E6", "U1"};
  o.command_line = "camstick reproduce --out results";
  const ReproduceSummary summary = reproduce(o);
  const std::string markdown = read_text(summary.markdown_path);
  const nlohmann::json json = nlohmann::json::parse(read_text(summary.json_path));
  const auto numbers = unexplained_numbers(markdown, json, paper::values_json());
  EXPECT_TRUE(numbers.empty()) << describe(numbers);
  const auto references = unknown_paper_references(markdown);
  EXPECT_TRUE(references.empty()) << describe(references);
  EXPECT_FALSE(paper_references(markdown).empty());
}

TEST(NumberCheck, TheCommittedReportStatesOnlyItsOwnAndThePapersNumbers) {
  const std::filesystem::path results = std::filesystem::path(CAMSTICK_SOURCE_DIR) / "results";
  const std::string markdown = read_text(results / "paper_sim.md");
  const nlohmann::json json = nlohmann::json::parse(read_text(results / "paper_sim.json"));
  ASSERT_FALSE(markdown.empty());
  if (!json.contains("paper_values")) {
    // Written by a camstick before the number check existed (its JSON lacks the paper
    // values); `camstick reproduce --out results` at this commit makes the check apply.
    GTEST_SKIP() << "results/paper_sim.json predates the number check (commit " << json.value("commit", "?") << ")";
  }
  const auto numbers = unexplained_numbers(markdown, json, paper::values_json());
  EXPECT_TRUE(numbers.empty()) << describe(numbers);
  const auto references = unknown_paper_references(markdown);
  EXPECT_TRUE(references.empty()) << describe(references);
}

}  // namespace
}  // namespace camstick::experiments
