# cmake/vbrl_package.cmake: CPack's Debian package of what cmake/vbrl_install.cmake and the folders
# install, under /usr. From the build directory: `cpack -G DEB` (or `cmake --build build --target
# package`) writes vbrl_<version>_<arch>.deb. Its Depends are Debian 12's runtime libraries of
# the binaries, found by dpkg-shlibdeps (libddsc0debian, libopencv-core406, libspdlog1.10-fmt9,
# libsqlite3-0, ...), so `apt-get install ./vbrl_*.deb` pulls in exactly what they load.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vbrl)
set(CPACK_PACKAGE_VENDOR "vbrl")
set(CPACK_PACKAGE_CONTACT "vbrl maintainers <vbrl@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "vision-based reinforcement learning of ball shooting (Asada et al. 1995) over Cyclone DDS")
set(CPACK_PACKAGE_DESCRIPTION
    "qserver (the Q-learning server), sim_agent and real_agent (simulated and real robots), qctl (asks a running "
    "server), qexport (a store as CSV), qrefine (the policy search), learning_curve, robot_emulator; the DDS "
    "configurations, systemd units and docs.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # vbrl_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Beside the libraries shlibdeps finds: learning_curve draws its PNG with /usr/share/vbrl/plots.py.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-matplotlib")
set(CPACK_STRIP_FILES ON)
include(CPack)
