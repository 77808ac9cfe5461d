#pragma once
// Adaptive binary model for the range coder (dissertation section 2.2: an adaptive arithmetic
// coder; e.g. the face/hole and new/old position flags of section 4.2).
//
// Adaptation schedule (part of the bitstream format): counts start at one 0 and one 1; every
// coded bit is counted; the probability of a 0 is recomputed from the counts periodically,
// first after 4 bits, then after cycles growing by 5/4 up to 64 bits; at a recomputation, when
// more than 2^13 bits are counted both counts are halved. The probability has 15-bit precision
// and stays in [2^-15, 1 - 2^-15], so both bits always remain codable.

#include <cstdint>

#include "core/coding/range_coder.h"

namespace ps {

class BitModel {
 public:
  BitModel() { reset(); }

  void reset();

  // The probability the model currently gives a 0 bit.
  double probability_of_zero() const {
    return static_cast<double>(zero_probability_) / (1u << kPrecisionBits);
  }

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
  static constexpr std::uint32_t kHalveAbove = 1u << 13;
  static constexpr std::uint32_t kMaxCycle = 64;

  void count(bool bit) {
    zero_count_ += bit ? 0u : 1u;
    ++bit_count_;
    if (--until_update_ == 0) update();
  }
  void update();

  std::uint32_t zero_probability_ = 0;  // of 2^15
  std::uint32_t zero_count_ = 0;
  std::uint32_t bit_count_ = 0;
  std::uint32_t cycle_ = 0;
  std::uint32_t until_update_ = 0;
};

}  // namespace ps
