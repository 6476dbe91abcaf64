# Two libraries, no Qt in either (they link none, so a Qt include here fails to compile):
# armtune_numerics, pure C++17 + Eigen: the model, the laws, the simulations, the field table
# and validation; armtune_formats, the design file, the reports and atomic writes, the only
# target that links nlohmann_json. armtune_core is both.
find_package(Threads REQUIRED)

add_library(armtune_numerics STATIC
    accuracy.cpp accuracy.h
    arm_model.cpp arm_model.h
    augmented.cpp augmented.h
    augmented_design.cpp augmented_design.h
    control_law.cpp control_law.h
    deadbeat.cpp deadbeat.h
    decimation.cpp decimation.h
    delay_split.h
    design.cpp design.h
    design_input.cpp design_input.h
    diagnostics.cpp diagnostics.h
    discretization.cpp discretization.h
    disturbance_grid.cpp disturbance_grid.h
    enum_names.h
    evaluation.cpp evaluation.h
    explorer.cpp explorer.h
    fields.cpp fields.h
    lane_integrator.cpp lane_integrator.h
    linear_substeps.cpp linear_substeps.h
    lqr.cpp lqr.h
    matrix2.h
    metrics.cpp metrics.h
    number_format.cpp number_format.h
    paper_reference.cpp paper_reference.h
    requirement.cpp requirement.h
    requirements_check.cpp requirements_check.h
    schedule.cpp schedule.h
    simulation.cpp simulation.h
    simulation_lanes.cpp simulation_lanes.h
    stick_slip.cpp stick_slip.h
    margins.cpp margins.h
    min_time.cpp min_time.h
    min_time_study.cpp min_time_study.h
    robustness.cpp robustness.h
    robustness_band.cpp robustness_band.h band_envelope.h
    robustness_draw.h
    simulation_limits.h
    sweep.cpp sweep.h
    tuner.cpp tuner.h
    validation.cpp validation.h
    ${CMAKE_CURRENT_BINARY_DIR}/version.h
)
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)
target_include_directories(armtune_numerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(armtune_numerics PUBLIC Eigen3::Eigen Threads::Threads)
# COIN-OR Clp (coinor-libclp-dev), the LP solver of the minimum-time law (min_time.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
target_link_libraries(armtune_numerics PRIVATE PkgConfig::CLP)
# NLopt (libnlopt-cxx-dev), the tuner's global and local optimizers (tuner.cpp).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
target_link_libraries(armtune_numerics PRIVATE PkgConfig::NLOPT)
# glibc's vector math library (libc6-dev) for integrateLanes(); without it, std::sin.
find_library(ARMTUNE_LIBMVEC mvec)
if(ARMTUNE_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    target_link_libraries(armtune_numerics PUBLIC ${ARMTUNE_LIBMVEC} m)
else()
    target_compile_definitions(armtune_numerics PRIVATE ARMTUNE_NO_LIBMVEC)
endif()

add_library(armtune_formats STATIC
    atomic_file.cpp atomic_file.h
    codegen.cpp codegen.h
    design_file.cpp design_file.h
    json_enums.h
    report.cpp report.h
    report_detail.cpp report_detail.h
    report_header.cpp
    report_json.cpp
    report_band.cpp
    report_margins.cpp
    report_min_time.cpp report_min_time.h
    report_requirements.cpp report_requirements.h
    report_scripts.cpp
    report_sweep.cpp
    report_text.cpp
)
target_include_directories(armtune_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armtune_formats PUBLIC armtune_numerics
                                      PRIVATE nlohmann_json::nlohmann_json)

add_library(armtune_core INTERFACE)
target_link_libraries(armtune_core INTERFACE armtune_numerics armtune_formats)

set_target_properties(armtune_numerics armtune_formats PROPERTIES AUTOMOC OFF AUTOUIC OFF
                                                                  AUTORCC OFF)
