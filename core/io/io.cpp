// The io dispatcher: which format a file is in (from its content first, its extension second),
// and the reader or writer for it.

#include "core/io/io.h"

#include <algorithm>
#include <cctype>

#include "core/common/error.h"
#include "core/common/input.h"
#include "core/io/formats.h"

namespace ps {
namespace {

std::string lower(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

// The PLY encoding named by the header's format line, when the bytes start with PLY's magic.
std::optional<MeshFormat> sniff_ply(std::string_view bytes) {
  if (!bytes.starts_with("ply\n") && !bytes.starts_with("ply\r")) return std::nullopt;
  const std::string_view header = bytes.substr(0, 4096);
  const std::size_t at = header.find("\nformat ");
  if (at != std::string_view::npos) {
    const std::string_view rest = header.substr(at + 8);
    if (rest.starts_with("binary_little_endian")) return MeshFormat::ply_binary_le;
    if (rest.starts_with("binary_big_endian")) return MeshFormat::ply_binary_be;
  }
  return MeshFormat::ply_ascii;  // ascii, or a header the PLY reader will report on
}

// The first word of the first line that is neither blank nor a comment.
std::string_view first_word(std::string_view bytes) {
  std::size_t i = 0;
  const std::size_t limit = std::min<std::size_t>(bytes.size(), 4096);
  while (i < limit) {
    while (i < limit && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) ++i;
    if (i < limit && bytes[i] == '#') {
      while (i < limit && bytes[i] != '\n') ++i;
      continue;
    }
    std::size_t j = i;
    while (j < limit && !std::isspace(static_cast<unsigned char>(bytes[j])) && bytes[j] != '#') ++j;
    return bytes.substr(i, j - i);
  }
  return {};
}

// OFF's header keyword: [ST][C][N][4][n]OFF.
bool is_off_keyword(std::string_view word) {
  if (!word.ends_with("OFF")) return false;
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (prefix.starts_with("ST")) prefix.remove_prefix(2);
  for (char c : {'C', 'N', '4', 'n'})
    if (prefix.starts_with(c)) prefix.remove_prefix(1);
  return prefix.empty();
}

}  // namespace

std::string_view format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::obj: return "obj";
    case MeshFormat::smf: return "smf";
    case MeshFormat::off: return "off";
    case MeshFormat::ply_ascii: return "ply-ascii";
    case MeshFormat::ply_binary_le: return "ply-binary-le";
    case MeshFormat::ply_binary_be: return "ply-binary-be";
    case MeshFormat::stl_ascii: return "stl-ascii";
    case MeshFormat::stl_binary: return "stl-binary";
  }
  return "?";
}

std::optional<MeshFormat> format_from_extension(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string_view file = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const std::size_t dot = file.find_last_of('.');
  if (dot == std::string_view::npos) return std::nullopt;
  const std::string extension = lower(file.substr(dot));
  if (extension == ".obj") return MeshFormat::obj;
  if (extension == ".smf") return MeshFormat::smf;
  if (extension == ".off") return MeshFormat::off;
  if (extension == ".ply") return MeshFormat::ply_binary_le;
  if (extension == ".stl") return MeshFormat::stl_binary;
  return std::nullopt;
}

MeshFormat detect_format(std::string_view bytes, std::string_view path) {
  // Signatures no other format can have come first.
  if (auto ply = sniff_ply(bytes)) return *ply;
  const std::optional<MeshFormat> by_extension = format_from_extension(path);
  const std::optional<MeshFormat> stl = io::sniff_stl(bytes);
  if (stl == MeshFormat::stl_ascii) return *stl;
  // A binary STL is recognised by its size, which a text file has by chance one time in 50;
  // so the size decides only for .stl files, files without a known extension, and bytes that
  // are not text (a text format never holds NUL, which every small triangle count has).
  if (stl == MeshFormat::stl_binary) {
    const bool text_extension = by_extension && *by_extension != MeshFormat::stl_binary;
    if (!text_extension || bytes.substr(0, 512).find('\0') != std::string_view::npos) return *stl;
  }
  if (bytes.starts_with("#$SMF")) return MeshFormat::smf;
  if (is_off_keyword(first_word(bytes))) return MeshFormat::off;
  if (by_extension == MeshFormat::stl_binary) {
    // Neither signature matched: read as the header suggests, so its errors are reported.
    return bytes.substr(0, 512).find('\0') == std::string_view::npos && first_word(bytes) == "solid"
               ? MeshFormat::stl_ascii
               : MeshFormat::stl_binary;
  }
  if (by_extension) return *by_extension;  // a .ply without PLY's magic: the PLY reader reports it
  throw Error(std::string(path), Location::none(),
              "cannot tell the mesh format: the content has no PLY, STL, OFF or SMF header and the name has no "
              "known extension (.obj .smf .off .ply .stl)");
}

namespace {

// `releaser`, when given, drops a mapped file's pages behind the OBJ/SMF/PLY readers.
ReadResult read_bytes(std::string_view bytes, std::string_view name, MeshFormat format, MeshSink& sink,
                      PageReleaser* releaser) {
  const std::string source(name);
  ReadResult result{format, {}};
  switch (format) {
    case MeshFormat::obj: result.warnings = io::read_obj(bytes, source, sink, releaser); break;
    case MeshFormat::smf: result.warnings = io::read_smf(bytes, source, sink, releaser); break;
    case MeshFormat::off: result.warnings = io::read_off(bytes, source, sink); break;
    case MeshFormat::ply_ascii:
    case MeshFormat::ply_binary_le:
    case MeshFormat::ply_binary_be:
      // The header decides the encoding; report the one actually read.
      result.format = sniff_ply(bytes).value_or(format);
      result.warnings = io::read_ply(bytes, source, sink, releaser);
      break;
    case MeshFormat::stl_ascii:
    case MeshFormat::stl_binary: {
      // The content decides ASCII or binary, as read_stl does.
      const std::optional<MeshFormat> kind = io::sniff_stl(bytes);
      if (kind) result.format = *kind;
      result.warnings = io::read_stl(bytes, source, sink);
      break;
    }
  }
  return result;
}

}  // namespace

ReadResult read_mesh_bytes(std::string_view bytes, std::string_view name, MeshFormat format, MeshSink& sink) {
  return read_bytes(bytes, name, format, sink, nullptr);
}

ReadResult read_mesh(const std::string& path, MeshSink& sink) {
  const InputBytes input = InputBytes::open_file(path);
  // A file read once from front to back: its pages leave memory behind the reader, so a file
  // larger than memory can be streamed (out-of-core reorder, the streaming coder).
  PageReleaser releaser(&input);
  return read_bytes(input.bytes(), path, detect_format(input.bytes(), path), sink, &releaser);
}

LoadedMesh load_mesh(const std::string& path) {
  MeshBuilder builder;
  ReadResult result = read_mesh(path, builder);
  return LoadedMesh{builder.take(), result.format, std::move(result.warnings)};
}

std::unique_ptr<MeshSink> open_mesh_writer(const std::string& path, MeshFormat format) {
  switch (format) {
    case MeshFormat::obj: return io::open_obj_writer(path);
    case MeshFormat::smf: return io::open_smf_writer(path);
    case MeshFormat::off: return io::open_off_writer(path);
    case MeshFormat::ply_ascii:
    case MeshFormat::ply_binary_le:
    case MeshFormat::ply_binary_be: return io::open_ply_writer(path, format);
    case MeshFormat::stl_ascii:
    case MeshFormat::stl_binary: return io::open_stl_writer(path, format);
  }
  throw Error(path, Location::none(), "unknown mesh format");
}

void save_mesh(const IndexedMesh& mesh, const std::string& path, MeshFormat format) {
  const std::unique_ptr<MeshSink> writer = open_mesh_writer(path, format);
  emit_mesh(mesh, *writer, path);
}

void save_mesh(const IndexedMesh& mesh, const std::string& path) {
  const std::optional<MeshFormat> format = format_from_extension(path);
  if (!format)
    throw Error(path, Location::none(), "cannot tell the format to write from the extension (expected .obj .smf .off .ply .stl)");
  save_mesh(mesh, path, *format);
}

}  // namespace ps
