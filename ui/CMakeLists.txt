# Qt Widgets + QCustomPlot. The presenter is the only class that calls core's numerics.
add_library(armtune_ui STATIC
    arm_view.cpp arm_view.h
    colors.h
    figure_export.cpp figure_export.h
    format.cpp format.h
    gains_panel.cpp gains_panel.h
    main_window.cpp main_window.h
    paper_panel.cpp paper_panel.h
    parameter_control.cpp parameter_control.h
    parameter_panel.cpp parameter_panel.h
    pole_plot.cpp pole_plot.h
    presenter.cpp presenter.h
    response_plots.cpp response_plots.h
)
target_include_directories(armtune_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armtune_ui PUBLIC armtune_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                                        QCustomPlotQt6::QCustomPlotQt6)
