#pragma once
// cpp-httplib's server with the limits a page on a shared machine needs. httplib serves each
// connection on a pool thread and restarts its read timeout with every line, so a few clients
// that send a header line every few seconds (slowloris) hold every thread and lock the page out.
// Here each connection has a thread of its own, a request must arrive whole within one deadline
// from its first byte and its response go out within another, and when too many connections are
// open the one that has waited longest is closed to make room; a connection whose admitted
// request is being handled is never closed (one reading its body, or writing its response, may be). The listening socket takes SO_REUSEADDR only: httplib's
// SO_REUSEPORT would let a second run serve the same port, and take half of its requests.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <mutex>

#include <httplib.h>

namespace neuroloop::loop {

class guarded_server : public httplib::Server {
public:
    struct limits {
        std::size_t max_connections = 32;
        double request_s = 2;  ///< from a request's first byte to its last
        double idle_s = 5;     ///< a kept-alive connection's wait for its next request
        double write_s = 2;    ///< for each part of a response to go out
        double response_s = 5; ///< for the whole response, after the request's own deadline
    };
    explicit guarded_server(const limits& l);
    ~guarded_server() override;

    /// Called (on the server's threads) for each connection closed to make room (true) or refused (false).
    void on_shed(std::function<void(bool evicted)> f) { on_shed_ = std::move(f); }
    /// Marks the connection of the request being handled on this thread to close after its
    /// response: a refused request's body is left unread, and would be taken for the next request.
    static void close_after_response();
    /// The request on this thread is admitted and about to be handled: its connection is not
    /// closed for room until its response is being written (a pre-routing handler calls it).
    static void handling();

private:
    bool process_and_close_socket(socket_t sock) override;

    using clock = std::chrono::steady_clock;
    struct connection {
        socket_t sock;
        bool busy = false;     ///< its request was admitted and is being handled
        bool evicted = false;  ///< shut down to make room; in evicting_ until its thread ends
        clock::time_point waiting_since;
    };
    /// Registers a connection, closing the longest waiting one if there is no room; false when
    /// every open connection is busy.
    bool admit(std::list<connection>::iterator& self, socket_t sock);
    void set_busy(std::list<connection>::iterator self, bool busy);

    limits limits_;
    std::mutex m_;
    std::list<connection> open_, evicting_;
    std::function<void(bool)> on_shed_;
};

}  // namespace neuroloop::loop
