# Pure C++17 + Eigen (+ nlohmann_json for file formats). No Qt: this target links none, so a
# Qt include here fails to compile.
add_library(armtune_core STATIC
    arm_model.cpp arm_model.h
    atomic_file.cpp atomic_file.h
    control_law.cpp control_law.h
    deadbeat.cpp deadbeat.h
    decimation.cpp decimation.h
    design.cpp design.h
    design_file.cpp design_file.h
    design_input.cpp design_input.h
    diagnostics.cpp diagnostics.h
    discretization.cpp discretization.h
    disturbance_grid.cpp disturbance_grid.h
    evaluation.cpp evaluation.h
    linear_substeps.cpp linear_substeps.h
    lqr.cpp lqr.h
    matrix2.h
    metrics.cpp metrics.h
    number_format.cpp number_format.h
    paper_reference.cpp paper_reference.h
    report.cpp report.h
    simulation.cpp simulation.h
    simulation_lanes.cpp simulation_lanes.h
    simulation_limits.h
    sweep.cpp sweep.h
    validation.cpp validation.h
    lane_integrator.cpp lane_integrator.h
)
target_include_directories(armtune_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(armtune_core PUBLIC Eigen3::Eigen Threads::Threads
                                   PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(armtune_core PUBLIC ARMTUNE_VERSION="${PROJECT_VERSION}")
# glibc's vector math library (libc6-dev) for integrateLanes(); without it, std::sin.
find_library(ARMTUNE_LIBMVEC mvec)
if(ARMTUNE_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    target_link_libraries(armtune_core PUBLIC ${ARMTUNE_LIBMVEC} m)
else()
    target_compile_definitions(armtune_core PRIVATE ARMTUNE_NO_LIBMVEC)
endif()
set_target_properties(armtune_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
