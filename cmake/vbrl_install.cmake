# cmake/vbrl_install.cmake: what `cmake --install build --prefix P` puts beside the binaries
# (each folder installs its own binaries into P/bin):
#   P/share/vbrl/                  cyclonedds-loopback.xml (also compiled in), cyclonedds-hosts.xml,
#                                  plots.py (report/: learning_curve runs it to draw its PNG)
#   P/share/vbrl/systemd/          vbrl-qserver.service, vbrl-sim-agent@.service, vbrl.env: the
#                                  units start P/bin's binaries (README "Many hosts" says where to copy them)
#   P/share/vbrl/dashboard/        the dashboard page's assets, installed by dashboard/CMakeLists.txt
#                                  (VBRL_INSTALL_DASHBOARDDIR, where vbrl_dashboard looks beside its bin/)
#   P/share/doc/vbrl/              README.md, PROTOCOL.md, EVALUATION.md, DESIGN.md, RESULTS.md, EXPERIMENTS.md, figures/
# Nothing is compiled with P in it: the binaries need no file of the installation (the default DDS
# configuration is compiled in) but what they find beside their bin/ (learning_curve's
# plots.py, the dashboard's page), so one build installs to any prefix and into the .deb
# (cmake/vbrl_package.cmake, prefix /usr).
set(VBRL_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/vbrl)
set(VBRL_INSTALL_DASHBOARDDIR ${VBRL_INSTALL_DATADIR}/dashboard)  # the hook for dashboard/'s web assets

install(FILES deploy/cyclonedds-loopback.xml deploy/cyclonedds-hosts.xml DESTINATION ${VBRL_INSTALL_DATADIR})
# learning_curve finds it at ../share/vbrl/plots.py beside its bin/ (report/plot_script.h).
install(FILES report/plots.py DESTINATION ${VBRL_INSTALL_DATADIR})

# The units name /usr/local/bin and /usr/local/share/doc/vbrl (the source tree's default prefix);
# rewritten at install time to the prefix installed into (cmake --install --prefix, or /usr in
# the .deb), so each unit starts the binaries installed beside it.
set(VBRL_UNITS vbrl-qserver.service vbrl-sim-agent@.service)
set(VBRL_UNIT_STAGING ${CMAKE_BINARY_DIR}/installed-units)
install(CODE "
  foreach(unit ${VBRL_UNITS})
    file(READ \"${PROJECT_SOURCE_DIR}/deploy/systemd/\${unit}\" text)
    string(REPLACE \"/usr/local/bin/\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/\" text \"\${text}\")
    string(REPLACE \"/usr/local/share/doc/vbrl/\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}/\" text \"\${text}\")
    file(WRITE \"${VBRL_UNIT_STAGING}/\${unit}\" \"\${text}\")
  endforeach()
")
foreach(unit ${VBRL_UNITS})
  install(FILES ${VBRL_UNIT_STAGING}/${unit} DESTINATION ${VBRL_INSTALL_DATADIR}/systemd)
endforeach()
install(FILES deploy/systemd/vbrl.env DESTINATION ${VBRL_INSTALL_DATADIR}/systemd)

install(FILES README.md docs/PROTOCOL.md docs/EVALUATION.md docs/DESIGN.md docs/RESULTS.md docs/EXPERIMENTS.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/figures DESTINATION ${CMAKE_INSTALL_DOCDIR})
