#pragma once
// The frame of a plane given by its normal: rotation R_pl whose columns are, in the world frame W,
// tangent1, tangent2 and the unit normal (paper eq. 16). One definition shared by the footstep
// planner (common/gait), the terrain estimate (common/estimation) and the planner service.
#include <Eigen/Dense>

namespace tvmpc::math {

// Columns: tangent1 = world x projected into the plane and normalized (world y projected instead
// when x is normal to the plane to within 1e-6, i.e. for a wall facing ±x), tangent2 = n × tangent1,
// n = normal_world normalized. A proper rotation (orthonormal, det +1) for any nonzero normal; a zero
// normal gives a non-rotation (callers validate normals at setup). Allocation-free, never throws.
Eigen::Matrix3d PlaneRotation(const Eigen::Vector3d& normal_world);

}  // namespace tvmpc::math
