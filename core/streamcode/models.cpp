// The streaming coder's models (chapters-5-9 brief sections 4.2-4.4): their alphabets and
// context counts. Every model starts uniform and adapts (core/coding's schedule, which is part
// of the format).

#include "core/streamcode/models.h"

namespace ps::streamcode {

Models::Models() {
  op.assign(kOpCount, SymbolModel(kOpCount));
  degree.assign(3, EscapeIntegerModel(16, kMaxDegree - 3));
  edge.assign(kOpCount, SymbolModel(kEdgeMiss + 1));
  cache.assign(4 * 3, SymbolModel(kCacheMiss + 1));
  next.assign(4 * 2, SymbolModel(kNextCount));
}

}  // namespace ps::streamcode
