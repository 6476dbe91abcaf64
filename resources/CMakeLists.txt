# What the installed application needs beside its programs: the desktop entry, the icon, the
# AppStream metadata, the bash completion of armtune-cli and the example designs.
configure_file(armtune.desktop.in ${CMAKE_CURRENT_BINARY_DIR}/${ARMTUNE_APP_ID}.desktop @ONLY)
# The release date of this version in the AppStream metadata.
set(ARMTUNE_RELEASE_DATE "2026-12-22")
configure_file(armtune.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${ARMTUNE_APP_ID}.metainfo.xml
               @ONLY)

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${ARMTUNE_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/armtune.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${ARMTUNE_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# Where bash-completion loads a command's completion on first use.
install(FILES completion/armtune-cli
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/armtune/examples
        FILES_MATCHING PATTERN "*.json")
# The licence where Debian looks for a package's copyright.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/armtune
        RENAME copyright)
