#pragma once
// Golden files under tests/data: the frozen bytes a test compares its fresh encoding with.
// POLYSTREAM_REGENERATE_GOLDEN=1 writes the fresh bytes first (only when a format changes on
// purpose, with a new revision or version that still decodes the old files).

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ps::test {

inline std::vector<std::uint8_t> golden_file(const std::string& relative_path, const std::vector<std::uint8_t>& fresh) {
  const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/" + relative_path;
  if (std::getenv("POLYSTREAM_REGENERATE_GOLDEN")) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(fresh.data()), std::streamsize(fresh.size()));
  }
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace ps::test
