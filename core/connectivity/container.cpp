// The CodedMesh byte container (version 3, reading version 2 too); see connectivity.h for the
// layout. Each block (connectivity, geometry, attributes) has its length in the header and its
// CRC-32 after it.

#include <cstdio>
#include <cstring>

#include "core/common/crc32.h"
#include "core/common/error.h"
#include "core/common/input.h"
#include "core/connectivity/connectivity.h"

namespace ps {
namespace {

constexpr char kMagic[4] = {'P', 'S', 'C', 'M'};
constexpr std::uint16_t kVersion = 3;
constexpr std::uint8_t kKeepsOrder = 1;
constexpr std::uint8_t kFloat64 = 2;

constexpr std::size_t kHeaderFields = 48;                // version 3: the fields ...
constexpr std::size_t kHeaderSize = kHeaderFields + 4;  // ... and their CRC-32
static_assert(kHeaderSize == kCodedMeshHeaderSize);
constexpr std::size_t kCrcSize = 4;

// Writes into a buffer sized in advance (GCC 12 at -O3 warns falsely about inserting into a
// reserved vector).
class BlockWriter {
 public:
  explicit BlockWriter(std::size_t size) : out_(size) {}
  template <typename T>
  void put(T value) {
    std::memcpy(out_.data() + at_, &value, sizeof(T));  // little-endian hosts, as everywhere here
    at_ += sizeof(T);
  }
  void bytes(const void* data, std::size_t n) {
    if (n) std::memcpy(out_.data() + at_, data, n);
    at_ += n;
  }
  // The CRC-32 of everything since `from`, appended.
  void crc_since(std::size_t from) { put(crc32(std::span<const std::uint8_t>(out_.data() + from, at_ - from))); }
  // A block and the CRC-32 of its bytes.
  void block(std::span<const std::uint8_t> data) {
    const std::size_t from = at_;
    bytes(data.data(), data.size());
    crc_since(from);
  }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  std::vector<std::uint8_t> out_;
  std::size_t at_ = 0;
};

std::string hex(std::uint32_t value) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

// Checks the CRC-32 that follows `bytes` in the cursor.
void check_crc(BinaryCursor& cursor, std::span<const std::uint8_t> bytes, const std::string& what) {
  const std::uint64_t at = cursor.offset();
  const auto stored = cursor.read_le<std::uint32_t>("the CRC-32 of " + what);
  const std::uint32_t computed = crc32(bytes);
  if (!crc_matches(stored, computed))
    throw Error(cursor.name(), Location::byte(at),
                "damaged: the CRC-32 of " + what + " is " + hex(stored) + ", its bytes give " + hex(computed));
}

// The next `size` bytes (declared sizes were checked against the remaining bytes), and, from
// version 3, the CRC-32 after them.
std::vector<std::uint8_t> read_block(BinaryCursor& cursor, std::uint64_t size, const std::string& what, bool checked) {
  const auto* at = reinterpret_cast<const std::uint8_t*>(cursor.take(size, what));
  std::vector<std::uint8_t> block(at, at + size);
  if (checked) check_crc(cursor, block, what);
  return block;
}

}  // namespace

std::vector<std::uint8_t> write_coded_mesh(const CodedMesh& coded) {
  const std::vector<std::uint8_t> geometry = write_geometry_section(coded.geometry);
  BlockWriter out(kHeaderSize + coded.connectivity.size() + geometry.size() + coded.attributes.size() + 3 * kCrcSize);
  out.bytes(kMagic, 4);
  out.put(kVersion);
  out.put(static_cast<std::uint8_t>(static_cast<std::uint8_t>(coded.coder) | coded.revision << 4));
  out.put(static_cast<std::uint8_t>((coded.keeps_order ? kKeepsOrder : 0) |
                                    (coded.position_type == ScalarType::float64 ? kFloat64 : 0)));
  out.put(coded.vertex_count);
  out.put(coded.face_count);
  out.put(coded.corner_count);
  out.put(static_cast<std::uint64_t>(coded.connectivity.size()));
  out.put(static_cast<std::uint64_t>(geometry.size()));
  out.put(static_cast<std::uint64_t>(coded.attributes.size()));
  out.crc_since(0);
  out.block(coded.connectivity);
  out.block(geometry);
  out.block(coded.attributes);
  return out.take();
}

std::uint64_t coded_mesh_geometry_offset(const CodedMesh& coded) {
  return kHeaderSize + coded.connectivity.size() + kCrcSize;
}

std::uint64_t coded_mesh_attributes_offset(const CodedMesh& coded) {
  return coded_mesh_geometry_offset(coded) + write_geometry_section(coded.geometry).size() + kCrcSize;
}

CodedMesh read_coded_mesh(std::span<const std::uint8_t> bytes, const std::string& source) {
  BinaryCursor cursor(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), source);
  const char* magic = cursor.take(4, "the PSCM signature");
  if (std::memcmp(magic, kMagic, 4) != 0) throw Error(source, Location::byte(0), "not a Polystream coded mesh (expected PSCM)");
  const std::uint64_t version_at = cursor.offset();
  const auto version = cursor.read_le<std::uint16_t>("the version");
  if (version != 2 && version != kVersion)
    throw Error(source, Location::byte(version_at),
                "unsupported coded mesh version " + std::to_string(version) + " (expected 2 or 3)");
  const bool checked = version >= 3;  // CRC-32s and the attribute block
  CodedMesh coded;
  const std::uint64_t coder_at = cursor.offset();
  const auto coder = cursor.read_le<std::uint8_t>("the coder");
  coded.coder = static_cast<ConnectivityCoder>(coder & 0x0F);
  coded.revision = static_cast<std::uint8_t>(coder >> 4);
  if (connectivity_coder_name(coded.coder) == "unknown")
    throw Error(source, Location::byte(coder_at), "unknown connectivity coder " + std::to_string(coder & 0x0F));
  if (coded.revision > kLatestConnectivityRevision)
    throw Error(source, Location::byte(coder_at),
                "unknown connectivity revision " + std::to_string(coded.revision) + " (expected at most " +
                    std::to_string(kLatestConnectivityRevision) + ")");
  const std::uint64_t flags_at = cursor.offset();
  const auto flags = cursor.read_le<std::uint8_t>("the flags");
  if (flags & ~(kKeepsOrder | kFloat64)) throw Error(source, Location::byte(flags_at), "unknown flags");
  coded.keeps_order = flags & kKeepsOrder;
  coded.position_type = flags & kFloat64 ? ScalarType::float64 : ScalarType::float32;
  coded.vertex_count = cursor.read_le<std::uint32_t>("the vertex count");
  coded.face_count = cursor.read_le<std::uint32_t>("the face count");
  coded.corner_count = cursor.read_le<std::uint64_t>("the corner count");
  const std::uint64_t sizes_at = cursor.offset();
  const auto connectivity_size = cursor.read_le<std::uint64_t>("the connectivity size");
  const auto geometry_size = cursor.read_le<std::uint64_t>("the geometry size");
  const auto attributes_size = checked ? cursor.read_le<std::uint64_t>("the attributes size") : 0;
  if (checked) check_crc(cursor, bytes.first(kHeaderFields), "the header");
  // Every declared size against what follows, without overflow.
  const std::uint64_t crcs = checked ? 3 * kCrcSize : 0;
  std::uint64_t rest = cursor.remaining();
  bool fits = crcs <= rest;
  for (const std::uint64_t size : {connectivity_size, geometry_size, attributes_size})
    if (fits && size <= rest - crcs) rest -= size;
    else fits = false;
  if (!fits)
    throw Error(source, Location::byte(sizes_at),
                "truncated: the header declares " + std::to_string(connectivity_size) + " + " +
                    std::to_string(geometry_size) + " + " + std::to_string(attributes_size) + " bytes of data and " +
                    std::to_string(crcs) + " of checksums, " + std::to_string(cursor.remaining()) + " follow");
  coded.connectivity = read_block(cursor, connectivity_size, "the connectivity", checked);
  // The geometry section is parsed before its CRC-32 is checked, so that its own checks name
  // what is wrong; the CRC-32 catches damage that parses.
  const std::uint64_t geometry_at = cursor.offset();
  const auto* geometry = reinterpret_cast<const std::uint8_t*>(cursor.take(geometry_size, "the geometry"));
  coded.geometry = read_geometry_section({geometry, geometry_size}, source, geometry_at);
  if (!geometry_can_hold(coded.geometry, coded.vertex_count))
    throw Error(source, Location::byte(sizes_at + 8),
                "a geometry section of " + std::to_string(geometry_size) + " bytes cannot hold " +
                    std::to_string(coded.vertex_count) + " vertices");
  if (checked) check_crc(cursor, {geometry, geometry_size}, "the geometry");
  if (checked) coded.attributes = read_block(cursor, attributes_size, "the attributes", checked);
  if (cursor.remaining() != 0)
    throw Error(source, Location::byte(cursor.offset()), std::to_string(cursor.remaining()) + " bytes after the last block");
  return coded;
}

}  // namespace ps
