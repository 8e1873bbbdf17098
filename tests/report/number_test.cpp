// The writers' number formatter (include/quadtwist/report/number.hpp): round-trip CSV cells,
// one non-finite text per kind of file.
#include "quadtwist/report/number.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace quadtwist::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(Number, CsvCellsReadBackExactlyAndNonFiniteIsEmpty) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(-2.0), "-2");
  EXPECT_EQ(csv_number(kNan), "");
  EXPECT_EQ(csv_number(kInf), "");
  EXPECT_EQ(csv_number(-kInf), "");
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const double x = std::pow(10.0, u(g)) * (i % 2 ? 1 : -1);
    EXPECT_EQ(std::stod(csv_number(x)), x) << csv_number(x);
  }
}

TEST(Number, DataFilesSayNaN) {
  EXPECT_EQ(data_number(1.5), "1.5");
  EXPECT_EQ(data_number(kNan), "NaN");
  EXPECT_EQ(data_number(kInf), "NaN");
}

TEST(Number, TablesUseTheWritersMark) {
  EXPECT_EQ(table_number(1234.5678, kNoValue), "1235");
  EXPECT_EQ(table_number(0.000123456, kNoValue), "0.0001235");
  EXPECT_EQ(table_number(2.5, kNoValue, "{:.3f}"), "2.500");
  EXPECT_EQ(table_number(kNan, kNoValue), "—");
  EXPECT_EQ(table_number(kInf, kInfinite), "∞");
  EXPECT_EQ(table_number(kNan, kInfinite), "∞");  // the tuning tables' mark (docs/decisions.md)
}

}  // namespace
}  // namespace quadtwist::report
