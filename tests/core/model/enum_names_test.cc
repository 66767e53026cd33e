#include "core/model/enum_names.h"

#include <gtest/gtest.h>

// The one Name/Parse mechanism: a table names each value once, Parse inverts Name, and a name
// not in the table parses to nothing.

namespace hopsweep::model {
namespace {

enum class Colour { kRed, kGreen, kBlue, kUnnamed };

constexpr EnumNames<Colour, 3> kColours = {{{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}}};

TEST(EnumNamesTest, ParseInvertsNameAndRefusesOtherNames) {
  for (const auto& [value, name] : kColours) {
    EXPECT_EQ(NameIn(kColours, value), name);
    EXPECT_EQ(ParseIn(kColours, name), value);
  }
  EXPECT_FALSE(ParseIn(kColours, "Red").has_value()) << "names are exact";
  EXPECT_FALSE(ParseIn(kColours, "").has_value());
  EXPECT_EQ(NameIn(kColours, Colour::kUnnamed), "unknown");
  static_assert(NameIn(kColours, Colour::kGreen) == "green", "usable at compile time");
}

TEST(EnumNamesTest, NamesInListsEveryNameInTableOrder) { EXPECT_EQ(NamesIn(kColours), "red|green|blue"); }

}  // namespace
}  // namespace hopsweep::model
