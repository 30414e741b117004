// an expectation: one key of a scenario's `expect:` with all it needs in one unit: its parser,
// its measurement of the run (a recorder, recorder.h), its verdict and its fields of
// summary.json. each is a file src/scenario/expectations/NAME.cc, registered by one line of
// the list in expectations/registry.cc, which orders the verdicts (docs/code_map.md, "An
// expectation"; the keys in docs/reference.md).
#ifndef HBAL_SCENARIO_EXPECTATION_H_
#define HBAL_SCENARIO_EXPECTATION_H_

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/map_reader.h"
#include "scenario/recorder.h"
#include "scenario/report.h"  // ExpectationResult
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace hbal {

// an expectation is a measurement (recorder.h: its recorder, its summary.json fields, written
// whether it is asked for or not) with a key of expect: and a verdict
class Expectation : public Measurement {
 public:
  // reads its keys of the expect: map; a key it does not ask for is the map's error. a
  // scenario without expect: never reads: the defaults are the members'
  virtual void Read(MapReader& expect) = 0;
  // throws Error (FILE:LINE) when what it read does not fit the scenario read around it (a
  // window longer than the run); the loader calls it once the scenario is read
  virtual void Check(const Scenario& /*scenario*/) const {}
  // its verdicts, none when the scenario does not ask
  virtual void Judge(const Scenario& scenario, const RunResult& result,
                     std::vector<ExpectationResult>* out) const = 0;
};

// `KEY: limit` (not negative) on one value of the run, judged value ≤ limit when given: most
// expectations are one of these
class LimitExpectation : public Expectation {
 public:
  explicit LimitExpectation(std::string key) : key_(std::move(key)) {}
  void Read(MapReader& expect) override;
  void Judge(const Scenario& scenario, const RunResult& result,
             std::vector<ExpectationResult>* out) const override;

 protected:
  // the value judged
  virtual double Value(const RunResult& result) const = 0;

 private:
  std::string key_;
  std::optional<double> limit_;
};

using ExpectationFactory = std::unique_ptr<Expectation> (*)();

// the registered expectations in the order they are read and judged: the list of
// expectations/registry.cc, then any RegisterExpectation added
const std::vector<ExpectationFactory>& ExpectationRegistry();
// one more after those (a test's own expectation); Expectations made later hold it
void RegisterExpectation(ExpectationFactory make);

// the parts most expectations share
// `key: value`, true or false, when given
std::optional<bool> ReadOptionalBool(MapReader& expect, const std::string& key);
// `key: limit`, not negative, when given
std::optional<double> ReadOptionalLimit(MapReader& expect, const std::string& key);
// `key: {first: a, second: b}`, exactly those two, both positive, when given
bool ReadPositivePair(MapReader& expect, const std::string& key, const std::string& first,
                      double* a, const std::string& second, double* b);
// value ≤ limit
ExpectationResult AtMost(const std::string& name, double value, double limit);
// true or false against the expected one, as 1 and 0
ExpectationResult AsExpected(const std::string& name, bool value, bool expected);
// a simulated time in summary.json, without the round-off of summing 1 ms steps
double RoundedSeconds(double t);
// RoundedSeconds(t), or null for t < 0 (never)
nlohmann::json TimeOrNull(double t);
// rad: a contact sole tilted more than this is off the floor (expect: tilt_threshold)
constexpr double kDefaultTiltThreshold = 0.02;

// the expectations of `yaml`, an expect: map's text, read as a scenario's are ("expect" names
// the place in errors); for tests
Expectations ParseExpectations(const std::string& yaml);

}  // namespace hbal

#endif  // HBAL_SCENARIO_EXPECTATION_H_
