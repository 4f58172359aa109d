add_library(kinegen_core STATIC
  spec/spec_parser.cpp
  spec/dh_model.cpp
  model/arm_model.cpp
  symbolic/numeric_chain.cpp
  spec/yaml_guard.cpp
  spec/value_grammar.cpp
  spec/names.cpp
  api/generated_api.cpp
  spec/text_util.cpp
  spec/spec_reader.cpp
  spec/dh_front_end.cpp
  spec/frame_entries.cpp
  urdf/urdf_xml.cpp
  urdf/urdf_values.cpp
  urdf/urdf_tree.cpp
  urdf/urdf_motion.cpp
  urdf/urdf_model.cpp
  urdf/dh_numbers.cpp
  urdf/dh_extraction.cpp
  urdf/dh_spec_writer.cpp
  symbolic/ring.cpp
  symbolic/ring_divisor.cpp
  symbolic/chain.cpp
  symbolic/kinematics.cpp
  symbolic/determinant.cpp
  symbolic/factorization.cpp
  symbolic/flint_form.cpp
  symbolic/flint_poly.cpp
  symbolic/half_angle.cpp
  symbolic/irreducible.cpp
  symbolic/canonical.cpp
  symbolic/angle_sums.cpp
  symbolic/numeric_eval.cpp
  symbolic/numeric_jacobian.cpp
  symbolic/exact_rank.cpp
  symbolic/velocity.cpp
  symbolic/derivative.cpp
  symbolic/second_order.cpp
  symbolic/trig_equation.cpp
  symbolic/budget.cpp
  symbolic/budget_advice.cpp
  analysis/progress.cpp
  analysis/singular_conditions.cpp
  analysis/analysis.cpp
  analysis/rank_analysis.cpp
  analysis/shared_minor_factors.cpp
  analysis/rank_branches.cpp
  analysis/block_decoupling.cpp
  ik/ik_method.cpp
  ik/ik_geometry.cpp
  ik/planar_family.cpp
  ik/free_joint.cpp
  ik/general_6r.cpp
  report/report.cpp
  report/solution_text.cpp
  report/text_layout.cpp
  report/text_report.cpp
  report/latex_report.cpp
  report/json_report.cpp
  codegen/code_builder.cpp
  codegen/emit_robot.cpp
  codegen/lowering.cpp
  codegen/render_function.cpp
  codegen/functions/function_table.cpp
  codegen/functions/forward.cpp
  codegen/functions/frames.cpp
  codegen/functions/jacobian.cpp
  codegen/functions/jacobian_dot.cpp
  codegen/functions/forward_and_jacobian.cpp
  codegen/functions/twist.cpp
  codegen/functions/singular_factor_names.cpp
  codegen/functions/singular_factors.cpp
  codegen/functions/det_jacobian.cpp
  codegen/functions/singular_gradients.cpp
  codegen/functions/factor_form.cpp
  codegen/functions/inverse.cpp
  codegen/functions/general_6r_equations.cpp
  codegen/functions/inverse_free.cpp
  cli/analysis_run.cpp
  cli/atomic_file.cpp
  cli/watchdog.cpp
  cli/plot_output.cpp
  cli/command_line.cpp
  cli/commands.cpp
  cli/plot_command.cpp
  cli/convert_command.cpp
  plot/analysis_plots.cpp
  plot/png.cpp
  plot/colormap.cpp
  plot/contour.cpp
  plot/view.cpp
  plot/measures.cpp
  plot/curves.cpp
  plot/ticks.cpp
  plot/colour_scale.cpp
  plot/svg.cpp
  plot/plot.cpp)
target_include_directories(kinegen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GiNaC's and Eigen's headers, parsed once for the library's ~80 files instead of in each, under
# clang (CI's sanitizer stage). Not under GCC 12: with these headers first it reports
# -Wstringop-overflow false positives in std::char_traits (GCC bug 105651), and the library's
# warnings stay whole.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_precompile_headers(kinegen_core PRIVATE <ginac/ginac.h> <Eigen/Dense> <algorithm> <map>
                            <set> <string> <vector>)
endif()
target_link_libraries(kinegen_core PUBLIC PkgConfig::GINAC yaml-cpp Eigen3::Eigen)
# FLINT (fmpz_mpoly factor and gcd): Debian 12's libflint-dev ships no pkg-config file.
find_path(FLINT_INCLUDE_DIR flint/fmpz_mpoly_factor.h REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
target_include_directories(kinegen_core SYSTEM PUBLIC ${FLINT_INCLUDE_DIR})
target_link_libraries(kinegen_core PUBLIC ${FLINT_LIBRARY} ${GMP_LIBRARY})
target_compile_options(kinegen_core PRIVATE ${KINEGEN_WARNINGS})
target_link_libraries(kinegen_core PRIVATE CLI11::CLI11 ZLIB::ZLIB fmt::fmt tinyxml2::tinyxml2)
find_package(Threads REQUIRED)
target_link_libraries(kinegen_core PUBLIC Threads::Threads)
# The general 6R equations are emitted by the runtime's own algebra (one text for both).
target_link_libraries(kinegen_core PRIVATE kinegen_runtime)
# An INTERFACE source, compiled into each program that links kinegen_core: the programs run
# without address-space randomisation, so that GiNaC's term order is the same on every run.
target_sources(kinegen_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/util/stable_layout.cpp>)
if(KINEGEN_SANITIZE)
  # An INTERFACE source: compiled into each program that links kinegen_core (a definition inside
  # the static library would never be pulled in, nothing refers to it).
  target_sources(kinegen_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/util/sanitizer_defaults.cpp>)
endif()

add_executable(kinegen cli/main.cpp)
add_executable(kinegen::kinegen ALIAS kinegen)
target_link_libraries(kinegen PRIVATE kinegen_core)
target_compile_options(kinegen PRIVATE ${KINEGEN_WARNINGS})
install(TARGETS kinegen EXPORT kinegenTargets RUNTIME DESTINATION bin)
