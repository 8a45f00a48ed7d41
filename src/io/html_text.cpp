#include "html_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <openssl/evp.h>

namespace neuroloop::io {

std::string html_escape(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string url_path(std::string_view path) {
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') out += static_cast<char>(c);
        else out += fmt::format("%{:02X}", c);
    }
    return out;
}

std::string base64(std::string_view bytes) {
    std::string out(4 * ((bytes.size() + 2) / 3), '\0');
    // EVP_EncodeBlock takes an int length: a video of gigabytes goes in slices of whole triples
    constexpr std::size_t slice = std::size_t{3} << 24;
    std::size_t written = 0;
    for (std::size_t at = 0; at < bytes.size(); at += slice) {
        const std::size_t n = std::min(slice, bytes.size() - at);
        written += static_cast<std::size_t>(EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data() + written),
                                                            reinterpret_cast<const unsigned char*>(bytes.data() + at), static_cast<int>(n)));
    }
    out.resize(written);
    return out;
}

std::string data_uri(std::string_view mime, std::string_view bytes) { return fmt::format("data:{};base64,{}", mime, base64(bytes)); }

std::optional<std::string> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const auto size = in.tellg();
    if (!in || size < 0) return std::nullopt;  // (a directory opens, but has no size)
    std::string s(static_cast<std::size_t>(size), '\0');
    in.seekg(0);
    if (!in.read(s.data(), static_cast<std::streamsize>(s.size()))) return std::nullopt;
    return s;
}

std::string readable_number(double x) {
    if (!std::isfinite(x)) return fmt::format("{}", x);
    if (x == std::round(x) && std::fabs(x) < 1e15) return fmt::format("{:.0f}", x);
    if (std::fabs(x) >= 1000 && std::fabs(x) < 1e6) return fmt::format("{:.1f}", x);
    return fmt::format("{:.4g}", x);
}

}  // namespace neuroloop::io
