#include "scenario/duration_histogram.h"

#include <algorithm>
#include <cmath>

namespace hbal {
namespace {

constexpr double kLowest = 1e-3;  // us
constexpr double kHighest = 1e8;  // us
constexpr double kRatio = 1.002;  // of consecutive bin edges: a centre within 0.1 % of a sample

const double kLogRatio = std::log(kRatio);
const int kBins = static_cast<int>(std::ceil(std::log(kHighest / kLowest) / kLogRatio));

}  // namespace

DurationHistogram::DurationHistogram() : bins_(kBins + 2, 0) {}

int DurationHistogram::Bin(double us) const {
  if (!(us >= kLowest)) return 0;  // also NaN
  if (us >= kHighest) return kBins + 1;
  return 1 + std::min(kBins - 1, static_cast<int>(std::log(us / kLowest) / kLogRatio));
}

void DurationHistogram::Add(double us) {
  min_ = count_ == 0 ? us : std::min(min_, us);
  max_ = count_ == 0 ? us : std::max(max_, us);
  ++bins_[Bin(us)];
  ++count_;
}

double DurationHistogram::Quantile(double q) const {
  if (count_ == 0) return 0;
  // the same rank as Percentile: the sample at q (n − 1) rounded, counted from 0
  const long rank = static_cast<long>(q * (count_ - 1) + 0.5);
  if (rank <= 0) return min_;
  if (rank >= count_ - 1) return max_;
  long seen = 0;
  for (size_t bin = 0; bin < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (seen > rank) {
      if (bin == 0) return min_;
      if (bin == bins_.size() - 1) return max_;
      const double centre = kLowest * std::exp((bin - 0.5) * kLogRatio);
      return std::clamp(centre, min_, max_);
    }
  }
  return max_;
}

}  // namespace hbal
