// core/enum_names.h: a table of {value, "name"} rows read both ways, as choices and as a message's list.
#include "core/enum_names.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gfxlab {
namespace {

enum class Fruit { Apple, Pear, Plum };

constexpr EnumName<Fruit> kFruitNames[] = {
    {Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Plum, "plum"}};
static_assert(one_to_one(kFruitNames));
static_assert(parse_name(kFruitNames, "pear") == Fruit::Pear, "usable in constant expressions");

constexpr EnumName<Fruit> kTwoNamesForOneValue[] = {{Fruit::Apple, "apple"}, {Fruit::Apple, "pomme"}};
constexpr EnumName<Fruit> kOneNameForTwoValues[] = {{Fruit::Apple, "apple"}, {Fruit::Pear, "apple"}};
static_assert(!one_to_one(kTwoNamesForOneValue));
static_assert(!one_to_one(kOneNameForTwoValues));

TEST(EnumNames, NameOfAndParseNameInvertEachOther) {
  for (Fruit f : {Fruit::Apple, Fruit::Pear, Fruit::Plum})
    EXPECT_TRUE(parse_name(kFruitNames, name_of(kFruitNames, f)) == f) << name_of(kFruitNames, f);
  EXPECT_STREQ(name_of(kFruitNames, Fruit::Plum), "plum");
}

TEST(EnumNames, AnUnknownNameIsNothingAndAMissingRowIsUnknown) {
  EXPECT_FALSE(parse_name(kFruitNames, "Pear"));  // exact: case and all
  EXPECT_FALSE(parse_name(kFruitNames, ""));
  constexpr EnumName<Fruit> apples_only[] = {{Fruit::Apple, "apple"}};
  EXPECT_STREQ(name_of(apples_only, Fruit::Pear), "unknown");
}

TEST(EnumNames, NamesInRowOrderAsChoicesAndAsAList) {
  EXPECT_EQ(names_of(kFruitNames), (std::vector<std::string>{"apple", "pear", "plum"}));
  EXPECT_EQ(name_list(kFruitNames), "apple, pear or plum");
  EXPECT_EQ(name_list(kFruitNames, ", "), "apple, pear, plum");
  constexpr EnumName<Fruit> one[] = {{Fruit::Plum, "plum"}};
  EXPECT_EQ(name_list(one), "plum");
}

}  // namespace
}  // namespace gfxlab
