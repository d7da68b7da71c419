// The one mapping from class names to probability array names (common/ClassNames.h): distinct
// classes get distinct arrays whatever their names, the arrays use only the characters ParaView
// keeps when it registers their lookup tables, and blank names are no names.
#include "common/ClassNames.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>
#include <vector>

using namespace sparsevr;

namespace
{
using Names = std::vector<std::string>;

bool onlyKeptCharacters(const std::string& s)
{
  for (char c : s)
  {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok)
    {
      return false;
    }
  }
  return true;
}

// Names built from pieces that map alike: blanks, '_', '-', digits, accented and CJK letters.
Names randomNames(std::mt19937& rng, int count)
{
  static const std::vector<std::string> pieces = { "a", "b", "_", " ", "-", "3", "_3", "\xC3\xA4" /* ä */,
    "\xC3\xB6" /* ö */, "\xE9\xAA\xA8" /* 骨 */, "\xE8\x82\x89" /* 肉 */, "U00E4", "\xFF" /* not UTF-8 */, "" };
  std::uniform_int_distribution<std::size_t> piece(0, pieces.size() - 1);
  std::uniform_int_distribution<int> length(0, 4);
  Names names;
  for (int c = 0; c < count; ++c)
  {
    std::string n;
    for (int k = length(rng); k > 0; --k)
    {
      n += pieces[piece(rng)];
    }
    names.push_back(n);
  }
  return names;
}
} // namespace

TEST(ClassArrayNames, NamesThatSanitiseAlikeKeepOneArrayEach)
{
  // the audit's cases: before, class 3's array replaced class 1's, or two classes shared "____"
  EXPECT_EQ(classArrayNames({ "a_b_3", "a b", "a-b" }, 3),
    (Names{ "Probability_a_b_3", "Probability_a_b", "Probability_a_b_3_1" }));
  EXPECT_EQ(classArrayNames({ "a b", "a_b" }, 2), (Names{ "Probability_a_b", "Probability_a_b_2" }));
  EXPECT_EQ(classArrayNames({ "\xE9\xAA\xA8", "\xE8\x82\x89" }, 2), (Names{ "Probability_U9AA8", "Probability_U8089" }));
  EXPECT_EQ(classArrayNames({ "Z\xC3\xA4hne", "Z\xC3\xB6hne" }, 2),
    (Names{ "Probability_ZU00E4hne", "Probability_ZU00F6hne" }));
  // unnamed and repeated classes are named as uniqueClassNames names them
  EXPECT_EQ(classArrayNames({ "bg", "same", "same", "" }, 4),
    (Names{ "Probability_bg", "Probability_same", "Probability_same_3", "Probability_class4" }));
  EXPECT_EQ(classArrayNames({ "letter a" }, 1, "P_"), (Names{ "P_letter_a" }));
}

TEST(ClassArrayNames, SuffixEncodesEveryCharacterOutsideTheKeptSet)
{
  EXPECT_EQ(classArraySuffix("letter a"), "letter_a");
  EXPECT_EQ(classArraySuffix("back-ground_2"), "back_ground_2");
  EXPECT_EQ(classArraySuffix("\xC3\xA4"), "U00E4");
  EXPECT_EQ(classArraySuffix("\xF0\x9F\x98\x80"), "U1F600"); // an emoji, 4 UTF-8 bytes
  EXPECT_EQ(classArraySuffix("a\xFF" "b"), "aXFFb");          // not UTF-8: the byte in hex
  EXPECT_EQ(classArraySuffix("\xE9\xAA"), "XE9XAA");          // a sequence cut short
}

TEST(ClassArrayNames, DistinctKeptCharactersAndPrefixStableForRandomNames)
{
  std::mt19937 rng(24);
  for (int trial = 0; trial < 2000; ++trial)
  {
    const int L = 1 + trial % 6;
    const Names names = randomNames(rng, L);
    const Names arrays = classArrayNames(names, L);
    ASSERT_EQ(arrays.size(), static_cast<std::size_t>(L));
    EXPECT_EQ(std::set<std::string>(arrays.begin(), arrays.end()).size(), arrays.size()) << "trial " << trial;
    for (const std::string& a : arrays)
    {
      EXPECT_TRUE(onlyKeptCharacters(a)) << a;
    }
    // the forest writes uniqueClassNames as LabelNames; the Probabilistic Volume maps those
    EXPECT_EQ(classArrayNames(uniqueClassNames(names, L), L), arrays) << "trial " << trial;
    // class c's array depends on classes 1..c only (the panel may list more classes than the seeds use)
    const Names fewer = classArrayNames(names, L - 1);
    EXPECT_EQ(fewer, Names(arrays.begin(), arrays.end() - 1)) << "trial " << trial;
  }
}

TEST(ClassNames, BlankNameIsNoNameAndNoRepeat)
{
  const Names names = { "a", "  ", "b" };
  EXPECT_EQ(uniqueClassNames(names, 3), (Names{ "a", "class2", "b" }));
  EXPECT_EQ(renamedClassesNotice(names, uniqueClassNames(names, 3)), "");
  EXPECT_FALSE(isGivenName(" \t"));
  EXPECT_TRUE(isGivenName(" x "));
}
