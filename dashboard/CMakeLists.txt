# vbrl_dashboard: the live web page of a domain (docs/DESIGN.md "The dashboard"). A DDS
# participant over vbrl_common's wrappers, cpp-httplib (Debian's libcpp-httplib-dev) for HTTP;
# the page (web/) is hand-written HTML, JS and CSS, served as files: no build step.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(vbrl_dashboard
  vbrl_dashboard.cpp
  action_feeds.cpp
  dds_feeds.cpp
  http_guard.cpp
  live_model.cpp
  server_attachment.cpp
  server_client.cpp
  web_routes.cpp)
target_link_libraries(vbrl_dashboard PRIVATE vbrl_server CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
target_compile_definitions(vbrl_dashboard PRIVATE VBRL_DASHBOARD_SOURCE_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
install(TARGETS vbrl_dashboard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vbrl/dashboard)
