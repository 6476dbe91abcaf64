# Qt Widgets + QCustomPlot. The evaluator is the only class that calls core's numerics, but for
# loop_response, which samples the loop gain of a published evaluation for the Loop panel, and
# robustness_evaluator, the Robustness tab's worker (mismatch maps, Monte Carlo, band).
add_library(armtune_ui STATIC
    arm_view.cpp arm_view.h
    code_export.cpp code_export.h
    colors.h
    curve_layer.cpp curve_layer.h
    disturbance_editor.cpp disturbance_editor.h
    disturbance_model.cpp disturbance_model.h
    document.cpp document.h
    explorer_panel.cpp explorer_panel.h
    exporter.cpp exporter.h
    figure_export.cpp figure_export.h
    format.cpp format.h
    gain_schedule.cpp gain_schedule.h
    gains_model.cpp gains_model.h
    gains_model_pins.cpp
    gains_panel.cpp gains_panel.h
    loop_bode.cpp loop_bode.h
    loop_nyquist.cpp loop_nyquist.h
    loop_panel.cpp loop_panel.h
    loop_response.cpp loop_response.h
    main_window.cpp main_window.h
    main_window_menus.cpp
    main_window_pins.cpp
    mailbox.cpp mailbox.h
    min_time_panel.cpp min_time_panel.h
    plot_items.cpp plot_items.h
    paper_panel.cpp paper_panel.h
    parameter_control.cpp parameter_control.h
    parameter_panel.cpp parameter_panel.h
    parameter_section.cpp parameter_section.h
    pins.cpp pins.h
    pins_panel.cpp pins_panel.h
    pole_plot.cpp pole_plot.h
    recovery.cpp recovery.h
    requirements_panel.cpp requirements_panel.h
    evaluator.cpp evaluator.h
    resident_memory.cpp resident_memory.h
    response_band.cpp
    response_pins.cpp
    response_overlays.cpp
    response_plots.cpp response_plots.h
    response_view.cpp
    robustness_evaluator.cpp robustness_evaluator.h
    robustness_map.cpp robustness_map.h
    robustness_panel.cpp robustness_panel.h
)
target_include_directories(armtune_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armtune_ui PUBLIC armtune_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                                        QCustomPlotQt6::QCustomPlotQt6)

# The example designs, under File > Examples.
qt_add_resources(armtune_ui examples
    PREFIX "/examples"
    BASE "${PROJECT_SOURCE_DIR}/resources/examples"
    FILES
        "${PROJECT_SOURCE_DIR}/resources/examples/paper.json"
        "${PROJECT_SOURCE_DIR}/resources/examples/paper-theta0-zero.json"
        "${PROJECT_SOURCE_DIR}/resources/examples/above-horizontal.json"
        "${PROJECT_SOURCE_DIR}/resources/examples/near-singular-sampling.json")

# The window icon (the installed hicolor icon is the same file).
qt_add_resources(armtune_ui icons
    PREFIX "/icons"
    BASE "${PROJECT_SOURCE_DIR}/resources/icons"
    FILES "${PROJECT_SOURCE_DIR}/resources/icons/armtune.svg")
