// The geometry section's bytes (layout in geometry.h): a small header naming the mode and the
// quantization grid, then the coded stream. Validated before anything is trusted.

#include <cmath>
#include <cstring>

#include "core/common/error.h"
#include "core/common/input.h"
#include "core/geometry/geometry.h"

namespace ps {
namespace {

constexpr std::size_t kQuantizedHeader = 1 + 1 + 1 + 6 * 8;

// Writes `value` at `at` and advances (little-endian hosts only, as everywhere in Polystream).
template <typename T>
void put(std::uint8_t*& at, T value) {
  std::memcpy(at, &value, sizeof(T));
  at += sizeof(T);
}

}  // namespace

std::size_t geometry_header_size(CodedGeometry::Mode mode) {
  return mode == CodedGeometry::Mode::quantized ? kQuantizedHeader : 1;
}

std::vector<std::uint8_t> write_geometry_section(const CodedGeometry& coded) {
  const std::size_t header = geometry_header_size(coded.mode);
  std::vector<std::uint8_t> out(header + coded.stream.size());
  std::uint8_t* at = out.data();
  const unsigned revision = coded.mode == CodedGeometry::Mode::float64 ? 0u : coded.revision;
  put(at, static_cast<std::uint8_t>(static_cast<unsigned>(coded.mode) | revision << 4));
  if (coded.mode == CodedGeometry::Mode::quantized) {
    put(at, static_cast<std::uint8_t>(coded.quantization.bits));
    put(at, static_cast<std::uint8_t>(coded.quantization.convention));
    for (const double x : coded.quantization.min) put(at, x);
    for (const double x : coded.quantization.max) put(at, x);
  }
  if (!coded.stream.empty()) std::memcpy(out.data() + header, coded.stream.data(), coded.stream.size());
  return out;
}

CodedGeometry read_geometry_section(std::span<const std::uint8_t> bytes, const std::string& source,
                                    std::uint64_t section_offset) {
  BinaryCursor cursor(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), source,
                      section_offset);
  CodedGeometry coded;
  const std::uint64_t mode_at = cursor.offset();
  const auto mode_byte = cursor.read_le<std::uint8_t>("the geometry mode");
  const unsigned mode = mode_byte & 0x0Fu, revision = mode_byte >> 4;
  if (mode < 1 || mode > 3)
    throw Error(source, Location::byte(mode_at),
                "unknown geometry mode " + std::to_string(mode) + " (expected 1 quantized, 2 float32, 3 float64)");
  if (revision > CodedGeometry::kLatestRevision || (mode == 3 && revision != 0) ||
      (mode == 2 && revision >= CodedGeometry::kNearRevision))
    throw Error(source, Location::byte(mode_at),
                "unknown corrector contexts revision " + std::to_string(revision) + " for geometry mode " +
                    std::to_string(mode) + " (expected 0 to 3 quantized, 0 or 1 float32, 0 float64)");
  coded.mode = static_cast<CodedGeometry::Mode>(mode);
  coded.revision = static_cast<std::uint8_t>(revision);
  if (coded.mode == CodedGeometry::Mode::quantized) {
    const std::uint64_t bits_at = cursor.offset();
    const auto bits = cursor.read_le<std::uint8_t>("the quantization bits");
    if (bits < Quantization::kMinBits || bits > Quantization::kMaxBits)
      throw Error(source, Location::byte(bits_at), "quantization bits " + std::to_string(bits) + " (expected 8..24)");
    const std::uint64_t convention_at = cursor.offset();
    const auto convention = cursor.read_le<std::uint8_t>("the quantization convention");
    if (convention != 1 && convention != 2)
      throw Error(source, Location::byte(convention_at),
                  "unknown quantization convention " + std::to_string(convention) + " (expected 1 polystream, 2 draco)");
    coded.quantization.bits = bits;
    coded.quantization.convention = static_cast<QuantizationConvention>(convention);
    const std::uint64_t box_at = cursor.offset();
    for (double& x : coded.quantization.min) x = cursor.read_le<double>("the bounding box");
    for (double& x : coded.quantization.max) x = cursor.read_le<double>("the bounding box");
    for (int k = 0; k < 3; ++k) {
      const double low = coded.quantization.min[k], high = coded.quantization.max[k];
      const bool floats = coded.quantization.convention != QuantizationConvention::draco ||
                          (double(float(low)) == low && double(float(high)) == high);
      if (!std::isfinite(low) || !std::isfinite(high) || !(low <= high) || !floats ||
          !std::isfinite(high - low))
        throw Error(source, Location::byte(box_at),
                    "the bounding box must be finite with min <= max on every axis (floats for draco)");
    }
  }
  const std::size_t rest = cursor.remaining();
  const char* stream = cursor.take(rest, "the geometry stream");
  coded.stream.assign(stream, stream + rest);
  return coded;
}

}  // namespace ps
