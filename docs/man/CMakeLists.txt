# The man pages. armtune.1 is written by hand; armtune-cli.1 is armtune-cli.1.in with its
# DESIGN OPTIONS section generated from `armtune-cli design --help`, which prints one row per
# field of the field table (core/fields.cpp): a field added there is in the page at the next
# build. The commands' own flags are written in the page; tests/install/check_man_pages.sh
# fails naming any flag of any --help that the page lacks.
set(man_cli ${CMAKE_CURRENT_BINARY_DIR}/armtune-cli.1)
add_custom_command(OUTPUT ${man_cli}
    COMMAND ${CMAKE_COMMAND} -DARMTUNE_CLI=$<TARGET_FILE:armtune-cli>
            -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/armtune-cli.1.in -DOUTPUT=${man_cli}
            -DVERSION=${PROJECT_VERSION}
            -DEXAMPLES_DIR=${CMAKE_INSTALL_FULL_DATADIR}/armtune/examples
            -P ${CMAKE_CURRENT_SOURCE_DIR}/design_options.cmake
    DEPENDS armtune-cli armtune-cli.1.in design_options.cmake
    COMMENT "armtune-cli.1 with the design options of armtune-cli design --help")
set(man_gui ${CMAKE_CURRENT_BINARY_DIR}/armtune.1)
configure_file(armtune.1.in ${man_gui} @ONLY)
add_custom_target(man_pages ALL DEPENDS ${man_cli})
install(FILES ${man_gui} ${man_cli} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
