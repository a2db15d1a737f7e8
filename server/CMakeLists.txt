# The service layer: the durable job store, the worker pool, the HTTP
# routes (cpp-httplib) and reachgraph-server.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian builds cpp-httplib as a shared library: its .pc carries the defines
# the header's layout must agree with.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
# The job store that several replicas share: libpq, in postgres_job_store.cc alone.
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET GLOBAL libpq)

# The schemas go into the binary: a request never makes the server read a file.
foreach(name openapi request job result problem)
  string(TOUPPER ${name} upper)
  set(schema_file ${PROJECT_SOURCE_DIR}/schemas/${name}.json)
  if(NOT name STREQUAL "openapi")
    set(schema_file ${PROJECT_SOURCE_DIR}/schemas/${name}.schema.json)
  endif()
  file(READ ${schema_file} ${upper}_JSON)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${schema_file})
endforeach()
configure_file(openapi_document.cc.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cc @ONLY)

# So does the web page: web/dist (built from web/src by web/build.mjs and
# checked in), assembled in with .incbin, rebuilt when a file changes.
set(WEB_DIST ${PROJECT_SOURCE_DIR}/web/dist)
configure_file(web_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc PROPERTIES
  OBJECT_DEPENDS "${WEB_DIST}/index.html;${WEB_DIST}/viewer.js;${WEB_DIST}/viewer.css;${WEB_DIST}/docs.html;${WEB_DIST}/redoc.standalone.js")

add_library(reachgraph_server
  job_status.cc
  svg_renderer.cc
  job_store.cc
  sqlite_job_store.cc
  postgres_job_store.cc
  worker_pool.cc
  plan_runner.cc
  plan_result_cache.cc
  server_caches.cc
  connection_reactor.cc
  gathering_http_server.cc
  http_service.cc
  http_exchange.cc
  route_table.cc
  plan_routes.cc
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cc
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc
)
target_include_directories(reachgraph_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachgraph_server
  PUBLIC reachgraph_api Threads::Threads
  PRIVATE SQLite::SQLite3 PkgConfig::LIBPQ PkgConfig::HTTPLIB reachgraph_warnings)

add_executable(reachgraph-server main.cc)
target_link_libraries(reachgraph-server PRIVATE reachgraph_server CLI11::CLI11 spdlog::spdlog reachgraph_warnings)
