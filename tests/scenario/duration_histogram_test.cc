#include "scenario/duration_histogram.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "scenario/report.h"

namespace hbal {
namespace {

// the histogram's quantiles against the exact nearest-rank ones of report.h's Percentile, on
// lognormal wall times like a controller's (median 30 us, a long tail): within the bin width
// 0.2 %, the stated resolution
TEST(DurationHistogramTest, QuantilesWithinTheBinWidthOfTheExactOnes) {
  std::mt19937 random(7);
  std::lognormal_distribution<double> us(std::log(30.0), 0.4);
  DurationHistogram histogram;
  std::vector<double> samples;
  for (int i = 0; i < 20001; ++i) {
    samples.push_back(us(random));
    histogram.Add(samples.back());
  }
  EXPECT_EQ(histogram.count(), 20001);
  for (double q : {0.01, 0.25, 0.5, 0.9, 0.99}) {
    const double exact = Percentile(samples, q);
    EXPECT_NEAR(histogram.Quantile(q), exact, 2e-3 * exact) << "q = " << q;
  }
  EXPECT_DOUBLE_EQ(histogram.Quantile(0), Percentile(samples, 0));
  EXPECT_DOUBLE_EQ(histogram.Quantile(1), Percentile(samples, 1));
}

// outside the range the smallest and largest samples stand for themselves; none is 0
TEST(DurationHistogramTest, EmptyAndOutOfRange) {
  DurationHistogram histogram;
  EXPECT_EQ(histogram.Median(), 0);
  histogram.Add(1e-6);
  histogram.Add(5.0);
  histogram.Add(1e9);
  EXPECT_DOUBLE_EQ(histogram.Quantile(0), 1e-6);
  EXPECT_NEAR(histogram.Median(), 5.0, 0.01);
  EXPECT_DOUBLE_EQ(histogram.Quantile(1), 1e9);
}

}  // namespace
}  // namespace hbal
