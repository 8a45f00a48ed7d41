#pragma once
// Text and bytes as they go into report.html: escaped markup and data: URIs.
#include <optional>
#include <string>
#include <string_view>

namespace neuroloop::io {

/// `s` safe as element text and inside a double- or single-quoted attribute.
std::string html_escape(std::string_view s);

/// A relative file path as a URL path: bytes other than letters, digits, `-._~/` percent-encoded.
std::string url_path(std::string_view path);

/// `bytes` as base64 (RFC 4648, with padding, no line breaks).
std::string base64(std::string_view bytes);

/// A data: URI of `bytes` with the given MIME type.
std::string data_uri(std::string_view mime, std::string_view bytes);

/// The whole content of a file, or nothing when it cannot be read.
std::optional<std::string> read_bytes(const std::string& path);

/// A number as a reader wants it in a table: whole numbers in full, others to 4 significant
/// digits, and no exponent below a million.
std::string readable_number(double x);

}  // namespace neuroloop::io
