// Who may use a served run's page: its own address as Host and Origin, and the token.
#include <gtest/gtest.h>

#include "loop/live/page_access.hpp"

namespace neuroloop::loop {

TEST(page_access, answers_to_its_own_address_only) {
    const page_access a("127.0.0.1", 8123);
    for (const char* ok : {"127.0.0.1:8123", "localhost:8123", "LOCALHOST:8123", "[::1]:8123"}) EXPECT_TRUE(a.host_allowed(ok)) << ok;
    // a DNS-rebinding page names its own host; another port is another server
    for (const char* bad : {"evil.example:8123", "127.0.0.1:8124", "127.0.0.1", "", "127.0.0.1:8123.evil.example", "localhost:8123 "})
        EXPECT_FALSE(a.host_allowed(bad)) << bad;
    EXPECT_TRUE(a.origin_allowed(""));
    EXPECT_TRUE(a.origin_allowed("http://127.0.0.1:8123"));
    for (const char* bad : {"null", "http://evil.example", "http://127.0.0.1:9999", "https://127.0.0.1:8123", "file://"})
        EXPECT_FALSE(a.origin_allowed(bad)) << bad;
}

TEST(page_access, a_named_host_is_allowed_beside_loopback) {
    const page_access a("192.0.2.7", 80);
    EXPECT_TRUE(a.host_allowed("192.0.2.7:80"));
    EXPECT_TRUE(a.host_allowed("localhost:80"));
    EXPECT_FALSE(a.host_allowed("192.0.2.8:80"));
    EXPECT_EQ(a.url().rfind("http://192.0.2.7:80/?token=", 0), 0u);
}

TEST(page_access, the_token_opens_the_api_by_header_parameter_or_its_cookie) {
    const page_access a("127.0.0.1", 8123), b("127.0.0.1", 8123);
    ASSERT_EQ(a.token().size(), 32u);
    EXPECT_NE(a.token(), b.token()) << "each server has a token of its own";
    EXPECT_TRUE(a.token_matches("", a.token(), ""));
    EXPECT_TRUE(a.token_matches("", "", a.token()));
    EXPECT_TRUE(a.token_matches("x=1; neuroloop_8123=" + a.token() + "; y=2", "", ""));
    EXPECT_FALSE(a.token_matches("neuroloop_9000=" + a.token(), "", "")) << "another port's cookie";
    EXPECT_FALSE(a.token_matches("", b.token(), b.token()));
    EXPECT_FALSE(a.token_matches("", "", ""));
    EXPECT_FALSE(a.token_matches("", a.token().substr(0, 31), ""));
    EXPECT_NE(a.set_cookie().find("HttpOnly"), std::string::npos);
    EXPECT_NE(a.set_cookie().find("SameSite=Strict"), std::string::npos);
}

}  // namespace neuroloop::loop
