#include "guarded_server.hpp"

#include "neuroloop/core/thread_roles.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <functional>
#include <system_error>
#include <thread>

namespace neuroloop::loop {

namespace {

using clock = std::chrono::steady_clock;
constexpr std::size_t requests_per_connection = 10000;
thread_local bool closing_after_response = false;
// the connection whose request this thread is serving, for handling()
thread_local std::function<void(bool)>* mark_busy = nullptr;

/// httplib's accept loop hands each connection to a thread of its own, so that a connection
/// that waits holds no other's thread; shutdown waits for them all.
class thread_per_connection final : public httplib::TaskQueue {
public:
    void enqueue(std::function<void()> fn) override {
        {
            std::lock_guard lk(m_);
            ++running_;
        }
        const auto done = [this] {
            std::lock_guard lk(m_);
            if (--running_ == 0) cv_.notify_all();
        };
        try {
            std::thread([fn = std::move(fn), done] {
                // the page's answers can wait a millisecond; the loop's steps cannot
                core::name_this_thread("nl-serve");
                core::run_this_thread_in_background();
                fn();
                done();
            }).detach();
        } catch (const std::system_error&) {
            done();  // no thread to be had: the connection is dropped unserved, its socket closed with the task
        }
    }
    void shutdown() override {
        std::unique_lock lk(m_);
        cv_.wait(lk, [this] { return running_ == 0; });
    }

private:
    std::mutex m_;
    std::condition_variable cv_;
    std::size_t running_ = 0;
};

bool wait_for(socket_t sock, short events, clock::time_point until) {
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - clock::now()).count();
        if (left < 0) return false;
        pollfd p{sock, events, 0};
        const int r = ::poll(&p, 1, static_cast<int>(left));
        if (r > 0) return true;
        if (r == 0 || errno != EINTR) return false;
    }
}

void address_of(socket_t sock, bool peer, std::string& ip, int& port) {
    sockaddr_storage a{};
    socklen_t n = sizeof a;
    if ((peer ? ::getpeername(sock, reinterpret_cast<sockaddr*>(&a), &n) : ::getsockname(sock, reinterpret_cast<sockaddr*>(&a), &n)) != 0) return;
    char text[INET6_ADDRSTRLEN] = {};
    if (a.ss_family == AF_INET) {
        const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
        inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text), port = ntohs(v4.sin_port);
    } else if (a.ss_family == AF_INET6) {
        const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
        inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text), port = ntohs(v6.sin6_port);
    }
    ip = text;
}

/// A connection's bytes, with the request's deadline on every read. It outlives the requests
/// of its connection, so that bytes read past one request are the next one's.
class deadline_stream final : public httplib::Stream {
public:
    deadline_stream(socket_t sock, const guarded_server::limits& l) : sock_(sock), limits_(l) {}

    /// Waits for the next request's first byte, giving up after the idle time or when `running` turns false.
    template <class Running>
    bool wait_for_request(Running running) {
        if (off_ < len_) return true;
        const auto until = clock::now() + seconds(limits_.idle_s);
        // in slices, so that a server stopping is seen
        while (running()) {
            const auto slice = std::min(until, clock::now() + std::chrono::milliseconds(100));
            if (wait_for(sock_, POLLIN, slice)) return true;
            if (clock::now() >= until) return false;
        }
        return false;
    }
    void start_request() {
        deadline_ = clock::now() + seconds(limits_.request_s), timed_out_ = false;
        write_deadline_ = deadline_ + seconds(limits_.response_s);
    }
    /// The request ran past its deadline.
    bool timed_out() const { return timed_out_; }

    bool is_readable() const override { return off_ < len_ || wait_for(sock_, POLLIN, deadline_); }
    bool is_writable() const override { return wait_for(sock_, POLLOUT, clock::now() + seconds(limits_.write_s)); }
    ssize_t read(char* ptr, size_t size) override {
        if (off_ == len_) {
            if (!wait_for(sock_, POLLIN, deadline_)) return timed_out_ = true, -1;
            if (size >= sizeof buf_) return ::recv(sock_, ptr, size, 0);
            const auto r = ::recv(sock_, buf_, sizeof buf_, 0);
            if (r <= 0) return r;
            off_ = 0, len_ = static_cast<std::size_t>(r);
        }
        const auto n = std::min(size, len_ - off_);
        std::memcpy(ptr, buf_ + off_, n);
        off_ += n;
        return static_cast<ssize_t>(n);
    }
    ssize_t write(const char* ptr, size_t size) override {
        // a reader that takes a little now and then would otherwise keep the thread for ever
        if (clock::now() > write_deadline_ || !is_writable()) return timed_out_ = true, -1;
        return ::send(sock_, ptr, size, MSG_NOSIGNAL);
    }
    void get_remote_ip_and_port(std::string& ip, int& port) const override { address_of(sock_, true, ip, port); }
    void get_local_ip_and_port(std::string& ip, int& port) const override { address_of(sock_, false, ip, port); }
    socket_t socket() const override { return sock_; }

private:
    static clock::duration seconds(double s) { return std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(s)); }
    socket_t sock_;
    guarded_server::limits limits_;
    clock::time_point deadline_ = clock::now(), write_deadline_ = clock::now();
    char buf_[4096];
    std::size_t off_ = 0, len_ = 0;
    bool timed_out_ = false;
};

}  // namespace

guarded_server::guarded_server(const limits& l) : limits_(l) {
    new_task_queue = [] { return new thread_per_connection; };
    set_socket_options([](socket_t sock) {
        int yes = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    // a request that could not be read whole leaves the connection mid-stream: its next bytes
    // would be read as a request of their own
    set_logger([](const httplib::Request&, const httplib::Response& res) {
        if (res.status == 400 || res.status == 413 || res.status == 414) close_after_response();
    });
    // its response is being written: from here a slow reader's connection may be closed for room
    set_post_routing_handler([](const httplib::Request&, httplib::Response&) {
        if (mark_busy) (*mark_busy)(false);
    });
}

guarded_server::~guarded_server() = default;

void guarded_server::close_after_response() { closing_after_response = true; }

void guarded_server::handling() {
    if (mark_busy) (*mark_busy)(true);
}

bool guarded_server::admit(std::list<connection>::iterator& self, socket_t sock) {
    std::lock_guard lk(m_);
    if (open_.size() >= limits_.max_connections) {
        auto oldest = open_.end();
        for (auto it = open_.begin(); it != open_.end(); ++it)
            if (!it->busy && (oldest == open_.end() || it->waiting_since < oldest->waiting_since)) oldest = it;
        if (oldest == open_.end()) {
            if (on_shed_) on_shed_(false);
            return false;
        }
        // its thread sees the connection end and removes it; until then it is not counted
        ::shutdown(oldest->sock, SHUT_RDWR);
        oldest->evicted = true;
        evicting_.splice(evicting_.end(), open_, oldest);
        if (on_shed_) on_shed_(true);
    }
    self = open_.insert(open_.end(), connection{sock, false, false, clock::now()});
    return true;
}

void guarded_server::set_busy(std::list<connection>::iterator self, bool busy) {
    std::lock_guard lk(m_);
    self->busy = busy;
    if (!busy) self->waiting_since = clock::now();
}

bool guarded_server::process_and_close_socket(socket_t sock) {
    std::list<connection>::iterator self;
    if (!admit(self, sock)) {
        constexpr const char refusal[] = "HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
        ::send(sock, refusal, sizeof refusal - 1, MSG_NOSIGNAL | MSG_DONTWAIT);
        ::shutdown(sock, SHUT_RDWR), ::close(sock);
        return false;
    }
    deadline_stream strm(sock, limits_);
    std::function<void(bool)> busy = [&](bool b) { set_busy(self, b); };
    mark_busy = &busy;
    bool ok = true;
    for (std::size_t n = 0; n < requests_per_connection; ++n) {
        if (!strm.wait_for_request([this] { return svr_sock_ != INVALID_SOCKET; })) break;
        strm.start_request();
        bool closed = false;
        closing_after_response = false;
        ok = process_request(strm, n + 1 == requests_per_connection, closed, [&](httplib::Request& req) {
            // HTTP/1.1: a request that declares no length has no body; httplib would read a POST's until the connection closes
            if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) req.set_header("Content-Length", "0");
        });
        set_busy(self, false);
        if (!ok || closed || closing_after_response || strm.timed_out()) break;
    }
    mark_busy = nullptr;
    {
        std::lock_guard lk(m_);
        (self->evicted ? evicting_ : open_).erase(self);
    }
    ::shutdown(sock, SHUT_RDWR), ::close(sock);
    return ok;
}

}  // namespace neuroloop::loop
