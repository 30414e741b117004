#include "scenario/expectation.h"

#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

namespace hbal {

std::vector<ExpectationFactory> BuiltInExpectations();  // expectations/registry.cc

namespace {

std::vector<ExpectationFactory>& Registry() {
  static std::vector<ExpectationFactory> registry = BuiltInExpectations();
  return registry;
}

}  // namespace

const std::vector<ExpectationFactory>& ExpectationRegistry() { return Registry(); }

void RegisterExpectation(ExpectationFactory make) { Registry().push_back(make); }

Expectations::Expectations() {
  for (ExpectationFactory make : ExpectationRegistry()) all_.push_back(make());
}

void LimitExpectation::Read(MapReader& expect) { limit_ = ReadOptionalLimit(expect, key_); }

void LimitExpectation::Judge(const Scenario&, const RunResult& result,
                             std::vector<ExpectationResult>* out) const {
  if (limit_) out->push_back(AtMost(key_, Value(result), *limit_));
}

std::optional<bool> ReadOptionalBool(MapReader& expect, const std::string& key) {
  if (!expect.Has(key)) return std::nullopt;
  bool value = true;
  expect.ReadBool(key, &value);
  return value;
}

std::optional<double> ReadOptionalLimit(MapReader& expect, const std::string& key) {
  if (!expect.Has(key)) return std::nullopt;
  double value = 0;
  expect.ReadNonNegative(key, &value);
  return value;
}

bool ReadPositivePair(MapReader& expect, const std::string& key, const std::string& first,
                      double* a, const std::string& second, double* b) {
  if (!expect.Has(key)) return false;
  MapReader values(expect.Get(key), expect.file(), "'" + key + "'");
  values.Required(first);
  values.ReadPositive(first, a);
  values.Required(second);
  values.ReadPositive(second, b);
  values.RejectUnknownKeys();
  return true;
}

ExpectationResult AtMost(const std::string& name, double value, double limit) {
  return {name, value, limit, value <= limit};
}

ExpectationResult AsExpected(const std::string& name, bool value, bool expected) {
  return {name, value ? 1.0 : 0.0, expected ? 1.0 : 0.0, value == expected};
}

double RoundedSeconds(double t) { return std::round(t * 1e9) / 1e9; }

nlohmann::json TimeOrNull(double t) {
  return t >= 0 ? nlohmann::json(RoundedSeconds(t)) : nlohmann::json(nullptr);
}

}  // namespace hbal
