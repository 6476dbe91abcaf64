# The command line links no Qt, so that it starts fast; `plot` is handed to armtune-plot
# beside it, which draws with the ui's figures offscreen.
add_library(armtune_cli STATIC cli.cpp cli.h cli_parse.cpp cli_parse.h)
target_include_directories(armtune_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armtune_cli PUBLIC armtune_core)
set_target_properties(armtune_cli PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

add_executable(armtune-cli cli_main.cpp)
target_link_libraries(armtune-cli PRIVATE armtune_cli)
set_target_properties(armtune-cli PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

add_executable(armtune-plot plot_main.cpp cli_plot.cpp)
target_link_libraries(armtune-plot PRIVATE armtune_cli armtune_ui)
add_dependencies(armtune-cli armtune-plot)

add_executable(armtune main.cpp)
target_link_libraries(armtune PRIVATE armtune_ui)
# The desktop entry's name, for the window system (Wayland's app ID).
target_compile_definitions(armtune PRIVATE ARMTUNE_APP_ID="${ARMTUNE_APP_ID}")

# armtune-cli finds armtune-plot beside itself: both go to bin/.
install(TARGETS armtune armtune-cli armtune-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
