#include "accuracy/ClassificationAccuracy.h"
#include "common/ClassNames.h"
#include "common/Errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sparsevr;
using namespace sparsevr::accuracy;

TEST(ClassificationAccuracy, IdenticalLabelsScoreOne)
{
  const std::vector<int> truth{ 1, 1, 2, 2, 3, 3, 3, 1 };
  const auto m = confusionMatrix(truth.data(), truth.data(), truth.size());
  const auto s = classScores(m);
  ASSERT_EQ(s.size(), 3u);
  for (const auto& c : s)
  {
    EXPECT_DOUBLE_EQ(c.dice, 1.0);
    EXPECT_DOUBLE_EQ(c.precision, 1.0);
    EXPECT_DOUBLE_EQ(c.recall, 1.0);
  }
  EXPECT_DOUBLE_EQ(meanForegroundDice(s, backgroundClasses({}, 3)), 1.0);
}

TEST(ClassificationAccuracy, ConstructedCaseHasKnownScores)
{
  // truth:     1 1 1 1 2 2 2 2 2 2
  // predicted: 1 1 2 1 2 2 2 1 1 2   -> class 2: TP 4, FP 1, FN 2
  const std::vector<int> truth{ 1, 1, 1, 1, 2, 2, 2, 2, 2, 2 };
  const std::vector<int> predicted{ 1, 1, 2, 1, 2, 2, 2, 1, 1, 2 };
  const auto m = confusionMatrix(truth.data(), predicted.data(), truth.size());
  EXPECT_EQ(m.at(1, 1), 3u);
  EXPECT_EQ(m.at(1, 2), 1u);
  EXPECT_EQ(m.at(2, 1), 2u);
  EXPECT_EQ(m.at(2, 2), 4u);
  const auto s = classScores(m);
  EXPECT_DOUBLE_EQ(s[1].dice, 8.0 / 11.0);
  EXPECT_DOUBLE_EQ(s[1].precision, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(s[1].recall, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(s[0].dice, 6.0 / 9.0);
  EXPECT_DOUBLE_EQ(meanForegroundDice(s, backgroundClasses({}, 2)), 8.0 / 11.0)
    << "without names class 1 is background and not in the mean";
  // named classes: only those named like a background are left out (EM data: membrane, cell)
  EXPECT_DOUBLE_EQ(meanForegroundDice(s, backgroundClasses({ "membrane", "cell interior" }, 2)),
    (6.0 / 9.0 + 8.0 / 11.0) / 2);
  EXPECT_DOUBLE_EQ(meanForegroundDice(s, backgroundClasses({ "lesion", " Background " }, 2)), 6.0 / 9.0);
}

TEST(ClassificationAccuracy, UnlabeledTruthIsIgnoredAndUnclassifiedCountsAgainstRecall)
{
  const std::vector<int> truth{ 0, 0, 2, 2, 2, 1 };
  const std::vector<int> predicted{ 2, 2, 2, 0, 2, 1 };
  const auto m = confusionMatrix(truth.data(), predicted.data(), truth.size());
  EXPECT_EQ(m.ignored, 2u);
  EXPECT_EQ(m.unclassified, 1u);
  const auto s = classScores(m);
  EXPECT_DOUBLE_EQ(s[1].recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s[1].precision, 1.0);
  EXPECT_DOUBLE_EQ(s[1].dice, 4.0 / 5.0);
}

TEST(ClassificationAccuracy, AbsentClassesAreUndefinedAndLeftOutOfTheMean)
{
  const std::vector<int> truth{ 1, 1, 3, 3 };
  const std::vector<int> predicted{ 1, 1, 3, 1 };
  const auto s = classScores(confusionMatrix(truth.data(), predicted.data(), truth.size()));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_TRUE(std::isnan(s[1].dice));
  EXPECT_DOUBLE_EQ(s[2].dice, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(meanForegroundDice(s, backgroundClasses({}, 3)), 2.0 / 3.0);
}

TEST(ClassificationAccuracy, RefusesArraysWithoutClasses)
{
  const std::vector<int> zeros{ 0, 0, 0 };
  EXPECT_THROW(confusionMatrix(zeros.data(), zeros.data(), zeros.size()), InputError);
}

// The second audit: truth -1 was dropped silently, and an all-0 truth gave MeanDice NaN with no
// word of why. Every NaN and every voxel left out now comes with a note.
TEST(ClassificationAccuracy, NegativeTruthIsCountedAndExplained)
{
  const std::vector<int> truth{ -1, -1, -3, 0, 1, 2 };
  const std::vector<int> predicted{ 1, 2, 2, 1, 1, 2 };
  const auto m = confusionMatrix(truth.data(), predicted.data(), truth.size());
  EXPECT_EQ(m.ignored, 4u);
  EXPECT_EQ(m.negativeTruth, 3u);
  EXPECT_EQ(m.lowestTruth, -3);
  const auto s = classScores(m);
  const auto notes = scoreNotes(m, s, { "background", "cell" }, meanForegroundDice(s, backgroundClasses({}, 2)));
  ASSERT_FALSE(notes.empty());
  EXPECT_TRUE(notes[0].warn);
  EXPECT_NE(notes[0].text.find("3 voxel(s) have a negative true label (the lowest is -3)"), std::string::npos)
    << notes[0].text;
}

TEST(ClassificationAccuracy, ATruthThatLabelsNothingSaysWhyEverythingIsNaN)
{
  const std::vector<int> truth{ 0, 0, 0, 0 };
  const std::vector<int> predicted{ 1, 2, 2, 1 };
  const auto m = confusionMatrix(truth.data(), predicted.data(), truth.size());
  const auto s = classScores(m);
  const double mean = meanForegroundDice(s, backgroundClasses({}, 2));
  ASSERT_TRUE(std::isnan(mean));
  const auto notes = scoreNotes(m, s, {}, mean);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(notes[0].warn);
  EXPECT_NE(notes[0].text.find("The true label array labels no voxel (all 4 voxels have truth 0 or less)"),
    std::string::npos)
    << notes[0].text;
}

TEST(ClassificationAccuracy, EveryNaNScoreHasANote)
{
  // class 2 absent from both, class 3 never predicted, class 4 predicted but not true
  const std::vector<int> truth{ 1, 1, 3, 3, 1 };
  const std::vector<int> predicted{ 1, 1, 1, 1, 4 };
  const auto m = confusionMatrix(truth.data(), predicted.data(), truth.size());
  const auto s = classScores(m);
  const auto notes = scoreNotes(m, s, { "background", "a", "b", "c" }, 0.0);
  std::string all;
  for (const auto& n : notes)
  {
    all += n.text + "\n";
    EXPECT_FALSE(n.warn) << n.text;
  }
  EXPECT_NE(all.find("Occurring in neither the truth nor the prediction: 'a'."), std::string::npos) << all;
  EXPECT_NE(all.find("Never predicted: 'b'."), std::string::npos) << all;
  EXPECT_NE(all.find("Predicted but absent from the truth: 'c'."), std::string::npos) << all;
  EXPECT_TRUE(std::isnan(s[1].dice) && std::isnan(s[2].precision) && std::isnan(s[3].recall));
}
