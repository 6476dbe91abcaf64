# The Debian package, built by scripts/package (cpack -G DEB on a Release build). The
# dependencies are not listed here: dpkg-shlibdeps computes them from the installed programs'
# shared libraries (Qt, QCustomPlot, Clp, NLopt, libstdc++, libc).
set(CPACK_PACKAGE_NAME "armtune")
set(CPACK_PACKAGE_VENDOR "The ArmTune maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_HOMEPAGE_URL "${ARMTUNE_HOMEPAGE}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "armtune")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr") # scripts/package configures for /usr too
# Debug information stays in the build tree; the package's programs are stripped.
set(CPACK_STRIP_FILES ON)

set(ARMTUNE_MAINTAINER "ArmTune maintainers <maintainers@users.noreply.armtune.example>"
    CACHE STRING "The Debian package's Maintainer (the project's commit author)")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${ARMTUNE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # armtune_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "ArmTune designs the time-optimal (deadbeat) controller and the linear-quadratic\n"
    "regulator for a one-link robot arm on its linearized, exactly sampled model, and\n"
    "tries them on the nonlinear arm: responses, poles, gains, margins, robustness maps\n"
    "and requirements, in a Qt window (armtune) and on the command line (armtune-cli).")
string(JOIN "" CPACK_DEBIAN_PACKAGE_DESCRIPTION ${CPACK_DEBIAN_PACKAGE_DESCRIPTION})
include(CPack)
