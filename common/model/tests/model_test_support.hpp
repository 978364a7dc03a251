#pragma once
// Shared helpers for the model tests: the project URDF, seeded random states, finite differences.

#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/model/coordinates.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::model::test {

inline std::string UrdfPath() {
  return std::string(TVMPC_SOURCE_DIR) + "/configs/robot/mini_cheetah.urdf";
}

// Random state: base anywhere within 1 m, any orientation, joints within +-pi (the algorithms
// do not care about limits), velocities of a few units.
struct RandomState {
  explicit RandomState(unsigned seed) : rng(seed) {}
  std::mt19937 rng;
  std::uniform_real_distribution<double> uniform{-1.0, 1.0};

  ConfigVector Config() {
    ConfigVector q;
    for (int i = 0; i < 3; ++i) q(i) = uniform(rng);
    Eigen::Vector4d quat(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
    quat.normalize();
    q.segment<4>(kQBaseQuaternion) = quat;
    for (int j = 0; j < kNumJoints; ++j) q(kQJoints + j) = M_PI * uniform(rng);
    return q;
  }
  VelocityVector Velocity(double scale = 3.0) {
    VelocityVector v;
    for (int i = 0; i < kNv; ++i) v(i) = scale * uniform(rng);
    return v;
  }
};

// q (+) e_k * step, with the coordinates' own integration.
inline ConfigVector Perturb(const ConfigVector& q, int k, double step) {
  VelocityVector dv = VelocityVector::Zero();
  dv(k) = step;
  ConfigVector out;
  IntegrateConfiguration(q, dv, 1.0, out);
  return out;
}

// Max-abs relative difference, scaled by the larger of max|b| and 1.
template <typename A, typename B>
double RelativeError(const A& a, const B& b) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace tvmpc::model::test
