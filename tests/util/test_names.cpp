#include "util/names.h"

#include <gtest/gtest.h>

#include <string>

using namespace vlf;

namespace {
enum class Flavour { Plain, Salted, Sweet, Unlisted };
constexpr Named<Flavour> flavourNames[] = {
    {Flavour::Plain, "plain"}, {Flavour::Salted, "salted"}, {Flavour::Sweet, "sweet"}};
} // namespace

TEST(Names, NameEachValueAndParseEachName) {
  for (Flavour f : {Flavour::Plain, Flavour::Salted, Flavour::Sweet})
    EXPECT_EQ(valueNamed(flavourNames, nameIn(flavourNames, f), "flavour", "flavour"), f);
  EXPECT_STREQ(nameIn(flavourNames, Flavour::Salted), "salted");
  EXPECT_STREQ(nameIn(flavourNames, Flavour::Unlisted), "unknown");
}

TEST(Names, AnUnknownNameIsAnErrorOnTheParameterListingEveryName) {
  try {
    valueNamed(flavourNames, "bitter", "flavour", "taste");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "flavour");
    EXPECT_STREQ(e.what(), "flavour bitter: unknown taste (expected plain, salted or sweet)");
  }
}
