# The command line. `plot` draws with the ui's figures (offscreen), so it links armtune_ui.
add_executable(armtune-cli cli_main.cpp cli.cpp cli.h cli_plot.cpp)
target_link_libraries(armtune-cli PRIVATE armtune_core armtune_ui)

add_executable(armtune main.cpp)
target_link_libraries(armtune PRIVATE armtune_ui)
