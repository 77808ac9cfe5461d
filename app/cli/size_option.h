#pragma once
// "WxH" image sizes, as `layout --size` and `polystream-gui --size` take them.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace ps::cli {
struct ImageSize {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};
// Throws ps::Error naming the text when it is not WxH with 1 <= W, H <= 16384.
ImageSize parse_image_size(const std::string& text);

// "B:E" element ranges [B, E) for `layout --faces/--vertices` (zooming); E may be omitted ("B:")
// to mean the end of the stream. Throws ps::Error naming the option and the text.
struct ElementRange {
  std::uint64_t begin = 0;
  std::optional<std::uint64_t> end;
};
ElementRange parse_element_range(const std::string& option, const std::string& text);

// "64M", "1G", "500000", "512K": bytes (K, M, G are powers of 1024), as --memory takes them
// (reorder --out-of-core, encode --coder stream --out-of-core). Throws ps::Error naming the text.
std::size_t parse_memory_size(const std::string& text);
}  // namespace ps::cli
