#pragma once
// CRC-32 (the IEEE 802.3 polynomial, as zlib, PNG and gzip compute it): the checksum the
// coded mesh container keeps for its header and each of its blocks, so that damage is named
// as damage before any decoder sees the bytes.

#include <cstdint>
#include <span>

namespace ps {

// The CRC-32 of `bytes`, continuing from `crc` (0 to start): crc32(b, crc32(a)) == crc32(a + b).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

// Whether a stored CRC-32 matches the computed one: every reader compares through this. The
// libFuzzer build (preset fuzz) accepts any value, so that mutated files reach the decoders
// behind the checksums instead of all stopping at the first CRC.
inline bool crc_matches(std::uint32_t stored, std::uint32_t computed) {
#ifdef POLYSTREAM_FUZZING_ACCEPTS_ANY_CRC
  (void)stored;
  (void)computed;
  return true;
#else
  return stored == computed;
#endif
}

}  // namespace ps
