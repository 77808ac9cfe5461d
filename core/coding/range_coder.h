#pragma once
// The arithmetic (range) coder under every Polystream connectivity and geometry coder
// (dissertation section 2.2; Isenburg's coders used an adaptive arithmetic coder).
//
// Design: the 32-bit multiplicative range coder with carry propagation into the bytes already
// written, as described by Amir Said ("Introduction to arithmetic coding - theory and
// practice", HP Labs report HPL-2004-76, and his FastAC code that Isenburg's own coders use),
// which descends from Subbotin's and Schindler's byte-oriented range coders. The state is a
// 32-bit interval [base, base + length); coding a symbol of probability p shrinks length to
// about p * length; whenever length drops below 2^24 the top byte of base is final (up to a
// carry) and is shifted out. Only 32-bit unsigned integer arithmetic (multiplications,
// shifts, divisions) is used, so the bitstream is identical on every platform and compiler.
//
// Stream layout: the bytes finish() returns, nothing else (no header, no length). The
// container must delimit the stream. finish() writes two final bytes chosen so that the decoder
// decodes correctly whatever it reads after them; a RangeDecoder given exactly the stream
// reads zeros for the two bytes past its end and calls that clean.
//
// Hostile input: a RangeDecoder never reads outside its span; bytes past the end read as zero
// (deterministic) and are counted, so callers can turn a truncated stream into a ps::Error
// with require_intact(). Its invariant value < length holds whatever the bytes are, so every
// model decodes an in-range, enabled symbol from any input.

#include <cassert>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ps {

class SymbolModel;
class BitModel;

namespace range_coder {
// Renormalise when the interval is shorter than this: its top byte is then settled.
inline constexpr std::uint32_t kMinLength = 1u << 24;
inline constexpr std::uint32_t kMaxLength = 0xFFFFFFFFu;
// The bytes finish() writes after the last renormalisation.
inline constexpr std::uint32_t kFlushBytes = 2;

// Misuse by the calling coder (a symbol outside its alphabet, a disabled symbol, a value above
// its range, a bad model parameter) throws std::logic_error("entropy coding: WHAT"), in every
// build: it would otherwise corrupt the stream or memory silently. Never caused by input bytes.
[[noreturn]] void misuse(const char* what);
}  // namespace range_coder

class RangeEncoder {
 public:
  // Appends the stream to `out` (which may already hold a header); finish() returns it.
  explicit RangeEncoder(std::vector<std::uint8_t> out = {});

  // `bit_count` raw bits (0..32) of `value`, which must be below 2^bit_count. Misuse (see
  // range_coder::misuse) throws std::logic_error, here and in every model's encode().
  void encode_bits(std::uint32_t value, unsigned bit_count);
  // `value` in [0, max], each value equally likely: about log2(max + 1) bits; max == 0 costs
  // nothing. Any max up to 2^32 - 1.
  void encode_uniform(std::uint32_t value, std::uint32_t max);

  // Information spent so far, in bits: the bytes shifted out plus the part of the 32-bit
  // register already used, 8 * bytes + 32 - log2(length). Fractional, monotone; the difference
  // of two readings is what the symbols between them cost. For traces, not for the bitstream.
  double bits_spent() const;
  // Stream bytes shifted out so far (not counting a prefix given to the constructor).
  std::size_t bytes_written() const { return out_.size() - start_; }

  // Writes the final bytes and returns the buffer (prefix + stream). The encoder is spent.
  std::vector<std::uint8_t> finish();

 private:
  friend class SymbolModel;
  friend class BitModel;
  friend class FastBitModel;
  friend class ContextMixingModel;

  // One bit whose 0 has probability zero_probability / 2^15 (the binary models' shared step).
  void encode_binary(std::uint32_t zero_probability, bool bit) {
    const std::uint32_t split = zero_probability * (length_ >> 15);
    if (bit)
      advance(split, length_ - split);
    else
      advance(0, split);
  }
  // Moves to the sub-interval [base + low, base + low + new_length) and renormalises.
  void advance(std::uint32_t low, std::uint32_t new_length) {
    assert(new_length > 0);
    base_ += low;
    if (base_ < low) propagate_carry();  // the 32-bit register overflowed
    length_ = new_length;
    if (length_ < range_coder::kMinLength) renormalise();
  }
  void renormalise() {
    // Locals: byte stores may alias the members, which would force reloads in the loop.
    std::uint32_t base = base_;
    std::uint32_t length = length_;
    do {
      out_.push_back(static_cast<std::uint8_t>(base >> 24));
      base <<= 8;
      length <<= 8;
    } while (length < range_coder::kMinLength);
    base_ = base;
    length_ = length;
  }
  void propagate_carry();
  // `value` in [0, max] with max < 2^16, uniformly.
  void encode_small_uniform(std::uint32_t value, std::uint32_t max);

  std::vector<std::uint8_t> out_;
  std::size_t start_ = 0;  // where this stream begins in out_
  std::uint32_t base_ = 0;
  std::uint32_t length_ = range_coder::kMaxLength;
  bool finished_ = false;
};

class RangeDecoder {
 public:
  // Decodes the stream `bytes` (exactly what finish() returned after any prefix). The bytes
  // must outlive the decoder.
  explicit RangeDecoder(std::span<const std::uint8_t> bytes);

  std::uint32_t decode_bits(unsigned bit_count);
  std::uint32_t decode_uniform(std::uint32_t max);

  // True when decoding needed bytes the stream does not have (beyond the two final bytes'
  // implicit tail): the input was truncated, or more symbols were decoded than were encoded.
  bool overrun() const { return past_end_ > range_coder::kFlushBytes; }
  // How many bytes were invented (as zeros) beyond the end of the stream and its tail. Once
  // real bytes run out the decoding diverges, so this is not the number of bytes missing.
  std::uint64_t overrun_bytes() const { return overrun() ? past_end_ - range_coder::kFlushBytes : 0; }
  // True when the first four bytes are a value no encoder can produce (0xFFFFFFFF).
  bool bad_start() const { return bad_start_; }
  // No overrun and no impossible start: what was decoded so far came from real stream bytes.
  bool intact() const { return !overrun() && !bad_start_; }
  // After decoding every symbol of a stream: true when exactly all its bytes were used (a
  // stream with trailing bytes the encoder did not write, or one cut short, gives false).
  bool consumed_exactly() const { return !bad_start_ && past_end_ == range_coder::kFlushBytes; }
  // The encoder's bits_spent() at the same point of the stream, exactly (same integers), so a
  // decoding trace can show what each step cost.
  double bits_spent() const;
  // Stream bytes read so far (at most the span size).
  std::size_t bytes_read() const { return position_; }

  // Throws ps::Error unless intact(); callers name the stream (e.g. "connectivity labels") and
  // where it starts in the file. Messages: at byte stream_offset + size, "<what>: the
  // arithmetic-coded stream of N bytes ended K bytes too early (truncated or damaged input)";
  // at byte stream_offset, "<what>: not an arithmetic-coded stream (it starts with bytes ff ff
  // ff ff)". Call it after decoding, before trusting the result.
  void require_intact(const std::string& file, std::uint64_t stream_offset, std::string_view what) const;

 private:
  friend class SymbolModel;
  friend class BitModel;
  friend class FastBitModel;
  friend class ContextMixingModel;

  // The decoding side of RangeEncoder::encode_binary.
  bool decode_binary(std::uint32_t zero_probability) {
    const std::uint32_t split = zero_probability * (length_ >> 15);
    const bool bit = value_ >= split;
    if (bit)
      advance(split, length_ - split);
    else
      advance(0, split);
    return bit;
  }

  std::uint8_t next_byte() {
    if (position_ < bytes_.size()) [[likely]]
      return bytes_[position_++];
    ++past_end_;
    return 0;
  }
  void advance(std::uint32_t low, std::uint32_t new_length) {
    value_ -= low;
    length_ = new_length;
    while (length_ < range_coder::kMinLength) {
      value_ = (value_ << 8) | next_byte();
      length_ <<= 8;
    }
  }
  std::uint32_t decode_small_uniform(std::uint32_t max);

  std::span<const std::uint8_t> bytes_;
  std::size_t position_ = 0;
  std::uint64_t past_end_ = 0;
  std::uint32_t value_ = 0;  // code - base; always < length_
  std::uint32_t length_ = range_coder::kMaxLength;
  bool bad_start_ = false;
};

}  // namespace ps
