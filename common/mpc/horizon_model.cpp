#include "common/mpc/horizon_model.hpp"

#include <cmath>

namespace tvmpc::mpc {
namespace {

int StanceCount(const HorizonSchedule& s, int k) {
  int count = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) count += s.in_contact[k][leg] ? 1 : 0;
  return count;
}

}  // namespace

void HorizonSize(const HorizonSchedule& schedule, int* num_variables, int* num_rows) {
  int stance = 0;
  for (int k = 0; k < schedule.horizon; ++k) stance += StanceCount(schedule, k);
  *num_variables = 3 * stance;
  *num_rows = kRowsPerFoot * stance;
}

bool DiscretizeHorizon(const SrbmParams& params, const HorizonSchedule& schedule,
                       const State* x_lin, HorizonModel* model) {
  const int N = schedule.horizon;
  if (N < 1 || N > kMaxHorizon || !(schedule.dt_s > 0)) return false;
  model->horizon = N;
  ContinuousModel continuous;
  model->var_offset[0] = 0;
  model->row_offset[0] = 0;
  for (int k = 0; k < N; ++k) {
    if (!x_lin[k].allFinite()) return false;
    LinearizeSrbm(params, x_lin[k], schedule.foot_position_world[k], schedule.in_contact[k],
                  &continuous);
    DiscretizeSrbmZoh(continuous, schedule.dt_s, &model->discrete[k]);
    const int stance = StanceCount(schedule, k);
    model->var_offset[k + 1] = model->var_offset[k] + 3 * stance;
    model->row_offset[k + 1] = model->row_offset[k] + kRowsPerFoot * stance;
    BdReduced& bd = model->bd[k];
    bd.resize(kStateSize, 3 * stance);
    int col = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!schedule.in_contact[k][leg]) continue;
      bd.middleCols<3>(col) = model->discrete[k].Bd.middleCols<3>(3 * leg);
      col += 3;
    }
  }
  return true;
}

bool FootConstraintRows(const Eigen::Matrix3d& plane_rotation, double mu, double fz_max_n,
                        Eigen::Matrix<double, kRowsPerFoot, 3>* rows) {
  if (!(mu > 0) || !(fz_max_n > 0)) return false;
  std::array<Eigen::RowVector3d, math::kFrictionFaces> faces;
  math::FrictionFaceRows(plane_rotation, mu, &faces);
  for (int i = 0; i < math::kFrictionFaces; ++i) rows->row(i) = faces[static_cast<size_t>(i)];
  rows->row(math::kFrictionFaces) = plane_rotation.col(2).transpose();
  return true;
}

void RolloutHorizon(const HorizonSchedule& schedule, const HorizonModel& model, const State& x0,
                    const Eigen::Ref<const Eigen::VectorXd>& u, Input* forces, State* states) {
  states[0] = x0;
  for (int k = 0; k < schedule.horizon; ++k) {
    Input& f = forces[k];
    f.setZero();
    int var = model.var_offset[k];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!schedule.in_contact[k][leg]) continue;
      f.segment<3>(3 * leg) = u.segment<3>(var);
      var += 3;
    }
    states[k + 1].noalias() = model.discrete[k].Ad * states[k];
    states[k + 1].noalias() += model.discrete[k].Bd * f;
    states[k + 1] += model.discrete[k].cd;
  }
}

void ShiftedForceGuess(const HorizonSchedule& schedule, const Input* previous_forces,
                       Eigen::Ref<Eigen::VectorXd> guess) {
  const int N = schedule.horizon;
  int var = 0;
  for (int k = 0; k < N; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!schedule.in_contact[k][leg]) continue;
      const Eigen::Vector3d f = k + 1 < N
                                    ? Eigen::Vector3d(previous_forces[k + 1].segment<3>(3 * leg))
                                    : Eigen::Vector3d::Zero();
      guess.segment<3>(var) = f.squaredNorm() > 0 ? f : Eigen::Vector3d::Constant(NAN);
      var += 3;
    }
  }
}

}  // namespace tvmpc::mpc
