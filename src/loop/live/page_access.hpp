#pragma once
// Who may use a served run: the owner, who holds the token printed with the page's address (as
// Jupyter prints its own), through a page at that address. A request is the owner's when its
// Host names the served address (a foreign name is a DNS-rebinding page), its Origin, when it
// has one, is that same address (another site's page, or a form's "null", is not), and it
// carries the token as a cookie, a header or a query parameter. The page's static files need
// only the address: they hold nothing, and the page they make asks for its token.
#include <string>
#include <string_view>
#include <vector>

namespace neuroloop::loop {

class page_access {
public:
    /// For a server bound to `host` (a wildcard address allows this machine's own names and
    /// addresses) on `port`, with a fresh random token.
    page_access(const std::string& host, int port);

    const std::string& token() const { return token_; }
    /// A Set-Cookie value for the token: sent back to this address only, never to JavaScript.
    /// The cookie is named for the port, since browsers share a host's cookies among its ports.
    std::string set_cookie() const;
    /// The address to print: the page, with the token that opens it.
    std::string url() const;

    /// Whether a request's Host header names this server.
    bool host_allowed(std::string_view host_header) const;
    /// Whether a request's Origin header (empty: none sent) is this server's own page.
    bool origin_allowed(std::string_view origin_header) const;
    /// Whether one of the request's credentials is the token.
    bool token_matches(std::string_view cookie_header, std::string_view token_header, std::string_view token_param) const;

    /// Whether `host` is a loopback address or name.
    static bool loopback(const std::string& host);

private:
    std::string token_, cookie_, url_host_;
    int port_;
    std::vector<std::string> hosts_;  ///< the Host values this server answers to, each with its port
};

}  // namespace neuroloop::loop
