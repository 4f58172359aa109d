// Robot traits over the committed generated headers, for the IK, monitor and resolved-rate tests.
#pragma once

#include <iterator>
#include <kinegen/robots/iiwa7.hpp>
#include <kinegen/robots/iiwa7_spec.hpp>
#include <kinegen/robots/planar3r.hpp>
#include <kinegen/robots/planar3r_spec.hpp>
#include <kinegen/robots/puma560.hpp>
#include <kinegen/robots/puma560_spec.hpp>
#include <kinegen/robots/rx90.hpp>
#include <kinegen/robots/rx90_spec.hpp>
#include <kinegen/robots/scara.hpp>
#include <kinegen/robots/scara_spec.hpp>
#include <kinegen/robots/seed_rrrrrp.hpp>
#include <kinegen/robots/seed_rrrrrp_spec.hpp>
#include <kinegen/robots/seed_rrrrrr.hpp>
#include <kinegen/robots/seed_rrrrrr_spec.hpp>
#include <kinegen/robots/stanford.hpp>
#include <kinegen/robots/stanford_spec.hpp>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/robot.hpp>
#include <string_view>
#include <vector>

namespace kinegen::test::ik {

// The runtime adapters the generator emits (spec::Robot in each <name>_spec.hpp).
using Iiwa7 = kinegen::robots::iiwa7::spec::Robot;
using Planar3r = kinegen::robots::planar3r::spec::Robot;
using Puma560 = kinegen::robots::puma560::spec::Robot;
using Rx90 = kinegen::robots::rx90::spec::Robot;
using Scara = kinegen::robots::scara::spec::Robot;
using SeedRrrrrp = kinegen::robots::seed_rrrrrp::spec::Robot;
using SeedRrrrrr = kinegen::robots::seed_rrrrrr::spec::Robot;
using Stanford = kinegen::robots::stanford::spec::Robot;
using Ur5 = kinegen::robots::ur5::spec::Robot;

}  // namespace kinegen::test::ik
