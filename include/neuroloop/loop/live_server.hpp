#pragma once
// The web page of `neuroloop run --serve`: a small HTTP server (cpp-httplib, on threads of its
// own) in front of a live_view. It lives in loop beside the view it serves, as its only reader,
// but in files of its own, so that the engine's half never sees HTTP. Only the page's routes
// exist (any other path is 404, nothing is read from disk: the page is built into the binary),
// it listens on loopback unless a host is named, and it serves at most max_clients pages at
// once (more get 503). Only the owner's page may use it: each request needs this server's own
// address as its Host (and Origin, if it has one), and every /api/ route the token printed with
// the address; controls and camera frames are POSTs.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "neuroloop/core/error.hpp"
#include "neuroloop/loop/live_view.hpp"

namespace neuroloop::loop {

class live_server {
public:
    static constexpr std::size_t max_clients = 8;

    /// Binds `host:port` (port 0: any free one) and starts serving `view`; throws
    /// core::input_error naming the address when it cannot be bound.
    live_server(live_view& view, const std::string& host, int port);
    /// Stops serving, waiting for the requests in flight.
    ~live_server();
    live_server(const live_server&) = delete;
    live_server& operator=(const live_server&) = delete;

    int port() const;
    const std::string& host() const;
    /// The page's address with the token that opens it (page_access.hpp): what the run prints.
    std::string url() const;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

/// Whether `host` is a loopback address or name (127.x.y.z, ::1, localhost).
bool loopback_address(const std::string& host);

/// Parses `[HOST:]PORT` (the host defaults to 127.0.0.1); throws core::input_error at `loc`.
std::pair<std::string, int> parse_serve_address(const std::string& text, const core::source_loc& loc);

}  // namespace neuroloop::loop
