// SMB writer (dissertation chapter 9; SM library smwriter_smb.cpp), little-endian, with
// Polystream's polygon records (stream.h). Blocks of 32 records are assembled in memory and
// written whole.

#include <cmath>
#include <cstring>
#include <limits>

#include "core/common/error.h"
#include "core/stream/folding_writer.h"

namespace ps::stream_detail {
namespace {

class SmbWriter final : public FoldingWriter {
 public:
  using FoldingWriter::FoldingWriter;

  std::vector<std::string> warnings() const override {
    std::vector<std::string> result;
    if (rounded_ > 0)
      result.push_back(std::to_string(rounded_) +
                       " coordinates were rounded to float32 (SMB stores positions as float32)");
    if (dropped_finalizations_ > 0)
      result.push_back(std::to_string(dropped_finalizations_) +
                       " finalizations that do not follow a face using the vertex were dropped (SMB has no "
                       "explicit finalization; those vertices stay alive to the end of the file)");
    if (dropped_comments_ > 0)
      result.push_back(std::to_string(dropped_comments_) + " comments between elements were dropped (SMB stores "
                                                           "comments only in its header)");
    return result;
  }

 private:
  // `size` more bytes at the end of `bytes`, to fill in place (a record is one size change, not
  // one append per value: this is the streaming decoder's output path).
  static char* grow(std::string& bytes, std::size_t size) {
    const std::size_t at = bytes.size();
    bytes.resize(at + size);
    return bytes.data() + at;
  }
  template <typename T>
  static char* put(char* at, T value) {
    std::memcpy(at, &value, sizeof(T));
    return at + sizeof(T);
  }
  template <typename T>
  static void append(std::string& bytes, T value) {
    put(grow(bytes, sizeof(T)), value);
  }

  std::int32_t header_count(const std::optional<std::uint64_t>& count, const char* what) const {
    if (!count) return -1;
    if (*count > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
      fail(std::string("the ") + what + " count " + std::to_string(*count) + " does not fit SMB's 32 bits");
    return static_cast<std::int32_t>(*count);
  }

  void write_header(const StreamHeader& header) override {
    std::string bytes;
    append<std::uint8_t>(bytes, kSmbVersion);
    append<std::uint8_t>(bytes, 0);  // little endian
    append<std::uint8_t>(bytes, 0);  // no compression
    append<std::uint8_t>(bytes, 0);
    if (header.comments.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
      fail("too many comments for SMB");
    append<std::int32_t>(bytes, static_cast<std::int32_t>(header.comments.size()));
    for (const std::string& comment : header.comments) {
      if (comment.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        fail("a comment too long for SMB");
      append<std::int32_t>(bytes, static_cast<std::int32_t>(comment.size()));
      bytes += comment;
    }
    append<std::int32_t>(bytes, header_count(header.vertex_count, "vertex"));
    append<std::int32_t>(bytes, header_count(header.face_count, "face"));
    append<std::uint8_t>(bytes, header.bounding_box ? 1 : 0);
    if (header.bounding_box) {
      for (const double c : header.bounding_box->min) append<float>(bytes, to_float(c, false));
      for (const double c : header.bounding_box->max) append<float>(bytes, to_float(c, false));
    }
    output().write(bytes);
  }

  float to_float(double value, bool count_rounding) {
    const auto single = static_cast<float>(value);
    if (count_rounding && !std::isnan(value) && static_cast<double>(single) != value) ++rounded_;
    return single;
  }

  void write_vertex(const std::array<double, 3>& position) override {
    descriptor_ |= 1u << records_;
    char* at = grow(block_, 12);
    for (const double c : position) at = put<float>(at, to_float(c, true));
    record_done();
  }

  void write_face(std::span<const StreamIndex> vertices, std::span<const std::uint8_t> finalizes) override {
    const std::uint64_t count = vertices_written();
    const bool polygon = vertices.size() != 3;  // a polygon record: 0, then the corner count
    if (polygon) {
      if (vertices.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        fail("a face too large for SMB");
      if (!polygons_) {
        output().overwrite(0, &kSmbPolygonVersion, 1);
        polygons_ = true;
      }
    }
    char* at = grow(block_, 4 * vertices.size() + (polygon ? 8 : 0));
    if (polygon) {
      at = put<std::int32_t>(at, 0);
      at = put<std::int32_t>(at, static_cast<std::int32_t>(vertices.size()));
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const auto index = finalizes[i] ? -static_cast<std::int64_t>(count - vertices[i])
                                      : static_cast<std::int64_t>(vertices[i]) + 1;
      at = put<std::int32_t>(at, static_cast<std::int32_t>(index));
    }
    record_done();
  }

  void write_explicit_finalize(StreamIndex) override { ++dropped_finalizations_; }

  void write_comment(const std::string& text, bool in_header) override {
    (void)text;
    (void)in_header;
    ++dropped_comments_;
  }

  void finish() override {
    if (records_ > 0) flush_block();
  }

  std::uint64_t max_vertices() const override {
    return static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  }

  void record_done() {
    if (++records_ == kSmbBlockRecords) flush_block();
  }

  void flush_block() {
    std::string descriptor;
    append<std::uint32_t>(descriptor, descriptor_);
    output().write(descriptor);
    output().write(block_);
    block_.clear();
    descriptor_ = 0;
    records_ = 0;
  }

  std::string block_;
  std::uint32_t descriptor_ = 0;
  int records_ = 0;
  bool polygons_ = false;
  std::uint64_t rounded_ = 0;
  std::uint64_t dropped_finalizations_ = 0;
  std::uint64_t dropped_comments_ = 0;
};

}  // namespace

std::unique_ptr<StreamWriter> make_smb_writer(std::unique_ptr<ByteOutput> output) {
  return std::make_unique<SmbWriter>(std::move(output));
}

}  // namespace ps::stream_detail
