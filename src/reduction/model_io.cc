#include "reduction/model_io.h"

#include <cstdint>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/output_file.h"

namespace hbal {
namespace {

using nlohmann::json;

json VectorJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

json MatrixJson(const Eigen::MatrixXd& a) {
  json rows = json::array();
  for (int i = 0; i < a.rows(); ++i) rows.push_back(VectorJson(a.row(i).transpose()));
  return rows;
}

class Reader {
 public:
  Reader(const json& root, std::string path) : root_(root), path_(std::move(path)) {}

  const json& At(const std::string& key) const {
    if (!root_.contains(key)) throw Error(path_ + ": missing key '" + key + "'");
    return root_.at(key);
  }
  Eigen::VectorXd Vector(const std::string& key, int size) const {
    const json& value = At(key);
    if (!value.is_array() || (size >= 0 && static_cast<int>(value.size()) != size)) {
      throw Error(path_ + ": '" + key + "' must be a list of " + std::to_string(size) +
                  " numbers");
    }
    Eigen::VectorXd v(value.size());
    for (size_t i = 0; i < value.size(); ++i) v[i] = Number(value[i], key);
    return v;
  }
  Eigen::MatrixXd Matrix(const std::string& key, int rows, int cols) const {
    const json& value = At(key);
    if (!value.is_array() || static_cast<int>(value.size()) != rows) {
      throw Error(path_ + ": '" + key + "' must have " + std::to_string(rows) + " rows");
    }
    Eigen::MatrixXd a(rows, cols);
    for (int i = 0; i < rows; ++i) {
      if (!value[i].is_array() || static_cast<int>(value[i].size()) != cols) {
        throw Error(path_ + ": row " + std::to_string(i) + " of '" + key + "' must have " +
                    std::to_string(cols) + " numbers");
      }
      for (int j = 0; j < cols; ++j) a(i, j) = Number(value[i][j], key);
    }
    return a;
  }
  int Int(const std::string& key) const {
    const json& value = At(key);
    // get<int> would wrap 4294967298 to 2
    const bool in_range =
        value.is_number_unsigned()
            ? value.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<int>::max())
            : value.is_number_integer() &&
                  value.get<int64_t>() >= std::numeric_limits<int>::min() &&
                  value.get<int64_t>() <= std::numeric_limits<int>::max();
    if (!in_range) throw Error(path_ + ": '" + key + "' must be an integer in the range of an int");
    return value.get<int>();
  }
  double Double(const std::string& key) const { return Number(At(key), key); }
  bool Bool(const std::string& key) const {
    const json& value = At(key);
    if (!value.is_boolean()) throw Error(path_ + ": '" + key + "' must be true or false");
    return value.get<bool>();
  }
  uint64_t Unsigned(const std::string& key) const {
    const json& value = At(key);
    if (!value.is_number_unsigned()) throw Error(path_ + ": '" + key + "' must be >= 0");
    return value.get<uint64_t>();
  }
  std::string String(const std::string& key) const {
    const json& value = At(key);
    if (!value.is_string()) throw Error(path_ + ": '" + key + "' must be a string");
    return value.get<std::string>();
  }
  std::vector<std::string> Strings(const std::string& key) const {
    const json& value = At(key);
    std::vector<std::string> strings;
    if (!value.is_array()) throw Error(path_ + ": '" + key + "' must be a list of strings");
    for (const json& item : value) {
      if (!item.is_string()) throw Error(path_ + ": '" + key + "' must be a list of strings");
      strings.push_back(item.get<std::string>());
    }
    return strings;
  }
  Reader Child(const std::string& key) const { return Reader(At(key), path_); }

 private:
  double Number(const json& value, const std::string& key) const {
    if (!value.is_number()) throw Error(path_ + ": '" + key + "' holds a non-number");
    return value.get<double>();
  }
  const json& root_;
  std::string path_;
};

}  // namespace

void SaveReducedModel(const ReducedModel& model, const std::string& path) {
  json root;
  root["mjcf"] = model.mjcf;
  root["contacts"] = model.contacts;
  root["qpos0"] = VectorJson(model.qpos0);
  root["tau0"] = VectorJson(model.tau0);
  root["tau0_floor_can_hold"] = model.tau0_floor_can_hold;
  root["nv"] = model.nv;
  root["constraints"] = model.constraints;
  root["independent_constraints"] = model.independent_constraints;
  root["rank"] = model.rank;
  root["singular_values"] = VectorJson(model.singular_values);
  root["k"] = model.k;
  root["selection"] = model.selection;
  root["method"] = model.method;
  root["Sigma"] = VectorJson(model.Sigma);
  root["U"] = MatrixJson(model.U);
  root["G"] = MatrixJson(model.G);
  root["C"] = MatrixJson(model.C);
  root["A"] = MatrixJson(model.A);
  root["B"] = MatrixJson(model.B);
  root["input_map"] = MatrixJson(model.input_map);
  root["G_analytic"] = MatrixJson(model.G_analytic);
  root["C_analytic"] = MatrixJson(model.C_analytic);
  root["G_sampled"] = MatrixJson(model.G_sampled);
  root["C_sampled"] = MatrixJson(model.C_sampled);
  root["G_relative_difference"] = model.G_relative_difference;
  root["epsilon"] = model.epsilon;
  root["sampling"] = {{"N", model.sampling.samples},
                      {"magnitude", model.sampling.magnitude},
                      {"seed", model.sampling.seed},
                      {"G_fit_residual", model.G_fit_residual},
                      {"C_fit_rms", model.C_fit_rms}};
  root["com_directions"] = MatrixJson(model.com_directions.transpose());
  root["dof_names"] = model.dof_names;

  WriteFileAtomically(path, root.dump(1) + "\n");
}

ReducedModel LoadReducedModel(const std::string& path) {
  const std::string text = ReadInputFile(path);  // a regular file: never a wait on a FIFO
  json root;
  std::string last_key;  // the key being read when the parse fails
  auto track = [&last_key](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::key && parsed.is_string()) {
      last_key = parsed.get<std::string>();
    }
    return true;
  };
  try {
    root = json::parse(text, track);
  } catch (const json::out_of_range& e) {
    // a number past the range of a double: 1e999
    throw Error(path + ": '" + last_key + "' holds a number out of range (" + e.what() + ")");
  } catch (const json::exception& e) {
    throw Error(path + ": not valid json: " + e.what());
  }
  if (!root.is_object()) throw Error(path + ": not a json object");
  Reader r(root, path);
  ReducedModel model;
  model.mjcf = r.String("mjcf");
  model.contacts = r.Strings("contacts");
  model.qpos0 = r.Vector("qpos0", -1);
  model.tau0 = r.Vector("tau0", -1);
  model.nv = r.Int("nv");
  model.rank = r.Int("rank");
  // (files written before the counts were kept have neither)
  if (root.contains("constraints")) model.constraints = r.Int("constraints");
  if (root.contains("independent_constraints")) {
    model.independent_constraints = r.Int("independent_constraints");
  }
  model.k = r.Int("k");
  const int n = model.nv, k = model.k, nu = static_cast<int>(model.tau0.size());
  if (n <= 0 || k <= 0 || k > n) throw Error(path + ": 'k' and 'nv' must satisfy 0 < k <= nv");
  model.singular_values = r.Vector("singular_values", n);
  model.Sigma = r.Vector("Sigma", k);
  model.U = r.Matrix("U", n, k);
  model.G = r.Matrix("G", k, k);
  model.C = r.Matrix("C", k, k);
  model.A = r.Matrix("A", 2 * k, 2 * k);
  model.B = r.Matrix("B", 2 * k, k);
  model.input_map = r.Matrix("input_map", k, nu);
  model.method = r.String("method");
  model.selection = r.String("selection");
  model.G_analytic = r.Matrix("G_analytic", k, k);
  model.C_analytic = r.Matrix("C_analytic", k, k);
  model.G_sampled = r.Matrix("G_sampled", k, k);
  model.C_sampled = r.Matrix("C_sampled", k, k);
  model.G_relative_difference = r.Double("G_relative_difference");
  model.epsilon = r.Double("epsilon");
  model.tau0_floor_can_hold = r.Bool("tau0_floor_can_hold");
  Reader sampling = r.Child("sampling");
  model.sampling.samples = sampling.Int("N");
  model.sampling.magnitude = sampling.Double("magnitude");
  model.sampling.seed = sampling.Unsigned("seed");
  model.G_fit_residual = sampling.Double("G_fit_residual");
  model.C_fit_rms = sampling.Double("C_fit_rms");
  model.com_directions = r.Matrix("com_directions", k, 3).transpose();
  model.dof_names = r.Strings("dof_names");
  if (static_cast<int>(model.dof_names.size()) != n) {
    throw Error(path + ": 'dof_names' must have nv = " + std::to_string(n) + " names");
  }
  return model;
}

}  // namespace hbal
