// Stream files: format names and detection, reading a file, opening a writer, and the byte
// outputs writers use.

#include <algorithm>
#include <cctype>

#include "core/common/input.h"
#include "core/common/output.h"
#include "core/stream/formats.h"

namespace ps {
namespace stream_detail {
namespace {

class FileOutput final : public ByteOutput {
 public:
  explicit FileOutput(const std::string& path) : file_(path) {}
  void write(const void* data, std::size_t size) override { file_.write(data, size); }
  void overwrite(std::uint64_t offset, const void* data, std::size_t size) override {
    file_.overwrite(offset, data, size);
  }
  void commit() override { file_.commit(); }
  const std::string& name() const override { return file_.path(); }

 private:
  AtomicOutputFile file_;
};

class StringOutput final : public ByteOutput {
 public:
  explicit StringOutput(std::string& buffer) : buffer_(buffer), name_("<memory>") {}
  void write(const void* data, std::size_t size) override { bytes_.append(static_cast<const char*>(data), size); }
  void overwrite(std::uint64_t offset, const void* data, std::size_t size) override {
    bytes_.replace(static_cast<std::size_t>(offset), size, static_cast<const char*>(data), size);
  }
  void commit() override { buffer_ = std::move(bytes_); }
  const std::string& name() const override { return name_; }

 private:
  std::string& buffer_;
  std::string bytes_;
  std::string name_;
};

}  // namespace

std::unique_ptr<ByteOutput> file_output(const std::string& path) { return std::make_unique<FileOutput>(path); }
std::unique_ptr<ByteOutput> string_output(std::string& buffer) { return std::make_unique<StringOutput>(buffer); }

}  // namespace stream_detail

std::vector<std::string> stream_unstorable(const IndexedMesh& mesh, StreamFormat format) {
  return stream_unstorable(mesh, std::string(format == StreamFormat::smb ? "SMB" : "SMA"));
}

std::vector<std::string> stream_unstorable(const IndexedMesh& mesh, const std::string& name) {
  std::vector<std::string> dropped;
  for (const PropertyColumn& column : mesh.vertex_properties)
    dropped.push_back(name + " cannot store vertex property '" + column.spec.name + "': dropped");
  for (const PropertyColumn& column : mesh.face_properties)
    dropped.push_back(name + " cannot store face property '" + column.spec.name + "': dropped");
  if (!mesh.texcoords.empty())
    dropped.push_back(name + " cannot store per-corner texture coordinates: dropped " +
                      std::to_string(mesh.texcoords.values.size()) + " values");
  if (!mesh.corner_normals.empty())
    dropped.push_back(name + " cannot store per-corner normals: dropped " +
                      std::to_string(mesh.corner_normals.values.size()) + " values");
  if (!mesh.face_group.empty()) dropped.push_back(name + " cannot store face groups: dropped");
  if (!mesh.extra_elements.empty()) dropped.push_back(name + " cannot store extra elements: dropped");
  return dropped;
}

std::string_view stream_format_name(StreamFormat format) {
  switch (format) {
    case StreamFormat::sma: return "sma";
    case StreamFormat::smb: return "smb";
  }
  return "?";
}

std::optional<StreamFormat> stream_format_from_extension(std::string_view path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return std::nullopt;
  std::string extension(path.substr(dot + 1));
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "sma") return StreamFormat::sma;
  if (extension == "smb") return StreamFormat::smb;
  return std::nullopt;
}

StreamReadResult read_stream_bytes(std::string_view bytes, std::string_view name, StreamFormat format,
                                   StreamSink& sink) {
  const std::string file(name);
  return format == StreamFormat::smb ? stream_detail::read_smb(bytes, file, sink)
                                     : stream_detail::read_sma(bytes, file, sink);
}

StreamReadResult read_stream(const std::string& path, StreamSink& sink) {
  const InputBytes input = InputBytes::open_file(path);
  const std::string_view bytes = input.bytes();
  // SMA is text and never starts with these bytes; SMB (and SMC/SMD, which the SMB reader names
  // in its message) starts with its version byte and an endianness byte 0 or 1.
  StreamFormat format = StreamFormat::sma;
  if (bytes.size() >= 2) {
    const auto version = static_cast<unsigned char>(bytes[0]);
    const auto endian = static_cast<unsigned char>(bytes[1]);
    if ((version <= 3 || version == stream_detail::kSmbPolygonVersion) && endian <= 1) format = StreamFormat::smb;
  }
  if (format == StreamFormat::sma && stream_format_from_extension(path) == StreamFormat::smb &&
      (bytes.empty() || static_cast<unsigned char>(bytes[0]) < 0x20))
    format = StreamFormat::smb;  // let the SMB reader say what is wrong with it
  return format == StreamFormat::smb ? stream_detail::read_smb(bytes, path, sink, &input)
                                     : stream_detail::read_sma(bytes, path, sink, &input);
}

std::unique_ptr<StreamWriter> open_stream_writer(const std::string& path, StreamFormat format) {
  auto output = stream_detail::file_output(path);
  return format == StreamFormat::smb ? stream_detail::make_smb_writer(std::move(output))
                                     : stream_detail::make_sma_writer(std::move(output));
}

std::unique_ptr<StreamWriter> open_stream_writer(std::string& buffer, StreamFormat format) {
  auto output = stream_detail::string_output(buffer);
  return format == StreamFormat::smb ? stream_detail::make_smb_writer(std::move(output))
                                     : stream_detail::make_sma_writer(std::move(output));
}

}  // namespace ps
