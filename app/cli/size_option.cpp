#include "app/cli/size_option.h"

#include <charconv>
#include <map>

#include "core/common/error.h"

namespace ps::cli {

ImageSize parse_image_size(const std::string& text) {
  const auto x = text.find('x');
  ImageSize size;
  const char* begin = text.data();
  const char* end = begin + text.size();
  bool ok = x != std::string::npos;
  if (ok) {
    const auto w = std::from_chars(begin, begin + x, size.width);
    const auto h = std::from_chars(begin + x + 1, end, size.height);
    ok = w.ec == std::errc() && w.ptr == begin + x && h.ec == std::errc() && h.ptr == end;
  }
  if (!ok || size.width < 1 || size.height < 1 || size.width > 16384 || size.height > 16384)
    throw Error("--size '" + text + "': expected WxH with W and H between 1 and 16384, e.g. 1024x768");
  return size;
}

ElementRange parse_element_range(const std::string& option, const std::string& text) {
  const auto colon = text.find(':');
  ElementRange range;
  const char* begin = text.data();
  const char* end = begin + text.size();
  bool ok = colon != std::string::npos && colon > 0;
  if (ok) {
    const auto b = std::from_chars(begin, begin + colon, range.begin);
    ok = b.ec == std::errc() && b.ptr == begin + colon;
  }
  if (ok && begin + colon + 1 != end) {
    std::uint64_t last = 0;
    const auto e = std::from_chars(begin + colon + 1, end, last);
    ok = e.ec == std::errc() && e.ptr == end && last > range.begin;
    range.end = last;
  }
  if (!ok) throw Error(option + " '" + text + "': expected B:E with B < E (or B: for the rest), e.g. 0:1000");
  return range;
}

std::size_t parse_memory_size(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  const std::string unit = text.substr(digits);
  const std::map<std::string, std::size_t> units{{"", 1}, {"K", 1u << 10}, {"M", 1u << 20}, {"G", std::size_t(1) << 30}};
  const auto it = units.find(unit);
  if (digits == 0 || digits > 12 || it == units.end())
    throw Error("--memory: '" + text + "' is not a size such as 64M, 1G or 500000");
  return static_cast<std::size_t>(std::stoull(text.substr(0, digits))) * it->second;
}

}  // namespace ps::cli
