// wall times of a run's steps in bounded memory: a log-spaced histogram whose quantiles are
// within 0.1 % of the exact ones, however long the run.
#ifndef HBAL_SCENARIO_DURATION_HISTOGRAM_H_
#define HBAL_SCENARIO_DURATION_HISTOGRAM_H_

#include <cstdint>
#include <vector>

namespace hbal {

class DurationHistogram {
 public:
  // bins of ratio 1.002 from 1e-3 to 1e8 us: 12.7k counters, whatever the number of samples
  DurationHistogram();

  void Add(double us);
  long count() const { return count_; }
  // the q-quantile by nearest rank (as Percentile of report.h), the bin's geometric centre;
  // exact below and above the range (the smallest and largest sample); 0 for no samples
  double Quantile(double q) const;
  double Median() const { return Quantile(0.5); }

 private:
  int Bin(double us) const;

  std::vector<std::int64_t> bins_;
  long count_ = 0;
  double min_ = 0, max_ = 0;
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_DURATION_HISTOGRAM_H_
