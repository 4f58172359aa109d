// URDF numbers read exactly (decimals as rationals, as the YAML specs read them), and the
// snapping of angles to multiples of pi/12 and of axis components to 0, +-1, +-1/2, +-sqrt(2)/2,
// +-sqrt(3)/2 within a tolerance; every snap is logged, and so is every value that a wider
// --snap (up to 1e-3) would have snapped.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <vector>

#include "model/arm_model.hpp"
#include "urdf/urdf_xml.hpp"

namespace kinegen::urdf {

struct SnapLog {
  double tolerance = 1e-9;
  std::vector<SnappedValue> snapped, near_misses;
};

// The numbers of an attribute ("0 0 1"): exactly `count`, or the default when absent.
std::vector<GiNaC::numeric> read_numbers(const std::string& file, const XmlAttr& a,
                                         const std::string& what, size_t count,
                                         const std::vector<GiNaC::numeric>& fallback);

// An angle in radians as the model's AngleValue: an exact multiple of pi/12 where snapped (or
// exactly 0), exact rational radians otherwise.
AngleValue snapped_angle(const GiNaC::numeric& v, const std::string& written,
                         const std::string& element, SourcePos pos, SnapLog& log);

// An axis component, exact: a special value where snapped (in sqrt(2), sqrt(3)), else as written.
GiNaC::ex snapped_component(const GiNaC::numeric& v, const std::string& written,
                            const std::string& element, SourcePos pos, SnapLog& log);

// The tokens of an attribute, as written (for the snap log).
std::vector<std::string> tokens_of(const std::string& s);

// An exact number or expression as GiNaC prints it (3/5, 1/2*sqrt(2)).
std::string exact_text(const GiNaC::ex& e);

// "1e-5": the --snap value that would snap a value `difference` away.
std::string snap_option_for(double difference);

}  // namespace kinegen::urdf
