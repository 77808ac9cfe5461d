#pragma once
// Adaptive binary model that learns after every bit (dissertation section 2.2: the adaptive
// arithmetic coder of Witten, Neal and Cleary updates its counts with each symbol).
//
// BitModel recomputes its probability periodically (FastAC's schedule: after 4 bits, then in
// cycles growing to 64), which is fast on long sequences but slow to learn in the hundreds of
// sparsely used contexts of the connectivity coders on meshes of a few thousand vertices. This
// model recomputes after every bit and forgets faster:
//  - counts start at one 0 and one 1; a coded bit adds `increment` to its count (so the
//    uniform start weighs as much as 1 / increment observed bits);
//  - when the total passes `limit`, both counts are halved (rounding up): the model tracks a
//    drifting source over the last limit / increment bits or so;
//  - the probability of a 0 is zero_count / total with 15-bit precision, clamped to
//    [2^-15, 1 - 2^-15], so both bits always remain codable.
// Increment and limit are part of the bitstream format of whoever uses the model.

#include <algorithm>
#include <cstdint>

#include "core/coding/range_coder.h"

namespace ps {

class FastBitModel {
 public:
  // increment in [1, 64], limit in [4 increment, 2^15]; misuse otherwise.
  explicit FastBitModel(std::uint32_t increment = 4, std::uint32_t limit = 256)
      : increment_(static_cast<std::uint16_t>(increment)), limit_(static_cast<std::uint16_t>(limit)) {
    if (increment < 1 || increment > 64 || limit < 4 * increment || limit > (1u << 15))
      range_coder::misuse("fast bit model: increment or limit out of range");
    reset();
  }
  void reset() {
    zero_count_ = 1;
    bit_count_ = 2;
    zero_probability_ = 1u << (kPrecisionBits - 1);
    seen_ = 0;
  }
  // Bits coded so far, saturating at 2^16 - 1 (callers choose between contexts by it).
  std::uint32_t seen() const { return seen_; }
  double probability_of_zero() const { return static_cast<double>(zero_probability_) / (1u << kPrecisionBits); }

  // Learns a bit coded elsewhere (another context's model coded it).
  void observe(bool bit) { count(bit); }

  void encode(RangeEncoder& encoder, bool bit) {
    encoder.encode_binary(zero_probability_, bit);
    count(bit);
  }
  bool decode(RangeDecoder& decoder) {
    const bool bit = decoder.decode_binary(zero_probability_);
    count(bit);
    return bit;
  }

 private:
  static constexpr unsigned kPrecisionBits = 15;
  void count(bool bit) {
    if (seen_ < 0xFFFFu) ++seen_;
    if (!bit) zero_count_ += increment_;
    bit_count_ += increment_;
    if (bit_count_ > limit_) {
      bit_count_ = (bit_count_ + 1) >> 1;
      zero_count_ = (zero_count_ + 1) >> 1;
      if (zero_count_ == bit_count_) ++bit_count_;  // keep a count for the 1 bit
    }
    // bit_count <= 2^15 + 64: the product stays below 2^31.
    const std::uint32_t probability = (zero_count_ << kPrecisionBits) / bit_count_;
    zero_probability_ = std::clamp<std::uint32_t>(probability, 1, (1u << kPrecisionBits) - 1);
  }
  std::uint16_t increment_, limit_;
  std::uint16_t seen_ = 0;
  std::uint32_t zero_probability_ = 0;  // of 2^15
  std::uint32_t zero_count_ = 0;
  std::uint32_t bit_count_ = 0;
};

}  // namespace ps
