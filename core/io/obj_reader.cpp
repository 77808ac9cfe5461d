// Wavefront OBJ and SMF (Garland's simple model format, OBJ's subset) reading, one statement at
// a time straight into the sink.
//
// Hot path: each line is a view into the mapped bytes, fields are views, numbers go through
// std::from_chars, and the index buffers of a face are reused, so reading allocates only when
// a line continues ('\') or a comment, group or warning is kept.
//
// 0-based files: OBJ indices start at 1, but some files (triceratops.obj) start at 0. The first
// index 0 proves such a file 0-based unless an earlier index already proved it 1-based (an
// index equal to the count defined so far is valid only 1-based). The reader then warns, asks
// the sink to restart, and reads the file again from the start in 0-based mode.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/input.h"
#include "core/io/formats.h"
#include "core/io/reader_support.h"

namespace ps::io {
namespace {

enum class Dialect : std::uint8_t { obj, smf };

// What follows 'v', fixed by the first vertex line: "x y z", "x y z w" or "x y z r g b" (the
// colour extension that MeshLab and others write).
enum class VertexLayout : std::uint8_t { xyz, xyzw, xyzrgb };

std::size_t numbers_in(VertexLayout layout) {
  switch (layout) {
    case VertexLayout::xyz: return 3;
    case VertexLayout::xyzw: return 4;
    case VertexLayout::xyzrgb: return 6;
  }
  return 3;
}

std::string_view layout_text(VertexLayout layout) {
  switch (layout) {
    case VertexLayout::xyz: return "'v x y z'";
    case VertexLayout::xyzw: return "'v x y z w'";
    case VertexLayout::xyzrgb: return "'v x y z r g b'";
  }
  return "";
}

// Face corners refer to three numbered kinds of element.
enum class Kind : std::uint8_t { vertex, texcoord, normal };

std::string_view singular(Kind kind) {
  switch (kind) {
    case Kind::vertex: return "vertex";
    case Kind::texcoord: return "texture coordinate";
    case Kind::normal: return "normal";
  }
  return "";
}

std::string_view plural(Kind kind) {
  switch (kind) {
    case Kind::vertex: return "vertices";
    case Kind::texcoord: return "texture coordinates";
    case Kind::normal: return "normals";
  }
  return "";
}

std::string_view describe_obj(std::string_view keyword) {
  if (keyword == "l") return "polylines";
  if (keyword == "p") return "points";
  if (keyword == "vp") return "parameter-space vertices of free-form geometry";
  static constexpr std::string_view kFreeForm[] = {"cstype", "deg", "bmat", "step", "curv", "curv2", "surf",
                                                   "parm",   "trim", "hole", "scrv", "sp",   "end",   "con"};
  for (std::string_view word : kFreeForm)
    if (keyword == word) return "free-form curves and surfaces";
  static constexpr std::string_view kDisplay[] = {"mg",        "bevel",     "c_interp", "d_interp", "lod",
                                                  "shadow_obj", "trace_obj", "ctech",    "stech",    "usemap",
                                                  "maplib"};
  for (std::string_view word : kDisplay)
    if (keyword == word) return "display and render attributes";
  return "not a polygon mesh statement";
}

std::string_view describe_smf(std::string_view keyword) {
  if (keyword == "begin" || keyword == "end") return "SMF transform scopes; vertices read untransformed";
  if (keyword == "t" || keyword == "s" || keyword == "rot" || keyword == "trans" || keyword == "scale")
    return "SMF transforms; vertices read untransformed";
  if (keyword == "c" || keyword == "n" || keyword == "r" || keyword == "bind")
    return "SMF colours, normals and texture coordinates, not kept";
  return "not an SMF mesh statement";
}

// Thrown inside a pass when the first index 0 shows the file is 0-based.
struct FoundZeroIndex {
  std::uint64_t line;
};

// An SMF "#$vertices N" / "#$faces N" declaration.
struct Declared {
  std::uint64_t count = 0;
  std::uint64_t line = 0;
};

class ObjParser {
 public:
  ObjParser(std::string_view bytes, const std::string& name, MeshSink& sink, Dialect dialect, PageReleaser* releaser)
      : cursor_(bytes, name), name_(name), sink_(sink), dialect_(dialect), warnings_(sink), releaser_(releaser) {}

  std::vector<std::string> run() {
    prescan();
    for (;;) {
      try {
        pass();
        break;
      } catch (const FoundZeroIndex& found) {
        warnings_.add("indices are 0-based (index 0 at line " + std::to_string(found.line) +
                      "); read as 0-based");
        try {
          sink_.restart();
        } catch (const Error& error) {
          throw Error(name_, Location::line(found.line),
                      "index 0 shows that the indices are 0-based, which needs reading the file again, but " +
                          error.message());
        }
        zero_based_ = true;
        cursor_.rewind();
      }
    }
    return warnings_.take();
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(name_, Location::line(line_), message);
  }

  // The next statement: a line, joined with the following ones while it ends in '\'. Comment
  // lines never continue, so a comment ending in '\' cannot swallow the next statement.
  bool next_statement(std::string_view& statement) {
    if (releaser_ != nullptr) releaser_->reached(cursor_.offset());
    std::string_view line;
    if (!cursor_.next_line(line)) return false;
    line_ = cursor_.line_number();
    if (line.empty() || line.back() != '\\' || trim(line).starts_with('#')) {
      statement = line;
      return true;
    }
    joined_.assign(line.substr(0, line.size() - 1));
    while (cursor_.next_line(line)) {
      joined_ += ' ';
      if (line.empty() || line.back() != '\\') {
        joined_ += line;
        break;
      }
      joined_ += line.substr(0, line.size() - 1);
    }
    statement = joined_;
    return true;
  }

  // Finds the first vertex line (it fixes the vertex layout, which begin() declares) and, in
  // SMF, the "#$vertices" and "#$faces" declarations above it.
  void prescan() {
    std::string_view statement;
    while (next_statement(statement)) {
      FieldReader fields(statement);
      const std::string_view keyword = fields.next();
      if (dialect_ == Dialect::smf && keyword.starts_with("#$")) read_declaration(keyword, fields);
      if (keyword != "v") continue;
      std::size_t numbers = 0;
      for (std::string_view field = fields.next(); !field.empty() && field[0] != '#'; field = fields.next())
        ++numbers;
      if (numbers == 3) layout_ = VertexLayout::xyz;
      else if (numbers == 4) layout_ = VertexLayout::xyzw;
      else if (numbers == 6) layout_ = VertexLayout::xyzrgb;
      else
        fail("expected 'v x y z', 'v x y z w' or 'v x y z r g b', found " + std::to_string(numbers) +
             (numbers == 1 ? " number" : " numbers"));
      first_vertex_line_ = line_;
      break;
    }
    cursor_.rewind();
  }

  void read_declaration(std::string_view keyword, FieldReader& fields) {
    Declared* declared = nullptr;
    if (keyword == "#$vertices") declared = &declared_vertices_.emplace();
    else if (keyword == "#$faces") declared = &declared_faces_.emplace();
    else return;
    const std::string_view field = fields.next();
    std::int64_t count = 0;
    if (!parse_int64(field, count) || count < 0)
      fail("expected a count after '" + std::string(keyword) + "', found " + quoted(field));
    // Each "v x y z" or "f a b c" line needs at least 8 bytes (7 on the last line).
    const std::uint64_t remaining = cursor_.remaining();
    if (static_cast<std::uint64_t>(count) > (remaining + 1) / 8)
      fail("'" + std::string(keyword) + " " + std::to_string(count) + "' declares more elements than the " +
           std::to_string(remaining) + " bytes that follow can hold (each line needs at least 8 bytes)");
    *declared = Declared{static_cast<std::uint64_t>(count), line_};
  }

  bool is_smf_declaration(std::string_view keyword) const {
    return dialect_ == Dialect::smf && line_ < first_vertex_line_ &&
           (keyword == "#$SMF" || keyword == "#$vertices" || keyword == "#$faces");
  }

  void begin() {
    MeshHeader header;
    header.source = name_;
    header.position_type = ScalarType::float64;
    if (layout_ == VertexLayout::xyzw) header.vertex_properties.push_back({"w", ScalarType::float64, {}});
    if (layout_ == VertexLayout::xyzrgb)
      for (const char* channel : {"red", "green", "blue"})
        header.vertex_properties.push_back({channel, ScalarType::float64, {}});
    if (declared_vertices_) header.vertex_count = declared_vertices_->count;
    if (declared_faces_) header.face_count = declared_faces_->count;
    sink_.begin(header);
  }

  void reset() {
    vertices_ = texcoords_ = normals_ = faces_ = 0;
    one_based_proof_.reset();
    group_ = FaceGroup{};
    emitted_group_.reset();
    group_dirty_ = false;
    ignored_.clear();
  }

  void pass() {
    reset();
    begin();
    std::string_view statement;
    while (next_statement(statement)) {
      LineScanner scan(statement);
      if (scan.at_end()) continue;
      const char* const start = scan.position();
      const char* const end = statement.data() + statement.size();
      const char* stop = start;
      while (stop < end && !is_field_space(*stop)) ++stop;
      const std::string_view keyword(start, static_cast<std::size_t>(stop - start));
      scan.move_to(stop);
      if (keyword == "v") read_vertex(scan);
      else if (keyword == "f") read_face(scan);
      else if (keyword == "vt" && dialect_ == Dialect::obj) read_corner_value(scan, Kind::texcoord);
      else if (keyword == "vn" && dialect_ == Dialect::obj) read_corner_value(scan, Kind::normal);
      else if (keyword[0] == '#') read_comment(keyword, statement);
      else {
        FieldReader fields(scan.rest());
        if (dialect_ == Dialect::obj) read_obj_statement(keyword, fields);
        else ignored_.count(keyword);
      }
    }
    finish();
  }

  void read_obj_statement(std::string_view keyword, FieldReader& fields) {
    if (keyword == "vt") read_corner_value(fields, Kind::texcoord);
    else if (keyword == "vn") read_corner_value(fields, Kind::normal);
    else if (keyword == "g") set_group(group_.group, fields.rest());
    else if (keyword == "o") set_group(group_.object, fields.rest());
    else if (keyword == "usemtl") set_group(group_.material, fields.rest());
    else if (keyword == "s") set_group(group_.smoothing, fields.rest());
    else if (keyword == "mtllib") sink_.material_library(std::string(fields.rest()));
    else ignored_.count(keyword);
  }

  void read_comment(std::string_view keyword, std::string_view statement) {
    if (is_smf_declaration(keyword)) return;  // read by prescan(), declared in begin()
    std::string_view text = trim(statement);
    text.remove_prefix(1);
    sink_.comment(std::string(trim(text)));
  }

  // A '#' after a statement's fields starts a comment, which is kept like a comment line.
  void read_trailing_comment(std::string_view field, FieldReader& fields) {
    std::string text(field.substr(1));
    const std::string_view rest = fields.rest();
    if (!rest.empty()) {
      if (!text.empty()) text += ' ';
      text += rest;
    }
    sink_.comment(std::string(trim(text)));
  }

  // The fast path: well-formed numbers only; anything else is left to the exact slow path.
  void read_vertex(LineScanner& scan) {
    const std::string_view fields = scan.rest();
    const std::size_t expected = numbers_in(layout_);
    std::array<double, 6> values{};
    std::size_t count = 0;
    while (!scan.at_end()) {
      if (count == expected || scan.peek() == '#' || !scan.number(values[count])) {
        FieldReader slow(fields);
        return read_vertex(slow);
      }
      ++count;
    }
    if (count != expected || vertices_ >= std::numeric_limits<std::uint32_t>::max()) {
      FieldReader slow(fields);
      return read_vertex(slow);
    }
    sink_.vertex(VertexRecord{{values[0], values[1], values[2]},
                              std::span<const double>(values.data() + 3, expected - 3)});
    ++vertices_;
  }

  void read_vertex(FieldReader& fields) {
    static constexpr std::array<std::string_view, 6> kNames[] = {
        {"x", "y", "z", "", "", ""}, {"x", "y", "z", "w", "", ""}, {"x", "y", "z", "red", "green", "blue"}};
    const std::size_t expected = numbers_in(layout_);
    std::array<double, 6> values{};
    std::size_t count = 0;
    for (std::string_view field = fields.next(); !field.empty(); field = fields.next()) {
      if (field[0] == '#') {
        read_trailing_comment(field, fields);
        break;
      }
      if (count < expected && !parse_double(field, values[count]))
        fail("expected a number for vertex " + std::string(kNames[static_cast<int>(layout_)][count]) +
             ", found " + quoted(field));
      ++count;
    }
    if (count != expected) {
      std::string message = "expected " + std::string(layout_text(layout_)) + " (" + std::to_string(expected) +
                            " numbers";
      if (line_ != first_vertex_line_) message += ", as the first vertex at line " + std::to_string(first_vertex_line_);
      fail(message + "), found " + std::to_string(count));
    }
    if (vertices_ >= std::numeric_limits<std::uint32_t>::max()) fail("more than 2^32-1 vertices");
    sink_.vertex(VertexRecord{{values[0], values[1], values[2]},
                              std::span<const double>(values.data() + 3, expected - 3)});
    ++vertices_;
  }

  void read_corner_value(LineScanner& scan, Kind kind) {
    const std::string_view fields = scan.rest();
    std::array<double, 3> values{};
    std::size_t count = 0;
    while (!scan.at_end()) {
      if (count == 3 || scan.peek() == '#' || !scan.number(values[count])) {
        FieldReader slow(fields);
        return read_corner_value(slow, kind);
      }
      ++count;
    }
    std::uint64_t& count_so_far = kind == Kind::texcoord ? texcoords_ : normals_;
    const bool valid = kind == Kind::texcoord ? count >= 1 : count == 3;
    if (!valid || count_so_far >= std::numeric_limits<std::uint32_t>::max() - 1) {
      FieldReader slow(fields);
      return read_corner_value(slow, kind);
    }
    if (kind == Kind::texcoord) sink_.texcoord(std::span<const double>(values.data(), count));
    else sink_.normal(std::span<const double>(values.data(), count));
    ++count_so_far;
  }

  void read_corner_value(FieldReader& fields, Kind kind) {
    std::array<double, 3> values{};
    std::size_t count = 0;
    for (std::string_view field = fields.next(); !field.empty(); field = fields.next()) {
      if (field[0] == '#') {
        read_trailing_comment(field, fields);
        break;
      }
      if (count < 3 && !parse_double(field, values[count]))
        fail("expected a number for " + std::string(kind == Kind::texcoord ? "texture coordinate" : "normal") +
             " component " + std::to_string(count + 1) + ", found " + quoted(field));
      ++count;
    }
    std::uint64_t& defined = kind == Kind::texcoord ? texcoords_ : normals_;
    if (kind == Kind::texcoord) {
      if (count < 1 || count > 3) fail("expected 'vt u [v [w]]' (1 to 3 numbers), found " + std::to_string(count));
      sink_.texcoord(std::span<const double>(values.data(), count));
    } else {
      if (count != 3) fail("expected 'vn x y z' (3 numbers), found " + std::to_string(count));
      sink_.normal(std::span<const double>(values.data(), count));
    }
    if (defined >= std::numeric_limits<std::uint32_t>::max() - 1) fail("more than 2^32-2 " + std::string(plural(kind)));
    ++defined;
  }

  void set_group(std::string& field, std::string_view value) {
    field.assign(value);
    group_dirty_ = true;
  }

  // Grouping statements take effect at the next face, so a run of them ("g", "usemtl", "s")
  // becomes one group, and a group no face uses is not reported.
  void flush_group() {
    group_dirty_ = false;
    if (emitted_group_ && *emitted_group_ == group_) return;
    emitted_group_ = group_;
    sink_.group(group_);
  }

  // Resolves one index of a face corner to a 0-based absolute index.
  std::uint64_t defined(Kind kind) const {
    return kind == Kind::vertex ? vertices_ : kind == Kind::texcoord ? texcoords_ : normals_;
  }

  // The common case of resolve(); false when the index is an error or a 0 (the slow path
  // then says which).
  bool resolve_value(std::int64_t value, Kind kind, std::uint32_t& resolved) {
    const std::uint64_t count = defined(kind);
    if (value < 0) {
      const auto back = static_cast<std::uint64_t>(-(value + 1));
      if (back >= count) return false;
      resolved = static_cast<std::uint32_t>(count - back - 1);
      return true;
    }
    const auto index = static_cast<std::uint64_t>(value);
    if (zero_based_) {
      if (index >= count) return false;
      resolved = static_cast<std::uint32_t>(index);
      return true;
    }
    if (index == 0 || index > count) return false;
    if (index == count && !one_based_proof_) one_based_proof_ = Proof{line_, index, kind};
    resolved = static_cast<std::uint32_t>(index - 1);
    return true;
  }

  std::uint32_t resolve(std::string_view text, Kind kind, std::string_view corner) {
    const std::uint64_t defined = this->defined(kind);
    std::int64_t value = 0;
    if (!parse_int64(text, value))
      fail("expected a " + std::string(singular(kind)) + " index (an integer) in face corner " + quoted(corner) +
           ", found " + quoted(text));
    auto out_of_range = [&](std::string_view what) {
      fail(std::string(what) + std::string(singular(kind)) + " index " + std::to_string(value) +
           " is out of range: only " + std::to_string(defined) + " " + std::string(plural(kind)) +
           " are defined before this line" + (zero_based_ ? " (indices are 0-based in this file)" : ""));
    };
    if (value < 0) {
      if (static_cast<std::uint64_t>(-(value + 1)) >= defined) out_of_range("relative ");
      return static_cast<std::uint32_t>(defined - static_cast<std::uint64_t>(-(value + 1)) - 1);
    }
    const auto index = static_cast<std::uint64_t>(value);
    if (zero_based_) {
      if (index >= defined) out_of_range("");
      return static_cast<std::uint32_t>(index);
    }
    if (index == 0) {
      if (!one_based_proof_) throw FoundZeroIndex{line_};
      fail(std::string(singular(kind)) + " index 0 in a 1-based file (line " +
           std::to_string(one_based_proof_->line) + " used " + std::string(singular(one_based_proof_->kind)) +
           " index " + std::to_string(one_based_proof_->index) + " of " + std::to_string(one_based_proof_->index) +
           ", which a 0-based file cannot): OBJ indices start at 1");
    }
    if (index > defined) out_of_range("");
    if (index == defined && !one_based_proof_) one_based_proof_ = Proof{line_, index, kind};
    return static_cast<std::uint32_t>(index - 1);
  }

  // The fast path: corners 'v', 'v/vt', 'v//vn', 'v/vt/vn' of valid indices; anything else
  // (comments, errors, a first 0) is read again by the slow path, which reports it exactly.
  void read_face(LineScanner& scan) {
    const std::string_view fields = scan.rest();
    auto slow = [&] {
      FieldReader reader(fields);
      read_face(reader);
    };
    corner_vertices_.clear();
    corner_texcoords_.clear();
    corner_normals_.clear();
    bool any_texcoord = false;
    bool any_normal = false;
    std::int64_t value = 0;
    while (!scan.at_end()) {
      std::uint32_t v = 0;
      std::uint32_t t = CornerAttribute::kNoIndex;
      std::uint32_t n = CornerAttribute::kNoIndex;
      if (!scan.integer(value, '/') || !resolve_value(value, Kind::vertex, v)) return slow();
      if (scan.take('/')) {
        if (dialect_ == Dialect::smf) return slow();
        if (!scan.take('/')) {
          if (!scan.integer(value, '/') || !resolve_value(value, Kind::texcoord, t)) return slow();
          any_texcoord = true;
          if (scan.take('/')) {
            if (!scan.integer(value, '/') || !resolve_value(value, Kind::normal, n)) return slow();
            any_normal = true;
          }
        } else {
          if (!scan.integer(value, '/') || !resolve_value(value, Kind::normal, n)) return slow();
          any_normal = true;
        }
      }
      if (!scan.at_delimiter()) return slow();
      corner_vertices_.push_back(v);
      corner_texcoords_.push_back(t);
      corner_normals_.push_back(n);
    }
    if (corner_vertices_.size() < 3) return slow();
    emit_face(any_texcoord, any_normal);
  }

  void emit_face(bool any_texcoord, bool any_normal) {
    if (group_dirty_) flush_group();
    FaceRecord record;
    record.vertices = corner_vertices_;
    if (any_texcoord) record.texcoords = corner_texcoords_;
    if (any_normal) record.normals = corner_normals_;
    sink_.face(record);
    ++faces_;
  }

  void read_face(FieldReader& fields) {
    corner_vertices_.clear();
    corner_texcoords_.clear();
    corner_normals_.clear();
    bool any_texcoord = false;
    bool any_normal = false;
    for (std::string_view corner = fields.next(); !corner.empty(); corner = fields.next()) {
      if (corner[0] == '#') {
        read_trailing_comment(corner, fields);
        break;
      }
      const std::size_t slash = corner.find('/');
      if (slash == std::string_view::npos) {
        corner_vertices_.push_back(resolve(corner, Kind::vertex, corner));
        corner_texcoords_.push_back(CornerAttribute::kNoIndex);
        corner_normals_.push_back(CornerAttribute::kNoIndex);
        continue;
      }
      if (dialect_ == Dialect::smf) fail("expected a vertex index in an SMF face, found " + quoted(corner));
      if (std::count(corner.begin(), corner.end(), '/') > 2)
        fail("expected a face corner 'v', 'v/vt', 'v//vn' or 'v/vt/vn', found " + quoted(corner));
      corner_vertices_.push_back(resolve(corner.substr(0, slash), Kind::vertex, corner));
      std::string_view rest = corner.substr(slash + 1);
      const std::size_t second = rest.find('/');
      const std::string_view texcoord = rest.substr(0, second);
      std::uint32_t texcoord_index = CornerAttribute::kNoIndex;
      if (!texcoord.empty() || second == std::string_view::npos) {
        texcoord_index = resolve(texcoord, Kind::texcoord, corner);
        any_texcoord = true;
      }
      corner_texcoords_.push_back(texcoord_index);
      std::uint32_t normal_index = CornerAttribute::kNoIndex;
      if (second != std::string_view::npos) {
        const std::string_view normal = rest.substr(second + 1);
        normal_index = resolve(normal, Kind::normal, corner);
        any_normal = true;
      }
      corner_normals_.push_back(normal_index);
    }
    if (corner_vertices_.size() < 3)
      fail("a face needs at least 3 vertices, found " + std::to_string(corner_vertices_.size()));
    emit_face(any_texcoord, any_normal);
  }

  void finish() {
    if (dialect_ == Dialect::smf) {
      check_declared(declared_vertices_, vertices_, "#$vertices", "vertices");
      check_declared(declared_faces_, faces_, "#$faces", "faces");
    }
    ignored_.report(warnings_, dialect_ == Dialect::obj ? describe_obj : describe_smf);
    sink_.end();
  }

  void check_declared(const std::optional<Declared>& declared, std::uint64_t found, std::string_view keyword,
                      std::string_view what) const {
    if (!declared || declared->count == found) return;
    throw Error(name_, Location::line(declared->line),
                "'" + std::string(keyword) + " " + std::to_string(declared->count) + "' declares " +
                    std::to_string(declared->count) + " " + std::string(what) + ", the file has " +
                    std::to_string(found));
  }

  struct Proof {
    std::uint64_t line;
    std::uint64_t index;
    Kind kind;
  };

  TextCursor cursor_;
  const std::string& name_;
  MeshSink& sink_;
  const Dialect dialect_;
  Warnings warnings_;
  PageReleaser* releaser_;  // may be null

  std::uint64_t line_ = 0;  // first line of the statement being read
  std::string joined_;      // a statement continued over several lines
  VertexLayout layout_ = VertexLayout::xyz;
  std::uint64_t first_vertex_line_ = std::numeric_limits<std::uint64_t>::max();
  std::optional<Declared> declared_vertices_;
  std::optional<Declared> declared_faces_;
  bool zero_based_ = false;

  // State of one pass.
  std::uint64_t vertices_ = 0;
  std::uint64_t texcoords_ = 0;
  std::uint64_t normals_ = 0;
  std::uint64_t faces_ = 0;
  std::optional<Proof> one_based_proof_;
  FaceGroup group_;
  std::optional<FaceGroup> emitted_group_;
  bool group_dirty_ = false;
  IgnoredStatements ignored_;
  std::vector<std::uint32_t> corner_vertices_;
  std::vector<std::uint32_t> corner_texcoords_;
  std::vector<std::uint32_t> corner_normals_;
};

}  // namespace

std::vector<std::string> read_obj(std::string_view bytes, const std::string& name, MeshSink& sink,
                                  PageReleaser* releaser) {
  return ObjParser(bytes, name, sink, Dialect::obj, releaser).run();
}

std::vector<std::string> read_smf(std::string_view bytes, const std::string& name, MeshSink& sink,
                                  PageReleaser* releaser) {
  return ObjParser(bytes, name, sink, Dialect::smf, releaser).run();
}

}  // namespace ps::io
