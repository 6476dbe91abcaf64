cmake_minimum_required(VERSION 3.22)
project(ArmTune VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Optimal position control of a one-link robot arm")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
option(ARMTUNE_WERROR "Treat warnings as errors (scripts/test, so CI, turns it on)" OFF)
if(ARMTUNE_WERROR)
    add_compile_options(-Werror)
endif()

# Line tables only (-g1) in the build of any type: 10 % quicker to compile and much quicker to
# link than full -g, and all a failing test's stack trace needs. scripts/test's normal build
# turns it on (the sanitizer builds have it below); a build for the debugger keeps full -g.
option(ARMTUNE_LINE_TABLES "Debug information as line tables only (-g1)" OFF)
if(ARMTUNE_LINE_TABLES)
    add_compile_options(-g1)
endif()

option(ARMTUNE_FUZZ "Build the libFuzzer targets (needs clang; see scripts/fuzz)" OFF)
# ARMTUNE_SANITIZE: OFF, ON (AddressSanitizer and UndefinedBehaviorSanitizer: scripts/test's
# second pass and scripts/fuzz) or thread (ThreadSanitizer: scripts/test's third pass). The
# sanitizer builds keep only line tables (-g1), which is all a sanitizer's stack trace needs and
# makes their objects several times smaller and quicker to compile and link than full -g.
set(ARMTUNE_SANITIZE OFF CACHE STRING
    "Sanitizers: OFF, ON (address and undefined behaviour) or thread")
set_property(CACHE ARMTUNE_SANITIZE PROPERTY STRINGS OFF ON thread)
string(TOLOWER "${ARMTUNE_SANITIZE}" ARMTUNE_SANITIZE_LOWER)
if(ARMTUNE_SANITIZE_LOWER STREQUAL "thread")
    # TSan runs code 5-15x slower and -O0 doubles that again: -O1 keeps the suite's run time
    # within CI's budget while still keeping every memory access (TSan instruments them all).
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1 -O1)
    add_link_options(-fsanitize=thread)
    if(ARMTUNE_FUZZ)
        message(FATAL_ERROR "ARMTUNE_FUZZ needs ARMTUNE_SANITIZE=ON, not thread")
    endif()
elseif(ARMTUNE_SANITIZE)
    if(NOT ARMTUNE_SANITIZE_LOWER MATCHES "^(on|1|yes|true)$")
        message(FATAL_ERROR "ARMTUNE_SANITIZE is '${ARMTUNE_SANITIZE}'; valid: OFF, ON, thread")
    endif()
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=all -g1)
    add_link_options(-fsanitize=address,undefined)
    if(ARMTUNE_FUZZ)
        # Every library gets libFuzzer's coverage instrumentation.
        add_compile_options(-fsanitize=fuzzer-no-link)
    endif()
endif()

# Link with lld when the compiler can: the suite has some 60 test programs, each linking the
# libraries with their debug information, and lld links one in 0.8 s where ld.bfd takes 4 s
# (about 3 minutes of a clean build's CPU time, in each of scripts/test's builds).
option(ARMTUNE_LLD "Link with lld when it is installed" ON)
if(ARMTUNE_LLD)
    include(CheckLinkerFlag)
    check_linker_flag(CXX "-fuse-ld=lld" ARMTUNE_HAVE_LLD)
    if(ARMTUNE_HAVE_LLD)
        add_link_options(-fuse-ld=lld)
    endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# QCustomPlotQt6's config does not find its own dependencies: Qt first.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Test)
find_package(QCustomPlotQt6 REQUIRED)

qt_standard_project_setup()
include(GNUInstallDirs)

# The identity of the installed application (README "Install"). The project has no public
# host yet: the ID and the addresses are placeholders under example.org (reserved for
# examples), to be set when it is published; the AppStream screenshot is
# docs/window-1280x720.png, to be put at ARMTUNE_SCREENSHOT_URL then.
set(ARMTUNE_APP_ID "org.example.armtune" CACHE STRING
    "Reverse-DNS application ID: the desktop entry's and the AppStream metadata's file name")
set(ARMTUNE_HOMEPAGE "https://armtune.example.org/" CACHE STRING
    "Homepage in the AppStream metadata and the Debian package (a placeholder)")
set(ARMTUNE_SCREENSHOT_URL "https://armtune.example.org/screenshots/window-1280x720.png"
    CACHE STRING "Where docs/window-1280x720.png is published (a placeholder)")

include(CTest)

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(resources)
add_subdirectory(docs/man)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()

if(ARMTUNE_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

# The libraries' sources compile in batches of 8 (one translation unit each): the Eigen, Qt and
# QCustomPlot headers are parsed once a batch instead of once a file, which halves a clean
# build (README "Build"). OFF compiles every file on its own, for quicker rebuilds of one file.
option(ARMTUNE_UNITY "Compile each library's sources in batches (unity build)" ON)
if(ARMTUNE_UNITY)
    set_target_properties(armtune_numerics armtune_formats armtune_ui armtune_cli
                          PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()

# The Debian package (scripts/package).
include(cmake/packaging.cmake)
