#include "page_access.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <unistd.h>

#include <algorithm>
#include <random>

#include <fmt/format.h>

namespace neuroloop::loop {

namespace {

std::string random_token() {
    std::random_device dev;  // the kernel's entropy on Linux
    std::string t;
    for (int i = 0; i < 4; ++i) t += fmt::format("{:08x}", dev());
    return t;
}

std::string bracketed(const std::string& host) { return host.find(':') == std::string::npos ? host : "[" + host + "]"; }

/// This machine's interface addresses and its name: what a browser elsewhere may call it.
std::vector<std::string> own_names() {
    std::vector<std::string> names;
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) == 0 && name[0]) names.emplace_back(name);
    ifaddrs* list = nullptr;
    if (getifaddrs(&list) != 0) return names;
    for (auto* a = list; a; a = a->ifa_next) {
        if (!a->ifa_addr) continue;
        char text[INET6_ADDRSTRLEN] = {};
        if (a->ifa_addr->sa_family == AF_INET)
            inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
        else if (a->ifa_addr->sa_family == AF_INET6)
            inet_ntop(AF_INET6, &reinterpret_cast<sockaddr_in6*>(a->ifa_addr)->sin6_addr, text, sizeof text);
        else
            continue;
        names.push_back(bracketed(text));
    }
    freeifaddrs(list);
    return names;
}

// equal in time whatever the first difference: a client learns nothing from how long a wrong token takes
bool same(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    unsigned char d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
    return d == 0;
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

}  // namespace

bool page_access::loopback(const std::string& host) {
    return host == "localhost" || host == "::1" || host.starts_with("127.");
}

page_access::page_access(const std::string& host, int port) : token_(random_token()), cookie_(fmt::format("neuroloop_{}", port)), port_(port) {
    std::vector<std::string> names = {"127.0.0.1", "localhost", "[::1]"};
    const bool wildcard = host.empty() || host == "0.0.0.0" || host == "::";
    if (wildcard) {
        for (auto& n : own_names()) names.push_back(std::move(n));
    } else {
        names.push_back(bracketed(host));  // 127.0.0.2 too: the address printed must be one it answers to
    }
    for (const auto& n : names) hosts_.push_back(fmt::format("{}:{}", lower(n), port));
    url_host_ = wildcard ? "127.0.0.1" : bracketed(host);
}

std::string page_access::set_cookie() const { return fmt::format("{}={}; Path=/; HttpOnly; SameSite=Strict", cookie_, token_); }

std::string page_access::url() const { return fmt::format("http://{}:{}/?token={}", url_host_, port_, token_); }

bool page_access::host_allowed(std::string_view host_header) const {
    const std::string h = lower(host_header);
    return std::find(hosts_.begin(), hosts_.end(), h) != hosts_.end();
}

bool page_access::origin_allowed(std::string_view origin) const {
    if (origin.empty()) return true;  // not a browser's cross-site request: browsers send Origin with every POST
    constexpr std::string_view scheme = "http://";
    return origin.starts_with(scheme) && host_allowed(origin.substr(scheme.size()));
}

bool page_access::token_matches(std::string_view cookies, std::string_view header, std::string_view param) const {
    if (same(header, token_) || same(param, token_)) return true;
    // Cookie: a=1; neuroloop_8080=TOKEN
    while (!cookies.empty()) {
        const auto semi = cookies.find(';');
        auto pair = cookies.substr(0, semi);
        cookies = semi == std::string_view::npos ? std::string_view{} : cookies.substr(semi + 1);
        while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
        const auto eq = pair.find('=');
        if (eq != std::string_view::npos && pair.substr(0, eq) == cookie_ && same(pair.substr(eq + 1), token_)) return true;
    }
    return false;
}

}  // namespace neuroloop::loop
