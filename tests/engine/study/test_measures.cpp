// The measures of SCENE.md "Studies" (study/measures.hpp) against a history
// written by hand, whose answers are worked out below from its numbers; and
// read_history's refusals of a broken file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "study/measures.hpp"

namespace impact {
namespace {

namespace fs = std::filesystem;

// Five rows 1 us apart. a rises through 3 between rows 1 and 2, falls
// through -1 between rows 2 and 3, reaches 5 exactly at row 2; b is
// non-zero at rows 0, 1 and 4 (zero between); c at rows 2 and 3 only; z is
// zero throughout; n holds a NaN (what an unstable run may write).
const char* kHistory =
    "time,step,a,b,c,z,n\n"
    "0,0,0,1,0,0,1\n"
    "1e-06,10,2,1,0,0,2\n"
    "2e-06,20,5,0,2,0,nan\n"
    "3e-06,30,-7,0,2,0,4\n"
    "4e-06,40,1,3,0,0,5\n";

class Measures : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() / ("impact_test_measures_" + std::to_string(::getpid()) + ".csv");
    std::ofstream(path_) << kHistory;
    h_ = read_history(path_.string());
  }
  void TearDown() override { fs::remove(path_); }

  double of(Measure m, std::vector<std::string> columns, double value = 0) const {
    MetricDef d;
    d.measure = m;
    d.columns = std::move(columns);
    d.value = value;
    return measure(d, h_);
  }

  fs::path path_;
  History h_;
};

TEST_F(Measures, HistoryReadAsWritten) {
  ASSERT_EQ(h_.columns.size(), 7u);
  ASSERT_EQ(h_.rows.size(), 5u);
  // from_chars reads the text exactly: 1e-06 is the double nearest 1e-6.
  EXPECT_EQ(h_.rows[1][0], 1e-6);
  EXPECT_EQ(h_.column("c"), 4);
  EXPECT_EQ(h_.column("nope"), -1);
  EXPECT_TRUE(std::isnan(h_.rows[2][6]));
}

// end, max, min, max_abs pick one of the values as written: exact.
TEST_F(Measures, EndMaxMinMaxAbs) {
  EXPECT_EQ(of(Measure::end, {"a"}), 1.0);
  EXPECT_EQ(of(Measure::max, {"a"}), 5.0);
  EXPECT_EQ(of(Measure::min, {"a"}), -7.0);
  EXPECT_EQ(of(Measure::max_abs, {"a"}), 7.0);  // |-7| beats the largest value, 5
  EXPECT_EQ(of(Measure::end, {"step"}), 40.0);
}

// A NaN in the column makes max, min and max_abs NaN (a run that blew up has
// no meaningful peak); end reads the last row only.
TEST_F(Measures, NaNPropagatesThroughExtremes) {
  EXPECT_TRUE(std::isnan(of(Measure::max, {"n"})));
  EXPECT_TRUE(std::isnan(of(Measure::min, {"n"})));
  EXPECT_TRUE(std::isnan(of(Measure::max_abs, {"n"})));
  EXPECT_EQ(of(Measure::end, {"n"}), 5.0);
}

// Linear between the bracketing rows: upward through 3 between (1 us, 2) and
// (2 us, 5): 1 + (3 - 2) / 3 us = 1.3333 us; downward through -1 between
// (2 us, 5) and (3 us, -7): 2 + 6 / 12 us = 2.5 us. Tolerance 1e-20 s: the
// formula's three roundings on values of 1e-6 are each below 2.2e-22 s.
TEST_F(Measures, FirstCrossingInterpolates) {
  EXPECT_NEAR(of(Measure::first_crossing, {"a"}, 3.0), 1e-6 + 1e-6 / 3, 1e-20);
  EXPECT_NEAR(of(Measure::first_crossing, {"a"}, -1.0), 2.5e-6, 1e-20);
}

// A level met exactly is the time of that row (5 at row 2, before a falls
// through it again); a level the first row sits on is t = 0; one never
// reached is NaN (no crossing, an empty chart point, not a zero).
TEST_F(Measures, FirstCrossingEdges) {
  EXPECT_EQ(of(Measure::first_crossing, {"a"}, 5.0), 2e-6);
  EXPECT_EQ(of(Measure::first_crossing, {"a"}, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(of(Measure::first_crossing, {"a"}, 100.0)));
}

// From the first non-zero row to the last: b from 0 to 4 us (the zeros
// between do not shorten it: a contact that recurs counts from the first
// touch to the last), c from 2 to 3 us, z never: 0. Differences of two row
// times: exact to one rounding of 4e-6 - 0 (exact) and 3e-6 - 2e-6
// (within 4.3e-22 s).
TEST_F(Measures, DurationNonzero) {
  EXPECT_EQ(of(Measure::duration_nonzero, {"b"}), 4e-6);
  EXPECT_NEAR(of(Measure::duration_nonzero, {"c"}), 1e-6, 1e-21);
  EXPECT_EQ(of(Measure::duration_nonzero, {"z"}), 0.0);
}

// a - b at the last row: 1 - 3 = -2, exact in doubles.
TEST_F(Measures, EndDifference) {
  EXPECT_EQ(of(Measure::end_difference, {"a", "b"}), -2.0);
  EXPECT_EQ(of(Measure::end_difference, {"b", "a"}), 2.0);
}

// The deepest excursion under a level: a goes down to -7, so 7 under 0 and
// 8 under 1; under -10 it never goes: -3 (the closest it came, above). A
// NaN in the column makes it NaN, as for max and min. Exact: one
// subtraction of small integers.
TEST_F(Measures, MaxBelow) {
  EXPECT_EQ(of(Measure::max_below, {"a"}, 0.0), 7.0);
  EXPECT_EQ(of(Measure::max_below, {"a"}, 1.0), 8.0);
  EXPECT_EQ(of(Measure::max_below, {"a"}, -10.0), -3.0);
  EXPECT_TRUE(std::isnan(of(Measure::max_below, {"n"}, 0.0)));
}

TEST_F(Measures, UnknownColumnThrows) {
  EXPECT_THROW(of(Measure::end, {"nope"}), std::runtime_error);
  EXPECT_THROW(of(Measure::end_difference, {"a", "nope"}), std::runtime_error);
}

// A header alone: every measure is NaN (nothing to measure), none throws.
TEST(MeasuresEmpty, NoRowsIsNaN) {
  History h;
  h.columns = {"time", "a"};
  MetricDef d;
  d.columns = {"a"};
  for (Measure m : {Measure::end, Measure::max, Measure::min, Measure::max_abs,
                    Measure::first_crossing, Measure::duration_nonzero, Measure::max_below}) {
    d.measure = m;
    EXPECT_TRUE(std::isnan(measure(d, h))) << static_cast<int>(m);
  }
}

// A broken history names its file and line: a short row (line 3), a value
// that is not a number (line 2, column a), an empty value (line 3).
TEST(ReadHistory, BrokenFilesNameTheLine) {
  const fs::path p = fs::temp_directory_path() / ("impact_test_history_" + std::to_string(::getpid()) + ".csv");
  auto message = [&p](const std::string& text) {
    std::ofstream(p) << text;
    try {
      read_history(p.string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string short_row = message("time,a\n0,1\n2\n");
  EXPECT_NE(short_row.find(p.string() + ":3: 1 values, the header has 2"), std::string::npos) << short_row;
  const std::string empty = message("time,a\n0,1\n1,\n");
  EXPECT_NE(empty.find(p.string() + ":3: a: not a number: ''"), std::string::npos) << empty;
  const std::string text = message("time,a\n0,abc\n");
  EXPECT_NE(text.find(p.string() + ":2: a: not a number: 'abc'"), std::string::npos) << text;
  fs::remove(p);
}

}  // namespace
}  // namespace impact
