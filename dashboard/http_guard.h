// http_guard.h: the dashboard's HTTP server, cpp-httplib's Server with the limits that keep
// one client from starving another (issue 30). cpp-httplib alone serves each connection on a
// fixed pool whose queue has no bound, and its read timeout is per read: 24 connections that
// send a header line every 2 s, or 100 that hold event streams or idle between requests, take
// every thread while GET / waits behind them. Here:
//  - each request must arrive whole (request line, headers, body) within request_deadline of
//    the previous response (or of the accept); a connection that sent part of one and no more
//    is cut and counted (slow_requests), an idle one is closed quietly;
//  - when every worker is busy, the connection that has waited longest for its next request is
//    cut (evicted) to make room, so a new client is served as soon as one of those ends; only
//    when no worker is waiting for a request and max_waiting connections queue is a new
//    connection refused at once (503, counted);
//  - a body over max_payload_bytes, or one of no stated length, is refused (413) from its
//    headers, before any of it is read, and the connection closed; a request for more than one
//    byte range is refused (416), so no response is larger than the file asked for.
// Refusals go to refusals.h. Used by vbrl_dashboard.cpp and web_routes.cpp.
#pragma once

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "dashboard/refusals.h"

namespace vbrl::dashboard {

struct HttpLimits {
  std::size_t workers = 64;                           // threads, each serving one connection at a time
  std::size_t max_waiting = 64;                       // accepted connections queued for a worker
  std::chrono::milliseconds request_deadline{4000};   // a whole request, from the previous response or the accept
  std::chrono::milliseconds write_timeout{5000};      // a write that makes no progress for this long fails
  std::size_t max_requests_per_connection = 100;
  std::size_t max_payload_bytes = 4096;               // the page sends no body at all (POST /api/select has a query)
};

class GuardedServer : public httplib::Server {
 public:
  static constexpr int kListenBacklog = 256;  // connections the kernel holds for accept (cpp-httplib's own: 5)

  GuardedServer(HttpLimits limits, Refusals& refusals);
  ~GuardedServer() override;

  // bind_to_port, with a backlog that does not drop a victim's connection under a burst of others.
  bool bind(const std::string& host, int port);

  // The connection of the request this thread is answering is closed after its response: a
  // refused request keeps no worker waiting for the client's next one.
  static void close_after_response();

  const HttpLimits& limits() const { return limits_; }

  struct Connection;   // one accepted connection, defined in http_guard.cpp
  class Connections;   // the open connections, likewise

 private:
  bool process_and_close_socket(socket_t sock) override;
  void headers_read(Connection& c, httplib::Request& req);
  httplib::Server::HandlerResponse refuse_unbounded(const httplib::Request& req, httplib::Response& res);

  HttpLimits limits_;
  Refusals& refusals_;
  std::unique_ptr<Connections> connections_;
};

}  // namespace vbrl::dashboard
