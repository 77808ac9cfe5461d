#pragma once
// The part of a layout diagram (dissertation Figure 1.2) a view shows, and how its elements map
// to pixels: exactly core/stream's LayoutRaster rule (element e of a range [b, b + n) drawn over
// P pixels lands in pixel floor((e - b + 1/2) * P / n)), so the diagram's hover and marks agree
// with what the raster drew. Plain C++, no Qt.

#include <algorithm>
#include <cstdint>
#include <utility>

namespace ps::gui {

// Which vertex order the rows follow: the mesh's own (as stored: row v is mesh vertex v, what
// `polystream layout` draws by default) or its compact pre-order stream's (vertices renumbered
// by first use, `polystream layout --order compact`, the stream `polystream metrics` measures).
enum class LayoutOrder : std::uint8_t { stored, compact };

struct LayoutRange {
  std::uint64_t face_begin = 0, face_end = 0;      // faces [face_begin, face_end) along x
  std::uint64_t vertex_begin = 0, vertex_end = 0;  // vertices [vertex_begin, vertex_end) along y
  std::uint64_t faces() const { return face_end - face_begin; }
  std::uint64_t vertices() const { return vertex_end - vertex_begin; }
  bool operator==(const LayoutRange&) const = default;
};

// The pixel of element e (begin <= e < begin + n) over `pixels` pixels.
inline std::uint32_t layout_pixel_of(std::uint64_t e, std::uint64_t begin, std::uint64_t n, std::uint32_t pixels) {
  return static_cast<std::uint32_t>(((e - begin) * 2 + 1) * pixels / (2 * n));
}

// The elements [first, last) of [begin, begin + n) whose centres fall in pixel x (empty when
// the elements are fewer than the pixels and none lands there).
inline std::pair<std::uint64_t, std::uint64_t> layout_elements_in_pixel(std::uint64_t begin, std::uint64_t n,
                                                                        std::uint32_t pixels, std::uint32_t x) {
  // floor((2k + 1) P / 2n) == x  <=>  2xn <= (2k + 1) P < 2(x + 1)n
  const auto first_k = [&](std::uint64_t bound) -> std::uint64_t {  // smallest k with (2k+1)P >= bound
    const std::uint64_t p = pixels;
    if (bound <= p) return 0;
    return (bound - p + 2 * p - 1) / (2 * p);
  };
  const std::uint64_t lo = std::min(first_k(2 * std::uint64_t(x) * n), n);
  const std::uint64_t hi = std::min(first_k(2 * (std::uint64_t(x) + 1) * n), n);
  return {begin + lo, begin + hi};
}

}  // namespace ps::gui
