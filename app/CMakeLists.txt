add_executable(armtune-cli cli_main.cpp cli.cpp cli.h)
target_link_libraries(armtune-cli PRIVATE armtune_core)
set_target_properties(armtune-cli PROPERTIES AUTOMOC OFF)

add_executable(armtune main.cpp)
target_link_libraries(armtune PRIVATE armtune_ui)
