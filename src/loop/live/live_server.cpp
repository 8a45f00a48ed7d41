// Routes of the live page. A client is a page, named by the random id it sends with every
// request; one unseen for client_timeout_s is gone. The server counts, per client, the
// snapshots published between two it took: those it dropped. Who may ask is page_access's
// rule, applied to every request before its route; guarded_server keeps slow clients from
// holding connections.
#include "neuroloop/loop/live_server.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "browser_cameras.hpp"
#include "guarded_server.hpp"
#include "live_page.hpp"
#include "page_access.hpp"

namespace neuroloop::loop {

namespace {
using clock_type = std::chrono::steady_clock;
constexpr double client_timeout_s = 3;
constexpr const char* token_header = "X-NeuroLoop-Token";

/// A query parameter's number, or `fallback` when it is missing, not a number or not finite.
double number(const httplib::Request& req, const char* key, double fallback) {
    try {
        const double x = req.has_param(key) ? std::stod(req.get_param_value(key)) : fallback;
        return std::isfinite(x) ? x : fallback;
    } catch (const std::exception&) {
        return fallback;
    }
}

bool valid_client_id(const std::string& id) {
    return !id.empty() && id.size() <= 32 && id.find_first_not_of("0123456789abcdefghijklmnopqrstuvwxyz") == std::string::npos;
}
}  // namespace

struct live_server::impl {
    live_view& view;
    std::string host;
    int port = 0;
    guarded_server svr{guarded_server::limits{}};
    std::optional<page_access> access;  ///< once the port is known
    std::thread thread;

    struct client {
        clock_type::time_point seen;
        std::uint64_t seq = 0;  ///< the last snapshot it took
    };
    std::mutex clients_m;
    std::map<std::string, client> clients;

    impl(live_view& v, std::string h) : view(v), host(std::move(h)) {}

    /// Registers or refreshes the request's client; false when it is new and the page is full.
    bool admit(const httplib::Request& req, std::string* id_out = nullptr, bool page = false);
    /// Refuses a request from anyone but the owner's page (page_access.hpp).
    httplib::Server::HandlerResponse screen(const httplib::Request& req, httplib::Response& res);
    void routes();
};

httplib::Server::HandlerResponse live_server::impl::screen(const httplib::Request& req, httplib::Response& res) {
    const auto refuse = [&](const std::string& why) {
        view.note_forbidden();
        res.status = 403;
        res.set_content(why + "\n", "text/plain");
        // its body, if it sent one, is left unread: the connection cannot carry another request
        guarded_server::close_after_response();
        return httplib::Server::HandlerResponse::Handled;
    };
    if (!access->host_allowed(req.get_header_value("Host"))) return refuse("this server answers to its own address only");
    if (!access->origin_allowed(req.get_header_value("Origin"))) return refuse("requests from other sites' pages are refused");
    const bool api = req.path.starts_with("/api/");
    if (api && !access->token_matches(req.get_header_value("Cookie"), req.get_header_value(token_header), req.get_param_value("token")))
        return refuse("this run's page needs its token: open the address the run printed");
    // before any body is read: only the API takes one, plain (httplib would read a chunked or
    // compressed body, of any size once decompressed, before finding no route for it)
    if (req.method != "GET" && !(req.method == "POST" && api)) return refuse("only GET, and POST to the page's API");
    if (req.has_header("Transfer-Encoding") || req.has_header("Content-Encoding")) return refuse("bodies are sent plain, with a Content-Length");
    guarded_server::handling();
    return httplib::Server::HandlerResponse::Unhandled;
}

bool live_server::impl::admit(const httplib::Request& req, std::string* id_out, bool page) {
    const auto now = clock_type::now();
    std::lock_guard lk(clients_m);
    std::erase_if(clients, [&](const auto& c) { return std::chrono::duration<double>(now - c.second.seen).count() > client_timeout_s; });
    if (page) return clients.size() < max_clients;  // the page itself registers with its first request
    const std::string id = req.get_param_value("client");
    if (!valid_client_id(id)) return false;
    auto it = clients.find(id);
    if (it == clients.end()) {
        if (clients.size() >= max_clients) return false;
        it = clients.emplace(id, client{now, 0}).first;
    }
    it->second.seen = now;
    view.note_clients(clients.size());
    view.note_client();
    if (id_out) *id_out = id;
    return true;
}

void live_server::impl::routes() {
    const auto refuse = [](httplib::Response& res) {
        res.status = 503;
        res.set_content(fmt::format("at most {} pages at once, each with its client id\n", max_clients), "text/plain");
    };
    for (const auto& a : live_page::assets()) {
        // the route is a regular expression: its dots must match only dots
        std::string route;
        for (char c : a.path) route += c == '.' ? std::string("\\.") : std::string(1, c);
        svr.Get(route, [this, a, refuse](const httplib::Request& req, httplib::Response& res) {
            if (a.path == "/" && !admit(req, nullptr, true)) return refuse(res);
            // the address the run printed carries the token: the page keeps it as a cookie
            if (a.path == "/" && access->token_matches("", "", req.get_param_value("token"))) res.set_header("Set-Cookie", access->set_cookie());
            res.set_header("Cache-Control", "no-store");
            res.set_content(a.body.data(), a.body.size(), std::string(a.type).c_str());
        });
    }
    svr.Get("/api/info", [this, refuse](const httplib::Request& req, httplib::Response& res) {
        if (!admit(req)) return refuse(res);
        res.set_content(view.info_json(), "application/json");
    });
    svr.Get("/api/state", [this, refuse](const httplib::Request& req, httplib::Response& res) {
        std::string id;
        if (!admit(req, &id)) return refuse(res);
        std::uint64_t seq = 0;
        const double events_after = std::clamp(number(req, "events_after", -1), -1.0, 9.0e18);  // a cast beyond int64 is undefined
        res.set_content(view.state_json(number(req, "spikes_after", -1), static_cast<std::int64_t>(events_after), seq), "application/json");
        std::lock_guard lk(clients_m);
        if (auto it = clients.find(id); it != clients.end()) {
            if (it->second.seq && seq > it->second.seq + 1) view.note_dropped(seq - it->second.seq - 1);
            it->second.seq = std::max(it->second.seq, seq);
        }
    });
    // a numbered pane's JPEG or sound's WAV: 404 for a number the view has none for
    const auto numbered = [this, refuse](const char* pattern, const char* type, auto fetch) {
        svr.Get(pattern, [this, refuse, type, fetch](const httplib::Request& req, httplib::Response& res) {
            if (!admit(req)) return refuse(res);
            const auto body = fetch(std::stoul(req.matches[1].str()));
            if (!body) {
                res.status = 404;
                return;
            }
            res.set_header("Cache-Control", "no-store");
            res.set_content(*body, type);
        });
    };
    numbered(R"(/api/pane/(\d{1,3})\.jpg)", "image/jpeg", [this](std::size_t i) { return view.pane_jpeg(i); });
    numbered(R"(/api/sound/(\d{1,3})\.wav)", "audio/wav", [this](std::size_t i) { return view.sound_wav(i); });
    const auto control = [this, refuse](const char* path, auto action) {
        svr.Post(path, [this, refuse, action](const httplib::Request& req, httplib::Response& res) {
            if (!admit(req)) return refuse(res);
            action(req);
            res.set_content("{}", "application/json");
        });
    };
    control("/api/pause", [this](const httplib::Request&) { view.pause(); });
    control("/api/resume", [this](const httplib::Request&) { view.resume(); });
    control("/api/step", [this](const httplib::Request&) { view.step_once(); });
    control("/api/stop", [this](const httplib::Request&) { view.stop(); });
    control("/api/realtime", [this](const httplib::Request& req) { view.set_realtime(req.get_param_value("on") == "1"); });
    // a frame of a browser's camera: the JPEG is the body, the page's time stamp of it `t`
    svr.Post(R"(/api/camera/([A-Za-z0-9_.-]{1,64}))", [this, refuse](const httplib::Request& req, httplib::Response& res) {
        std::string id;
        if (!admit(req, &id)) return refuse(res);
        switch (view.cameras().post(req.matches[1].str(), id, req.body, number(req, "t", -1), number(req, "captured", 0))) {
            case browser_cameras::result::accepted: res.set_content("{\"frame\": \"accepted\"}", "application/json"); return;
            case browser_cameras::result::dropped: res.status = 422, res.set_content("{\"frame\": \"dropped\"}", "application/json"); return;
            case browser_cameras::result::busy: res.status = 409, res.set_content("{\"frame\": \"another page drives this camera\"}", "application/json"); return;
            case browser_cameras::result::unknown: res.status = 404; return;
        }
    });
    svr.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
        // a body over the limit is refused before any route sees it: its camera counts it
        if (res.status == 413 && req.path.starts_with("/api/camera/")) view.cameras().note_too_large(req.path.substr(std::strlen("/api/camera/")));
        if (res.body.empty()) res.set_content(fmt::format("{}\n", res.status == 404 ? "not found" : res.status == 413 ? "too large" : "error"), "text/plain");
    });
}

live_server::live_server(live_view& view, const std::string& host, int port) : impl_(std::make_unique<impl>(view, host)) {
    auto& s = impl_->svr;
    s.set_payload_max_length(sense::frame_inbox::max_bytes);
    s.on_shed([&view](bool evicted) { view.note_shed(evicted); });
    s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) { return impl_->screen(req, res); });
    impl_->routes();
    errno = 0;
    impl_->port = port == 0 ? s.bind_to_any_port(host) : (s.bind_to_port(host, port) ? port : -1);
    if (impl_->port <= 0)
        throw core::input_error({"--serve"}, fmt::format("cannot listen on {}:{}{}", host, port, errno ? fmt::format(" ({})", std::strerror(errno)) : ""),
                                "a free port on an address of this machine");
    impl_->access.emplace(host, impl_->port);
    impl_->thread = std::thread([this] { impl_->svr.listen_after_bind(); });
    // stop() does nothing to a server not yet listening, whose thread would then never end
    for (int i = 0; i < 2000 && !s.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

live_server::~live_server() {
    impl_->svr.stop();
    if (impl_->thread.joinable()) impl_->thread.join();
}

int live_server::port() const { return impl_->port; }
const std::string& live_server::host() const { return impl_->host; }
std::string live_server::url() const { return impl_->access->url(); }

bool loopback_address(const std::string& host) { return page_access::loopback(host); }

std::pair<std::string, int> parse_serve_address(const std::string& text, const core::source_loc& loc) {
    const auto colon = text.rfind(':');
    std::string host = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
    const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
    // [::1]:8080 names an IPv6 host
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    const bool digits = !port.empty() && port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stoi(port) > 65535 || host.empty())
        throw core::input_error(loc, fmt::format("'{}' is not an address to serve on", text), "[HOST:]PORT with a port in 0..65535 (0: any free port)");
    return {host, std::stoi(port)};
}

}  // namespace neuroloop::loop
