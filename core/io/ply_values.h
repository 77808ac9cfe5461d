#pragma once
// Internal to core/io: the values of PLY element data, read one at a time with bounds checks,
// for the ascii encoding (one element per line) and the two binary byte orders. Both classes
// offer the same members, so the element readers in ply_elements.h are written once as
// templates. Errors name the file and the line (ascii) or the byte offset of the value
// (binary), the element and its number, and what was expected.

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/common/input.h"
#include "core/io/ply_header.h"
#include "core/io/ply_scalar.h"

namespace ps::io::ply {

// "face 12": the element and its 0-based number, the prefix of every data error.
inline std::string element_label(const Element& element, std::uint64_t index) {
  return element.name + " " + std::to_string(index);
}

// ---------------------------------------------------------------------------------------
template <bool kSwap>
class BinaryValues {
 public:
  // `bytes` is the whole input; reading starts at `start` (the first byte after the header).
  BinaryValues(std::string_view bytes, std::uint64_t start, const std::string& name)
      : data_(bytes.data()), size_(bytes.size()), position_(start), name_(name) {}

  using State = std::uint64_t;
  State state() const { return position_; }
  void restore(State state) { position_ = state; }
  std::uint64_t position() const { return position_; }
  std::uint64_t remaining() const { return size_ - position_; }
  const char* data() const { return data_; }
  const std::string& name() const { return name_; }

  void begin_instance(const Element& element, std::uint64_t index) {
    element_ = &element;
    index_ = index;
  }
  void end_instance() {}

  double number(const Property& property, ScalarType type) {
    return load_scalar<kSwap>(take(scalar_type_size(type), property), type);
  }
  // An integer of an integer type (list counts, vertex indices).
  std::int64_t integer(const Property& property, ScalarType type) {
    return load_integer<kSwap>(take(scalar_type_size(type), property), type);
  }
  // A list's count, checked to be non-negative and to fit in the bytes that remain.
  std::uint64_t list_count(const Property& property) {
    const std::int64_t count = integer(property, *property.count_type);
    if (count < 0)
      fail_value("negative list count " + std::to_string(count) + " for property '" + property.name + "'");
    const std::uint64_t size = scalar_type_size(property.type);
    if (static_cast<std::uint64_t>(count) > remaining() / size)
      throw Error(name_, Location::byte(position_),
                  "truncated: expected " + std::to_string(static_cast<std::uint64_t>(count) * size) +
                      " more bytes for " + element_label(*element_, index_) + " list '" + property.name +
                      "' of " + std::to_string(count) + " values, found " + std::to_string(remaining()));
    return static_cast<std::uint64_t>(count);
  }
  void skip_values(const Property& property, std::uint64_t count) {
    position_ += count * scalar_type_size(property.type);  // list_count checked the bytes
  }
  // Skips `count` instances of an element whose properties all have a fixed size.
  void skip_fixed(std::uint64_t count, std::uint64_t stride) { position_ += count * stride; }

  // An error about the value just read, at its byte offset.
  [[noreturn]] void fail_value(const std::string& message) const {
    throw Error(name_, Location::byte(value_offset_), element_label(*element_, index_) + ": " + message);
  }

  // Advances to `position` (a fast path read the bytes in between itself).
  void advance_to(std::uint64_t position) { position_ = position; }

  // The element readers call this as they go: the bytes before `offset` are done with.
  void set_releaser(PageReleaser* releaser) { releaser_ = releaser; }
  void release_before(std::uint64_t offset) {
    if (releaser_ != nullptr) releaser_->reached(offset);
  }

 private:
  const char* take(std::size_t n, const Property& property) {
    if (n > remaining())
      throw Error(name_, Location::byte(position_),
                  "truncated: expected " + std::to_string(n) + " more bytes for " +
                      element_label(*element_, index_) + " property '" + property.name + "', found " +
                      std::to_string(remaining()));
    value_offset_ = position_;
    const char* at = data_ + position_;
    position_ += n;
    return at;
  }

  const char* data_;
  std::uint64_t size_;
  std::uint64_t position_;
  std::uint64_t value_offset_ = 0;
  const std::string& name_;
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
  PageReleaser* releaser_ = nullptr;
};

// ---------------------------------------------------------------------------------------
class AsciiValues {
 public:
  AsciiValues(std::string_view bytes, std::uint64_t start, std::uint64_t lines_before,
              const std::string& name)
      : bytes_(bytes.substr(start)),
        cursor_(bytes_, name),
        start_(start),
        lines_before_(lines_before),
        name_(name) {}

  // Where the next line starts, in bytes after the header and in lines read after it.
  struct State {
    std::uint64_t offset;
    std::uint64_t line;
  };
  State state() const { return {base_ + cursor_.offset(), line_base_ + cursor_.line_number()}; }
  void restore(State state) {
    // TextCursor only rewinds to its start, so a new one is made on the tail.
    base_ = state.offset;
    line_base_ = state.line;
    cursor_ = TextCursor(bytes_.substr(base_), name_);
  }
  std::uint64_t position() const { return start_ + base_ + cursor_.offset(); }
  std::uint64_t remaining() const { return cursor_.remaining(); }
  // As BinaryValues: the bytes before `offset` are done with.
  void set_releaser(PageReleaser* releaser) { releaser_ = releaser; }
  void release_before(std::uint64_t offset) {
    if (releaser_ != nullptr) releaser_->reached(offset);
  }
  // The 1-based line number in the file of the line last read.
  std::uint64_t line() const { return lines_before_ + line_base_ + cursor_.line_number(); }
  const std::string& name() const { return name_; }

  // Reads the instance's line, skipping blank lines (an element with properties cannot be one).
  void begin_instance(const Element& element, std::uint64_t index) {
    element_ = &element;
    index_ = index;
    std::string_view line;
    do {
      if (!next_line(line))
        throw Error(name_, Location::line(this->line() + 1),
                    "unexpected end of file: expected " + element_label(element, index) + " (" +
                        std::to_string(element.count) + " declared)");
    } while (FieldReader(line).at_end());
    fields_ = FieldReader(line);
  }
  void end_instance() {
    if (!fields_.at_end())
      fail_value("unexpected value '" + std::string(fields_.next()) + "' after the declared properties");
  }

  double number(const Property& property, ScalarType type) {
    const std::string_view field = next_field(property, type);
    switch (type) {
      case ScalarType::float32: {
        float value = 0;
        if (!parse(field, value)) not_a(field, property, type);
        return value;
      }
      case ScalarType::float64: {
        double value = 0;
        if (!parse(field, value)) not_a(field, property, type);
        return value;
      }
      default:
        return static_cast<double>(integer_field(field, property, type));
    }
  }
  std::int64_t integer(const Property& property, ScalarType type) {
    return integer_field(next_field(property, type), property, type);
  }
  // A list's count, checked to be non-negative and to fit in what is left of the line (each
  // value takes at least one character and a blank), so callers may allocate it.
  std::uint64_t list_count(const Property& property) {
    const std::int64_t count = integer(property, *property.count_type);
    if (count < 0)
      fail_value("negative list count " + std::to_string(count) + " for property '" + property.name + "'");
    const std::uint64_t room = (fields_.rest().size() + 1) / 2;
    if (static_cast<std::uint64_t>(count) > room)
      fail_value("list '" + property.name + "' declares " + std::to_string(count) +
                 " values but the line holds at most " + std::to_string(room));
    return static_cast<std::uint64_t>(count);
  }
  void skip_values(const Property& property, std::uint64_t count) {
    for (std::uint64_t i = 0; i < count; ++i) next_field(property, property.type);
  }

  [[noreturn]] void fail_value(const std::string& message) const {
    throw Error(name_, Location::line(line()), element_label(*element_, index_) + ": " + message);
  }

  // After the last element: the first line that is not blank, or 0 when only blanks remain.
  std::uint64_t first_nonblank_line() {
    std::string_view line;
    while (next_line(line))
      if (!FieldReader(line).at_end()) return this->line();
    return 0;
  }

 private:
  bool next_line(std::string_view& line) {
    try {
      return cursor_.next_line(line);
    } catch (const Error& error) {
      // The cursor numbers lines from the start of its tail; the file's line is needed.
      throw Error(name_, Location::line(this->line()), error.message());
    }
  }

  std::string_view next_field(const Property& property, ScalarType type) {
    const std::string_view field = fields_.next();
    if (field.empty())
      fail_value("expected a " + std::string(scalar_type_name(type)) + " value for property '" +
                 property.name + "', found the end of the line");
    return field;
  }

  template <typename T>
  static bool parse(std::string_view field, T& value) {
    const char* begin = field.data();
    const char* end = begin + field.size();
    if (*begin == '+') ++begin;  // from_chars rejects a leading '+', files have them
    const auto result = std::from_chars(begin, end, value);
    return result.ec == std::errc() && result.ptr == end;
  }

  std::int64_t integer_field(std::string_view field, const Property& property, ScalarType type) const {
    std::int64_t value = 0;
    if (!parse(field, value)) not_a(field, property, type);
    if (!fits(static_cast<double>(value), type))
      fail_value("'" + std::string(field) + "' is out of range for type " +
                 std::string(scalar_type_name(type)) + " (property '" + property.name + "')");
    return value;
  }

  [[noreturn]] void not_a(std::string_view field, const Property& property, ScalarType type) const {
    fail_value("'" + std::string(field) + "' is not a " + std::string(scalar_type_name(type)) +
               " value (property '" + property.name + "')");
  }

  std::string_view bytes_;
  TextCursor cursor_;
  std::uint64_t start_;
  std::uint64_t lines_before_;
  std::uint64_t base_ = 0;       // offset in bytes_ where cursor_ starts
  std::uint64_t line_base_ = 0;  // lines before base_ (after the header)
  const std::string& name_;
  FieldReader fields_{std::string_view()};
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
  PageReleaser* releaser_ = nullptr;
};

}  // namespace ps::io::ply
