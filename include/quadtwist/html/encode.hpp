// Compact embedding of numeric series in report.html (docs/report-html.md#data): float32
// little-endian bytes, base64-encoded, decoded in the page into a Float32Array.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace quadtwist::html {

/// RFC 4648 base64 (with '=' padding) of raw bytes.
std::string base64_encode(std::string_view bytes);
/// The inverse of base64_encode; throws std::invalid_argument on a character outside the
/// alphabet or a length that is not a multiple of 4.
std::string base64_decode(std::string_view text);

/// Each value rounded to float32 (7 significant digits), little-endian, base64. NaN (an empty
/// CSV cell) stays NaN: the page draws a gap.
std::string encode_float32(const std::vector<double>& values);
/// The inverse of encode_float32 (values come back as the float32 they were rounded to).
std::vector<float> decode_float32(std::string_view text);

}  // namespace quadtwist::html
