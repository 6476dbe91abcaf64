# One Qt Test executable per unit. Core tests are QTEST_APPLESS_MAIN; every test runs with
# QT_QPA_PLATFORM=offscreen so none needs a display.
#
# Each test's moc runs on its source alone, into NAME_moc/BASE.moc that the source includes:
# AUTOMOC would give moc every include path, and moc would then read all the Qt, Eigen and
# project headers the test includes (2.2 s a test instead of 0.01 s, for the same output; 60
# tests in each of scripts/test's three builds), and it would run a moc_predefs step and a
# mocs_compilation.cpp for every test too.
function(armtune_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    list(GET ARG_SOURCES 0 source)
    get_filename_component(base ${source} NAME_WE)
    set(mocdir ${CMAKE_CURRENT_BINARY_DIR}/${name}_moc)
    add_custom_command(OUTPUT ${mocdir}/${base}.moc
        COMMAND ${CMAKE_COMMAND} -E make_directory ${mocdir}
        COMMAND Qt6::moc ${CMAKE_CURRENT_SOURCE_DIR}/${source} -o ${mocdir}/${base}.moc
        DEPENDS ${source} Qt6::moc
        COMMENT "moc ${source}" VERBATIM)
    set_source_files_properties(${mocdir}/${base}.moc PROPERTIES HEADER_FILE_ONLY ON)
    target_sources(${name} PRIVATE ${mocdir}/${base}.moc)
    set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${mocdir})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

foreach(unit reference discretization deadbeat lqr simulation metrics validation design_file accuracy
             report sweep decimation envelope real_arm margins robustness robustness_band schemas
             controllers min_time requirements solver_envelope)
    armtune_add_test(test_${unit} SOURCES core/test_${unit}.cpp LIBS armtune_core)
endforeach()

foreach(cli test_cli test_cli_studies test_cli_scripting test_cli_mintime test_cli_requirements
            test_cli_check_scripts)
    armtune_add_test(${cli} SOURCES cli/${cli}.cpp LIBS armtune_core Qt6::Gui)
    target_compile_definitions(${cli} PRIVATE ARMTUNE_CLI_PATH="$<TARGET_FILE:armtune-cli>")
    add_dependencies(${cli} armtune-cli)
endforeach()

# armtune-cli codegen: the generated C compiled by the C compiler, run over its vectors.
armtune_add_test(test_codegen SOURCES cli/test_codegen.cpp LIBS armtune_core Qt6::Gui)
target_compile_definitions(test_codegen PRIVATE ARMTUNE_CLI_PATH="$<TARGET_FILE:armtune-cli>"
    ARMTUNE_C_COMPILER="${CMAKE_C_COMPILER}" ARMTUNE_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    ARMTUNE_CODEGEN_HARNESS="${CMAKE_CURRENT_SOURCE_DIR}/cli/codegen_harness.c")
add_dependencies(test_codegen armtune-cli)

# The C header of `design --format header`, generated at build time and compiled as C.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paper_gains.h
                   COMMAND armtune-cli design --preset paper --format header
                           --output ${CMAKE_CURRENT_BINARY_DIR}/paper_gains.h
                   DEPENDS armtune-cli
                   COMMENT "armtune-cli design --format header")
add_executable(test_header_c cli/header_check.c ${CMAKE_CURRENT_BINARY_DIR}/paper_gains.h)
target_include_directories(test_header_c PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(test_header_c PRIVATE m)
set_target_properties(test_header_c PROPERTIES C_STANDARD 99 AUTOMOC OFF)
target_compile_options(test_header_c PRIVATE -Werror)
add_test(NAME test_header_c COMMAND test_header_c)
# A second design with its own prefix, in one program with the first (C and C++), with every
# warning on: distinct names and guards, nothing unused reported.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/heavy_gains.h
                   COMMAND armtune-cli design --preset paper --mass 0.2 --format header
                           --prefix ARM2 --output ${CMAKE_CURRENT_BINARY_DIR}/heavy_gains.h
                   DEPENDS armtune-cli
                   COMMENT "armtune-cli design --format header --prefix ARM2")
# A third with every controller beyond the paper on (docs/method.md sections 10, 11).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/beyond_gains.h
                   COMMAND armtune-cli design --preset paper --compensate-delay --delay 0.1 --lqi
                           --scheduled --min-time --umax 0.15 --format header --prefix BEYOND
                           --output ${CMAKE_CURRENT_BINARY_DIR}/beyond_gains.h
                   DEPENDS armtune-cli
                   COMMENT "armtune-cli design --format header --prefix BEYOND")
foreach(lang c cpp)
    add_executable(test_header_two_${lang} cli/two_headers.${lang}
                   ${CMAKE_CURRENT_BINARY_DIR}/paper_gains.h ${CMAKE_CURRENT_BINARY_DIR}/heavy_gains.h
                   ${CMAKE_CURRENT_BINARY_DIR}/beyond_gains.h)
    target_include_directories(test_header_two_${lang} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
    target_link_libraries(test_header_two_${lang} PRIVATE m)
    set_target_properties(test_header_two_${lang} PROPERTIES C_STANDARD 99 CXX_STANDARD 17
                                                             AUTOMOC OFF)
    target_compile_options(test_header_two_${lang} PRIVATE -Wall -Wextra -Wunused-const-variable
                                                           -Werror)
    add_test(NAME test_header_two_${lang} COMMAND test_header_two_${lang})
endforeach()
# The check scripts run over the example designs (Debian's python3-scipy, octave).
target_compile_definitions(test_cli_check_scripts PRIVATE
    ARMTUNE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
target_compile_definitions(test_design_file PRIVATE
    ARMTUNE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
# The JSON Schemas and their checker (Debian's /usr/bin/python3 with python3-jsonschema).
target_compile_definitions(test_schemas PRIVATE
    ARMTUNE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples"
    ARMTUNE_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/docs/schemas"
    ARMTUNE_VALIDATOR="${CMAKE_CURRENT_SOURCE_DIR}/schema/validate.py")
# Reads the design CSV back into a design file (nlohmann's JSON pointers).
target_link_libraries(test_report PRIVATE nlohmann_json::nlohmann_json)

armtune_add_test(test_main_window SOURCES ui/test_main_window.cpp LIBS armtune_ui)
armtune_add_test(test_response_plots SOURCES ui/test_response_plots.cpp LIBS armtune_ui)
armtune_add_test(test_gain_schedule SOURCES ui/test_gain_schedule.cpp LIBS armtune_ui)
armtune_add_test(test_min_time_panel SOURCES ui/test_min_time_panel.cpp LIBS armtune_ui)
armtune_add_test(test_evaluator SOURCES ui/test_evaluator.cpp LIBS armtune_ui)
armtune_add_test(test_soak SOURCES ui/test_soak.cpp LIBS armtune_ui)
find_package(Qt6 REQUIRED COMPONENTS Xml)
armtune_add_test(test_workflow SOURCES ui/test_workflow.cpp LIBS armtune_ui Qt6::Xml)
armtune_add_test(test_session SOURCES ui/test_session.cpp LIBS armtune_ui)
armtune_add_test(test_recovery SOURCES ui/test_recovery.cpp LIBS armtune_ui)
# The new outputs' failed writes, from the window and from armtune-cli.
armtune_add_test(test_failed_writes SOURCES ui/test_failed_writes.cpp LIBS armtune_ui)
target_compile_definitions(test_failed_writes PRIVATE ARMTUNE_CLI_PATH="$<TARGET_FILE:armtune-cli>")
add_dependencies(test_failed_writes armtune-cli)
armtune_add_test(test_real_arm_tab SOURCES ui/test_real_arm_tab.cpp LIBS armtune_ui)
armtune_add_test(test_loop_panel SOURCES ui/test_loop_panel.cpp LIBS armtune_ui)
armtune_add_test(test_window_fit SOURCES ui/test_window_fit.cpp LIBS armtune_ui)
# On a 1280 x 720 screen (the offscreen platform's own is 800 x 800).
set_tests_properties(test_window_fit PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screens/1280x720.json")
armtune_add_test(test_disturbance_editor SOURCES ui/test_disturbance_editor.cpp LIBS armtune_ui)
armtune_add_test(test_window_session SOURCES ui/test_window_session.cpp LIBS armtune_ui)
set_tests_properties(test_window_session PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screens/1280x720.json")
armtune_add_test(test_robustness_panel SOURCES ui/test_robustness_panel.cpp LIBS armtune_ui)
armtune_add_test(test_requirements_window SOURCES ui/test_requirements_window.cpp LIBS armtune_ui)
set_tests_properties(test_requirements_window PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screens/1280x720.json")
armtune_add_test(test_pins SOURCES ui/test_pins.cpp LIBS armtune_ui)
armtune_add_test(test_app_icon SOURCES ui/test_app_icon.cpp LIBS armtune_ui)
armtune_add_test(test_explorer_panel SOURCES ui/test_explorer_panel.cpp LIBS armtune_ui)
armtune_add_test(test_workers SOURCES ui/test_workers.cpp LIBS armtune_ui)
armtune_add_test(test_controllers_window SOURCES ui/test_controllers_window.cpp LIBS armtune_ui)
set_tests_properties(test_controllers_window PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screens/1280x720.json")
# Under a German locale made with localedef: armtune, armtune-cli and armtune-plot write '.'.
armtune_add_test(test_locale SOURCES ui/test_locale.cpp LIBS armtune_ui Qt6::Xml)
target_compile_definitions(test_locale PRIVATE ARMTUNE_CLI_PATH="$<TARGET_FILE:armtune-cli>"
                                               ARMTUNE_GUI_PATH="$<TARGET_FILE:armtune>")
add_dependencies(test_locale armtune-cli armtune)

# A real X11 window under Xvfb: start armtune, wait for its first frame, grab the screen and
# check that it is not blank.
# Registered only where xvfb-run is installed (scripts/bootstrap installs it).
find_program(ARMTUNE_XVFB_RUN xvfb-run)
if(ARMTUNE_XVFB_RUN)
    add_test(NAME smoke_xvfb
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/smoke_xvfb.sh $<TARGET_FILE:armtune>
                     ${CMAKE_CURRENT_BINARY_DIR}/main-window.png)
    set_tests_properties(smoke_xvfb PROPERTIES TIMEOUT 120)
else()
    message(STATUS "xvfb-run not found: the smoke_xvfb test is not registered")
endif()

# Benchmarks: built with the tests, run by scripts/bench, never by ctest; not in the sanitizer
# build, whose timings would mean nothing (it saves scripts/test a minute).
if(NOT ARMTUNE_SANITIZE)
    add_executable(bench_recompute bench/bench_recompute.cpp)
    target_link_libraries(bench_recompute PRIVATE armtune_ui)
    add_executable(bench_min_time bench/bench_min_time.cpp)
    target_link_libraries(bench_min_time PRIVATE armtune_core)
    add_executable(bench_requirements bench/bench_requirements.cpp)
    target_link_libraries(bench_requirements PRIVATE armtune_core)
    add_executable(bench_robustness bench/bench_robustness.cpp)
    target_link_libraries(bench_robustness PRIVATE armtune_ui Qt6::Test)
endif()

# The installed application and the Debian package (tests/install/CMakeLists.txt). Not in the
# sanitizer build: they check files and what the programs print, the same in both builds, and
# the sanitizers already run every program in the other tests; it saves CI about a minute.
if(NOT ARMTUNE_SANITIZE)
    add_subdirectory(install)
endif()
