#include "common/qp/problem_io.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace tvmpc::qp {
namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("QP problem file '" + path + "': " + what);
}

int ReadSize(const json& doc, const std::string& key, const std::string& path) {
  if (!doc.contains(key)) Fail(path, "missing field '" + key + "'");
  const json& value = doc.at(key);
  if (!value.is_number_integer() || value.get<long long>() < 0 ||
      value.get<long long>() > 1000000) {
    Fail(path, "field '" + key + "' must be a non-negative integer");
  }
  return value.get<int>();
}

// Reads array `key` of exactly `size` numbers into `out` (row-major order preserved).
void ReadArray(const json& doc, const std::string& key, long long size, const std::string& path,
               double* out) {
  if (!doc.contains(key)) Fail(path, "missing field '" + key + "'");
  const json& array = doc.at(key);
  if (!array.is_array()) Fail(path, "field '" + key + "' must be an array");
  if (static_cast<long long>(array.size()) != size) {
    Fail(path, "field '" + key + "' has " + std::to_string(array.size()) + " entries, expected " +
                   std::to_string(size));
  }
  for (long long k = 0; k < size; ++k) {
    const json& entry = array[static_cast<size_t>(k)];
    if (!entry.is_number()) {
      Fail(path, "field '" + key + "' entry " + std::to_string(k) + " is not a number");
    }
    out[k] = entry.get<double>();
  }
}

void ReadMatrix(const json& doc, const std::string& key, int rows, int cols,
                const std::string& path, Eigen::MatrixXd* out) {
  // Row-major in the file: read into the storage of the transpose, then transpose.
  Eigen::MatrixXd transposed(cols, rows);
  ReadArray(doc, key, static_cast<long long>(rows) * cols, path, transposed.data());
  *out = transposed.transpose();
}

void ReadVector(const json& doc, const std::string& key, int size, const std::string& path,
                Eigen::VectorXd* out) {
  out->resize(size);
  ReadArray(doc, key, size, path, out->data());
}

json BoundArray(const Eigen::VectorXd& v) {
  json array = json::array();
  for (int k = 0; k < v.size(); ++k) array.push_back(std::clamp(v(k), -kInfinity, kInfinity));
  return array;
}

json MatrixArray(const Eigen::MatrixXd& mat) {
  json array = json::array();
  for (int i = 0; i < mat.rows(); ++i) {
    for (int j = 0; j < mat.cols(); ++j) array.push_back(mat(i, j));
  }
  return array;
}

}  // namespace

Problem ReadProblemJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    Fail(path, std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object()) Fail(path, "top level must be an object");
  const int n = ReadSize(doc, "n", path);
  const int m = ReadSize(doc, "m", path);
  Problem problem;
  ReadMatrix(doc, "H", n, n, path, &problem.H);
  ReadVector(doc, "g", n, path, &problem.g);
  ReadMatrix(doc, "A", m, n, path, &problem.A);
  ReadVector(doc, "lbA", m, path, &problem.lbA);
  ReadVector(doc, "ubA", m, path, &problem.ubA);
  ReadVector(doc, "lb", n, path, &problem.lb);
  ReadVector(doc, "ub", n, path, &problem.ub);
  return problem;
}

void WriteProblemJson(const Problem& problem, const std::string& path) {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  const bool a_consistent = problem.A.cols() == n || m == 0;
  if (problem.H.rows() != n || problem.H.cols() != n || !a_consistent ||
      problem.lbA.size() != m || problem.ubA.size() != m || problem.lb.size() != n ||
      problem.ub.size() != n) {
    Fail(path, "inconsistent problem sizes, nothing written");
  }
  json doc;
  doc["n"] = n;
  doc["m"] = m;
  doc["H"] = MatrixArray(problem.H);
  doc["g"] = MatrixArray(problem.g.transpose());
  doc["A"] = MatrixArray(problem.A);
  doc["lbA"] = BoundArray(problem.lbA);
  doc["ubA"] = BoundArray(problem.ubA);
  doc["lb"] = BoundArray(problem.lb);
  doc["ub"] = BoundArray(problem.ub);
  std::ofstream out(path);
  if (!out) Fail(path, "cannot open file for writing");
  out << doc.dump(1) << '\n';
  if (!out) Fail(path, "write failed");
}

}  // namespace tvmpc::qp
