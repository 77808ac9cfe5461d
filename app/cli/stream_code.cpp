// polystream encode --coder stream / decode for the streaming coder (core/streamcode).
#include "app/cli/stream_code.h"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli/mesh_source.h"
#include "app/cli/size_option.h"
#include "core/common/error.h"
#include "core/io/io.h"
#include "core/reorder/reorder.h"
#include "core/streamcode/streamcode.h"

namespace ps::cli {
namespace {

// The bounding box of a stream's vertices (a first pass when the header has none).
class BoundsSink final : public StreamSink {
 public:
  void vertex(const std::array<double, 3>& p) override {
    for (int k = 0; k < 3; ++k) {
      if (!seen_ || p[k] < box.min[k]) box.min[k] = p[k];
      if (!seen_ || p[k] > box.max[k]) box.max[k] = p[k];
    }
    seen_ = true;
  }
  void face(std::span<const StreamIndex>) override {}
  void finalize(StreamIndex) override {}
  BoundingBox box;

 private:
  bool seen_ = false;
};

// Passes events on, giving the header a bounding box.
class WithBox final : public StreamFilter {
 public:
  WithBox(StreamSink& next, const BoundingBox& box) : StreamFilter(next), box_(box) {}
  void begin(const StreamHeader& header) override {
    StreamHeader with = header;
    with.bounding_box = box_;
    next().begin(with);
  }

 private:
  BoundingBox box_;
};

// Reads the header only, to see whether it declares a bounding box.
class HeaderProbe final : public StreamSink {
 public:
  struct Done {};
  void begin(const StreamHeader& header) override {
    has_box = header.bounding_box.has_value();
    throw Done{};
  }
  void vertex(const std::array<double, 3>&) override {}
  void face(std::span<const StreamIndex>) override {}
  void finalize(StreamIndex) override {}
  bool has_box = false;
};

}  // namespace

nlohmann::ordered_json stream_code_json(const StreamCodeStats& stats, unsigned bits, double seconds) {
  const double vertices = static_cast<double>(std::max<std::uint64_t>(1, stats.vertices));
  nlohmann::ordered_json report;
  report["coder"] = "stream";
  report["vertices"] = stats.vertices;
  report["faces"] = stats.faces;
  report["connectivity_bits"] = stats.connectivity_bits;
  report["geometry_bits"] = stats.geometry_bits;
  report["bits"] = bits;
  report["position_mode"] = stats.position_mode;
  report["total_bytes"] = stats.bytes;
  report["bpv_connectivity"] = stats.connectivity_bits / vertices;
  report["bpv_geometry"] = stats.geometry_bits / vertices;
  report["bpv_total"] = 8.0 * static_cast<double>(stats.bytes) / vertices;
  report["encode_seconds"] = seconds;
  report["blocks"] = stats.blocks;
  report["width"] = stats.width;
  report["ops"] = {{"start", stats.start}, {"add", stats.add},   {"join", stats.join},
                   {"fill", stats.fill},   {"lone", stats.lone}, {"finalize", stats.late_finalizations}};
  report["cache_hits"] = stats.cache_hits;
  report["index_codes"] = stats.index_codes;
  return report;
}

std::string stream_code_text(const StreamCodeStats& stats, unsigned bits) {
  const double vertices = static_cast<double>(std::max<std::uint64_t>(1, stats.vertices));
  char line[512];
  std::snprintf(line, sizeof line,
                "%llu vertices, %llu faces, connectivity %.3f bpv, geometry %.3f bpv (%u bits), %llu bytes in all "
                "(%.3f bpv), width %llu",
                static_cast<unsigned long long>(stats.vertices), static_cast<unsigned long long>(stats.faces),
                stats.connectivity_bits / vertices, stats.geometry_bits / vertices, bits,
                static_cast<unsigned long long>(stats.bytes), 8.0 * static_cast<double>(stats.bytes) / vertices,
                static_cast<unsigned long long>(stats.width));
  return line;
}

bool has_stream_code_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".pss";
}

int encode_streaming(const StreamEncodeRequest& request) {
  StreamCodeOptions options;
  options.bits = request.bits;
  options.block_positions = request.block_positions;
  Progress progress(request.progress);
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<StreamEncoder> encoder = open_stream_encoder(request.output, options);
  if (request.out_of_core) {
    OutOfCoreOptions ooc;
    ooc.keep_order = true;
    ooc.measure_before = false;
    ooc.stream_metrics = false;
    ooc.memory_bytes = parse_memory_size(request.memory);
    ooc.temp_dir = request.temp_dir;
    if (progress.enabled())
      ooc.progress = [&progress](const OutOfCoreProgress& p) { progress.update(p.phase, p.done, p.total); };
    print_warnings(reorder_out_of_core(request.input, *encoder, kStreamCoderName, ooc).warnings);
  } else if (is_stream_file(request.input)) {
    HeaderProbe probe;
    try {
      read_stream(request.input, probe);
    } catch (const HeaderProbe::Done&) {
    }
    StreamProgress encoding(*encoder, progress, "encoding");
    if (probe.has_box || request.bits == 0) {  // lossless float coding needs no box
      read_stream(request.input, encoding);
    } else {
      BoundsSink bounds;
      StreamProgress bounding(bounds, progress, "bounding box (pass 1 of 2)");
      read_stream(request.input, bounding);
      WithBox with_box(encoding, bounds.box);
      read_stream(request.input, with_box);
    }
  } else {
    stream_any_mesh(request.input, *encoder, true, progress.enabled() ? &progress : nullptr);
  }
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const StreamCodeStats& stats = encoder->stats();
  if (request.json) {
    std::printf("%s\n", stream_code_json(stats, request.bits, seconds).dump(2).c_str());
  } else {
    std::printf("%s -> %s (stream): %s, %.3f s\n", request.input.c_str(), request.output.c_str(),
                stream_code_text(stats, request.bits).c_str(), seconds);
  }
  return 0;
}

bool is_stream_coded_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && is_stream_code({reinterpret_cast<const std::uint8_t*>(magic), 4});
}

int decode_streaming(const std::string& input, const std::string& output, const ProgressOptions& progress_options) {
  Progress progress(progress_options);
  StreamDecodeResult result;
  const auto start = std::chrono::steady_clock::now();
  if (const auto format = stream_format_from_extension(output)) {
    const std::unique_ptr<StreamWriter> writer = open_stream_writer(output, *format);
    StreamProgress decoding(*writer, progress, "decoding");
    result = decode_stream_code_file(input, decoding);
    print_warnings(writer->warnings());
  } else {
    MeshBuilder builder;
    StreamToMesh to_mesh(builder);
    StreamProgress decoding(to_mesh, progress, "decoding");
    result = decode_stream_code_file(input, decoding);
    print_warnings(builder.warnings());
    save_mesh(builder.take(), output);
  }
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s -> %s: %llu vertices, %llu faces, %.3f s\n", input.c_str(), output.c_str(),
              static_cast<unsigned long long>(result.vertices), static_cast<unsigned long long>(result.faces),
              seconds);
  return 0;
}

}  // namespace ps::cli
