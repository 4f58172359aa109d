// Which closed-form inverse kinematics an arm has, decided exactly from its model (never from its
// name), and the zero-configuration screw geometry the solver is written in: each joint's axis
// direction and a point on it, and the tool pose, all at q = 0 in the base frame, as ring
// polynomials (parameters stay symbols, so the emitted code reads them from Params).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "symbolic/kinematics.hpp"

namespace kinegen {

struct IkGeometry {
  std::vector<std::array<ex, 3>> axis, point;  // per joint, q = 0, base frame
  Transform home;                              // tool pose at q = 0
  // Per joint, the frame before its op at q = 0 with its columns turned so that z is the axis
  // (origin on the axis): the joint turns by q about that frame's z (the general 6R equations).
  std::vector<Transform> frame;
};

struct FreeJointArm;  // ik/free_joint.hpp

struct IkMethod {
  enum class Family { None, SphericalWrist, ParallelAxes, Planar, General6R } family = Family::None;
  std::string method;  // one line, for the reports
  std::string reason;  // Family::None: why there is no closed form here
  int max_solutions = 0;
  // Spherical wrist: the rank (1 or 2) of the map (cos, sin of joint 2) -> the two invariants of
  // joint 1 (height along and distance from its axis); rank 1 with `first_row_zero` when joint
  // 1's axis is parallel to joint 2's (the height alone then fixes joint 3).
  int position_rank = 0;
  bool first_row_zero = false;
  // Spherical wrist with joint 3 prismatic and the axes of joints 1 and 2 meeting (the Stanford
  // arm): the distance from their meeting point fixes joint 3 (a quadratic), the height joint 2.
  bool prismatic_third = false;
  // Spherical wrist at joints 4-6 and prismatic position joints: 2 for joints 2 and 3 prismatic
  // (a cylindrical arm: joint 1 from the plane the two slides span, a subproblem 4), 3 for
  // joints 1-3 prismatic (a gantry: a 3 x 3 linear system); 0 otherwise.
  int prismatic_position = 0;
  // Five revolute joints on five task rows, solved as a six-joint arm with a virtual joint 6
  // appended (solutions with it at 0): 1 through the meeting point of axes 4 and 5 (a spherical
  // wrist; position_rank, first_row_zero as above), 2 meeting axis 5 with joints 2-4 parallel.
  int virtual_joint = 0;
  // Five joints on vx vy vz and two angular rows: the base axis k of the row left out, where the
  // arm is solved on its controlled rows (position and row k of the rotation; kind 1 with the
  // tool point where axes 4 and 5 meet, kind 2 with axis 1 along base axis k); -1 where inverse()
  // solves the whole pose instead.
  int controlled_axis = -1;
  // The family was found on the chain read backwards (joints 6 to 1, target T^-1): a spherical
  // wrist at joints 1-3, or joints 3-5 parallel with axes 1 and 2 meeting. position_rank and
  // first_row_zero then describe the reversed chain.
  bool reversed = false;
  // Three parallel axes: the first of them (1: joints 2-4 with axes 5 and 6 meeting, the UR
  // family; 0: joints 1-3 with axes 5 and 6 meeting), on the reversed chain where `reversed`.
  int parallel_first = -1;
  // Planar: the three revolute axes parallel to base axis `plane_axis`, at most one prismatic
  // joint (`prismatic_joint`, -1 for none) along it; the task rows are the two in-plane
  // velocities and the rotation about that axis (and the velocity along it with the prismatic
  // joint). The angle is read from T's column `angle_column` (a tool axis normal to plane_axis).
  int plane_axis = -1, prismatic_joint = -1, angle_column = -1;
  // The prismatic joint slides at an angle to plane_axis (not along it): its travel from the
  // height, its slide then moving the later axes in the plane.
  bool prismatic_inclined = false;
  IkGeometry geometry;
  // Seven joints (ik/free_joint.hpp): the free joint (0-based, -1 for none) whose value inverse()
  // takes, why it was chosen, and the six-joint arm of the others that the fields above describe
  // (its ring owns the symbols of `geometry`).
  int free_joint = -1;
  std::string free_choice;
  std::shared_ptr<const FreeJointArm> sub;
};

const char* to_string(IkMethod::Family f);

// For six revolute joints on all six task rows: a spherical wrist at the end (joints 4-6 meet in
// one point), joints 2-4 parallel (the UR family) or joints 1-3 parallel, with axes 5 and 6
// meeting, and the same families on the chain read backwards. For fewer joints
// on as many task rows: a planar arm (Family::Planar above). Seven joints on six task rows: one
// joint free and the other six as above (derive_free_joint_ik). Six revolute joints with none of
// these: Family::General6R (generator/ik/general_6r). Family::None with the reason otherwise.
IkMethod derive_ik(const Ring& ring, const Chain& chain, const ArmModel& model);

}  // namespace kinegen
