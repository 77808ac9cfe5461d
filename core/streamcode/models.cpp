// The streaming coder's models (chapters-5-9 brief sections 4.2-4.4): their alphabets and
// context counts. Every model starts uniform and adapts (core/coding's schedule, which is part
// of the format).

#include "core/streamcode/models.h"

#include <algorithm>

namespace ps::streamcode {

Models::Models() {
  degree.assign(3, EscapeIntegerModel(16, kMaxDegree - 3));
  cache.assign(4 * 3, SymbolModel(kCacheMiss + 1));
  next.assign(4 * 2, SymbolModel(kNextCount));
}

namespace {
unsigned width_of(std::uint32_t value) { return value == 0 ? 0 : 32 - static_cast<unsigned>(__builtin_clz(value)); }
}  // namespace

void encode_active_index(RangeEncoder& encoder, Models& models, std::uint32_t index, std::uint32_t count) {
  const std::uint32_t d = count - 1 - index;
  const unsigned w = width_of(d);
  models.index_model().encode(encoder, w);
  models.previous_index_width = w;
  if (w < 2) return;
  const std::uint32_t base = 1u << (w - 1);
  encoder.encode_uniform(d - base, std::min(base - 1, count - 1 - base));
}

std::uint32_t decode_active_index(RangeDecoder& decoder, Models& models, std::uint32_t count) {
  const unsigned w = models.index_model().decode(decoder);
  if (w > width_of(count - 1)) return kNone;
  models.previous_index_width = w;
  std::uint32_t d = w;  // 0 or 1
  if (w >= 2) {
    const std::uint32_t base = 1u << (w - 1);
    d = base + decoder.decode_uniform(std::min(base - 1, count - 1 - base));
  }
  return count - 1 - d;
}

}  // namespace ps::streamcode
