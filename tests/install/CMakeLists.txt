# The installed application: the layout of `cmake --install`, the desktop entry, the AppStream
# metadata, the man pages, the bash completion, --version, and the Debian package. Scripts
# (bash), since they check files and programs from outside.
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(scratch ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME install_layout
         COMMAND ${here}/check_install.sh ${PROJECT_BINARY_DIR} ${scratch}/install-root
                 ${PROJECT_SOURCE_DIR})

# A missing validator fails its test (scripts/bootstrap installs both) rather than the configure.
find_program(ARMTUNE_DESKTOP_FILE_VALIDATE desktop-file-validate)
add_test(NAME install_desktop_entry
         COMMAND ${here}/check_quiet.sh ${ARMTUNE_DESKTOP_FILE_VALIDATE}
                 ${PROJECT_BINARY_DIR}/resources/${ARMTUNE_APP_ID}.desktop)

find_program(ARMTUNE_APPSTREAMCLI appstreamcli)
add_test(NAME install_appstream
         COMMAND ${here}/check_appstream.sh ${ARMTUNE_APPSTREAMCLI}
                 ${PROJECT_BINARY_DIR}/resources/${ARMTUNE_APP_ID}.metainfo.xml
                 ${PROJECT_VERSION})

add_test(NAME install_man_pages
         COMMAND ${here}/check_man_pages.sh $<TARGET_FILE:armtune-cli> $<TARGET_FILE:armtune>
                 ${PROJECT_BINARY_DIR}/docs/man/armtune-cli.1
                 ${PROJECT_BINARY_DIR}/docs/man/armtune.1 ${PROJECT_VERSION})

add_test(NAME install_bash_completion
         COMMAND ${here}/check_completion.sh $<TARGET_FILE:armtune-cli>
                 ${PROJECT_SOURCE_DIR}/resources/completion/armtune-cli ${scratch}/completion)

# Without a display: no DISPLAY, no WAYLAND_DISPLAY, no QT_QPA_PLATFORM.
add_test(NAME install_version
         COMMAND ${here}/check_version.sh $<TARGET_FILE:armtune-cli> $<TARGET_FILE:armtune>
                 ${PROJECT_VERSION})
set_tests_properties(install_version PROPERTIES ENVIRONMENT_MODIFICATION
    "DISPLAY=unset:;WAYLAND_DISPLAY=unset:;QT_QPA_PLATFORM=unset:")

# cpack on this build tree into a scratch folder (scripts/package builds the real one from a
# Release build); dpkg-shlibdeps (dpkg-dev) computes Depends.
add_test(NAME install_package
         COMMAND ${here}/check_package.sh ${PROJECT_BINARY_DIR} ${scratch}/package
                 ${PROJECT_VERSION})
set_tests_properties(install_package PROPERTIES TIMEOUT 300)
