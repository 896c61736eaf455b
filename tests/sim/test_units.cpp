// Units at the input boundary (docs/model.md §9): conversions exact to the last bit where the
// definitions are exact, dimension checks, and the messages users see.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "tres/sim/constants.hpp"
#include "tres/sim/units.hpp"

using namespace tres::sim;

namespace {
double q(const char* text, const FieldUnit& u) {
  std::string err;
  const auto v = parse_quantity(text, u, err);
  EXPECT_TRUE(v.has_value()) << text << ": " << err;
  return v.value_or(0.0);
}
std::string error_of(const char* text, const FieldUnit& u) {
  std::string err;
  EXPECT_FALSE(parse_quantity(text, u, err).has_value()) << text;
  return err;
}
constexpr FieldUnit kLen{dim::length, "ft"}, kSpeed{dim::speed, "ft/s"}, kAngle{dim::angle, "deg"},
    kWeight{dim::force, "lb", true}, kAccel{dim::acceleration, "ft/s^2"}, kRate{dim::angular_rate, "deg/s"},
    kInertia{dim::inertia, "slug ft^2"}, kDamping{dim::damping, "lbf/(ft/s)"};
}  // namespace

TEST(Units, BareNumbersAreInTheTableUnit) {
  EXPECT_DOUBLE_EQ(q("10", kLen), 10.0);
  EXPECT_DOUBLE_EQ(q("77", kAngle), 77.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(q("-90", kRate), -90.0 * kDegToRad);
}

TEST(Units, NamedUnitsConvert) {
  EXPECT_DOUBLE_EQ(q("3.2 in", kLen), 3.2 / 12.0);
  EXPECT_DOUBLE_EQ(q("1 m", kLen), 1.0 / 0.3048);
  EXPECT_NEAR(q("250 kt", kSpeed), 250.0 * 1.6878098571, 1e-8);  // 1 kt = 1.68780985710 ft/s
  EXPECT_DOUBLE_EQ(q("13 deg", kAngle), 13.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(q("1 rad", kAngle), 1.0);
  EXPECT_DOUBLE_EQ(q("2 g0", kAccel), 2.0 * kG0_ft_s2);
  EXPECT_DOUBLE_EQ(q("2 g", kAccel), 2.0 * kG0_ft_s2);  // a lone g on an acceleration is standard gravity
  EXPECT_DOUBLE_EQ(q("8 slug ft^2", kInertia), 8.0);
  EXPECT_DOUBLE_EQ(q("8 slug*ft^2", kInertia), 8.0);
  EXPECT_DOUBLE_EQ(q("45 lbf/(ft/s)", kDamping), 45.0);
  EXPECT_DOUBLE_EQ(q("32.174 ft/s/s", kAccel), 32.174);
}

TEST(Units, WeightsAcceptMassThroughStandardGravity) {
  EXPECT_DOUBLE_EQ(q("200 lb", kWeight), 200.0);
  EXPECT_DOUBLE_EQ(q("1 slug", kWeight), kG0_ft_s2);
  // 90 kg = 6.1669 slug -> 198.41 lbf with g = 32.174 ft/s^2 (tolerance: 1e-9 relative)
  EXPECT_NEAR(q("90 kg", kWeight), 90.0 / 14.59390294 * 32.174, 1e-9 * 200);
}

TEST(Units, ErrorsSayWhatIsWrongAndWhatWasExpected) {
  EXPECT_NE(error_of("10 furlong", kLen).find("unknown unit 'furlong'"), std::string::npos);
  EXPECT_NE(error_of("10 s", kLen).find("unit 's' is a time, expected a length"), std::string::npos);
  EXPECT_NE(error_of("ten", kLen).find("'ten' is not a number"), std::string::npos);
  EXPECT_NE(error_of("nan", kLen).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of("inf ft", kLen).find("not a finite number"), std::string::npos);
}

TEST(Units, NumberInUnitIsTheShortestTextThatReadsBack) {
  const FieldUnit angle{dim::angle, "deg"}, weight{dim::force, "lbf", true}, length{dim::length, "ft"};
  // 77 deg in rad is not 77 times a round number: the division alone gives 77.00000000000001.
  EXPECT_EQ(number_in_unit(77.0 * kDegToRad, angle, "deg"), 77.0);
  EXPECT_EQ(number_in_unit(77.0 * kDegToRad, angle, ""), 77.0);  // bare: the field's unit
  EXPECT_EQ(number_in_unit(77.0 * kDegToRad, angle, "rad"), 77.0 * kDegToRad);
  EXPECT_EQ(number_in_unit(10.0, length, "in"), 120.0);
  // A weight in a mass unit: whatever the digits, they read back as the same lbf.
  const auto kg = number_in_unit(200.0, weight, "kg");
  ASSERT_TRUE(kg.has_value());
  EXPECT_NEAR(*kg, 90.7186, 1e-4);
  EXPECT_EQ(q(fmt::format("{} kg", *kg).c_str(), weight), 200.0);
  EXPECT_FALSE(number_in_unit(10.0, length, "kg").has_value());
  EXPECT_FALSE(number_in_unit(10.0, length, "parsec").has_value());
}
