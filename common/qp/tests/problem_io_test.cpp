#include "common/qp/problem_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include "common/qp/tests/random_problems.hpp"

namespace tvmpc::qp {
namespace {

std::string TempPath(const std::string& name) {
  return std::string(TVMPC_BINARY_DIR) + "/qp_io_" + std::to_string(::getpid()) + "_" + name;
}

TEST(QpProblemIo, RoundTripIsExact) {
  std::mt19937 rng(2);
  testing::RandomProblemOptions o;
  o.n = 7;
  o.m = 5;
  const Problem p = testing::RandomProblem(o, &rng);
  const std::string path = TempPath("roundtrip.json");
  WriteProblemJson(p, path);
  const Problem q = ReadProblemJson(path);
  std::remove(path.c_str());
  EXPECT_EQ(q.H, p.H);
  EXPECT_EQ(q.g, p.g);
  EXPECT_EQ(q.A, p.A);
  EXPECT_EQ(q.lbA, p.lbA);
  EXPECT_EQ(q.ubA, p.ubA);
  EXPECT_EQ(q.lb, p.lb);
  EXPECT_EQ(q.ub, p.ub);
}

TEST(QpProblemIo, RowMajorLayout) {
  const std::string path = TempPath("layout.json");
  {
    std::ofstream out(path);
    out << R"({"n":2,"m":1,"H":[1,2,2,5],"g":[0,1],"A":[3,4],"lbA":[-1e20],"ubA":[1],)"
        << R"("lb":[-1e20,0],"ub":[1e20,2]})";
  }
  const Problem p = ReadProblemJson(path);
  std::remove(path.c_str());
  EXPECT_EQ(p.H(0, 1), 2.0);
  EXPECT_EQ(p.H(1, 1), 5.0);
  EXPECT_EQ(p.A(0, 0), 3.0);
  EXPECT_EQ(p.A(0, 1), 4.0);
  EXPECT_EQ(p.ub(1), 2.0);
}

void ExpectThrowMentioning(const std::string& content, const std::string& needle) {
  const std::string path = TempPath("bad.json");
  {
    std::ofstream out(path);
    out << content;
  }
  try {
    ReadProblemJson(path);
    ADD_FAILURE() << "no exception for: " << content;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
  std::remove(path.c_str());
}

TEST(QpProblemIo, MalformedInputNamesFileAndField) {
  ExpectThrowMentioning("{not json", "malformed JSON");
  ExpectThrowMentioning(R"({"n":1,"m":0,"g":[0],"A":[],"lbA":[],"ubA":[],"lb":[0],"ub":[1]})",
                        "'H'");
  ExpectThrowMentioning(
      R"({"n":1,"m":0,"H":[1,2],"g":[0],"A":[],"lbA":[],"ubA":[],"lb":[0],"ub":[1]})", "'H'");
  ExpectThrowMentioning(
      R"({"n":1,"m":0,"H":[1],"g":["x"],"A":[],"lbA":[],"ubA":[],"lb":[0],"ub":[1]})", "'g'");
  ExpectThrowMentioning(R"({"n":-1,"m":0})", "'n'");
  EXPECT_THROW(ReadProblemJson(TempPath("does_not_exist.json")), std::runtime_error);
}

}  // namespace
}  // namespace tvmpc::qp
