// polystream encode / decode / trace: connectivity coders (core/connectivity) on any mesh file.
//   encode IN OUT [--coder C] [--bits B | --lossless] [--convention polystream|draco]
//          [--keep-order] [--json]                      compress into OUT (Polystream's .psc)
//   decode IN OUT                                       decompress to any format by OUT's extension
// --coder stream is the streaming coder (app/cli/stream_code.cpp, core/streamcode): input and
// output are read and written incrementally, and decode recognises its files by their magic.
//   trace IN [--coder C] [--json]                       the coder's traversal, one step per line
// Positions are quantized to B bits (default 12) and predictively coded (core/geometry), or
// lossless; connectivity and geometry bits are reported on their own.
// Everything else the input holds (properties, texture coordinates, normals, groups, ...)
// travels raw in the attribute section (core/compress), so decode writes out what the input had.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/mesh_source.h"
#include "app/cli/progress.h"
#include "app/cli/stream_code.h"
#include "core/common/error.h"
#include "core/common/input.h"
#include "core/common/output.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"

namespace ps::cli {
namespace {

ConnectivityCoder coder_named(const std::string& name) {
  if (const auto coder = connectivity_coder_from_name(name)) return *coder;
  throw Error("unknown coder '" + name + "': expected degree, facefixer, facefixer-reverse, facefixer-grids or edgebreaker");
}

struct EncodeOptions {
  std::string input, output, coder = "degree", convention = "polystream";
  unsigned bits = 12;
  bool keep_order = false, lossless = false, json = false;
  ProgressOptions progress;
  bool out_of_core = false, block_positions = false;
  std::string memory = "256M", temp_dir;
};

QuantizationConvention convention_named(const std::string& name) {
  if (name == "polystream") return QuantizationConvention::polystream;
  if (name == "draco") return QuantizationConvention::draco;
  throw Error("unknown quantization convention '" + name + "': expected polystream or draco");
}

int encode(const EncodeOptions& options) {
  if (options.coder == "stream") {
    if (options.keep_order || options.convention != "polystream")
      throw Error("the streaming coder keeps the face order and quantizes with the polystream convention");
    // --lossless: the bounding-box-less float coding at 0 bits (float32 bit-exact).
    return encode_streaming({options.input, options.output, options.lossless ? 0u : options.bits, options.json,
                             options.progress, options.out_of_core, options.memory, options.temp_dir,
                             options.block_positions});
  }
  if (options.out_of_core) throw Error("--out-of-core: only with --coder stream (the other coders hold the mesh)");
  if (options.block_positions) throw Error("--block-positions: only with --coder stream");
  const SourceMesh source = load_any_mesh(options.input);
  print_warnings(source.warnings);
  ConnectivityOptions coding;
  coding.coder = coder_named(options.coder);
  coding.keep_order = options.keep_order;
  coding.geometry.lossless = options.lossless;
  coding.geometry.bits = options.bits;
  coding.geometry.convention = convention_named(options.convention);
  ConnectivityStats stats;
  const auto start = std::chrono::steady_clock::now();
  const CodedMesh coded = encode_mesh(source.mesh, coding, nullptr, &stats);
  const std::vector<std::uint8_t> bytes = write_coded_mesh(coded);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  AtomicOutputFile out(options.output);
  out.write(bytes.data(), bytes.size());
  out.commit();

  const double vertices = static_cast<double>(std::max<std::uint64_t>(1, stats.vertices));
  const double connectivity_bits = 8.0 * static_cast<double>(coded.connectivity.size());
  const double geometry_bits = stats.geometry.bits;
  if (options.json) {
    nlohmann::ordered_json report;
    report["coder"] = connectivity_coder_name(coded.coder);
    report["vertices"] = stats.vertices;
    report["faces"] = stats.faces;
    report["connectivity_bits"] = connectivity_bits;
    report["label_bits"] = stats.label_bits;
    report["polygon_bits"] = stats.polygon_bits;
    report["stitch_bits"] = stats.stitch_bits;
    report["order_bits"] = stats.order_bits;
    report["geometry_bits"] = geometry_bits;
    if (options.lossless) report["bits"] = nullptr;
    else report["bits"] = options.bits;
    report["lossless"] = options.lossless;
    if (coded.geometry.mode == CodedGeometry::Mode::quantized) report["grid_step"] = coded.geometry.quantization.step();
    else report["grid_step"] = nullptr;
    report["geometry_mode"] = coded.geometry.mode == CodedGeometry::Mode::quantized ? "quantized"
                              : coded.geometry.mode == CodedGeometry::Mode::float32 ? "float32"
                                                                                    : "float64";
    report["geometry_revision"] = coded.geometry.revision;  // core/geometry/geometry.h, SECTION BYTES
    report["within_share"] = stats.geometry.within_share();
    report["predictions"] = {{"within", stats.geometry.within}, {"across", stats.geometry.across},
                             {"delta", stats.geometry.delta}, {"none", stats.geometry.none},
                             {"near", stats.geometry.near}};
    report["selections"] = {{"coded", stats.geometry.selections}, {"subsets", stats.geometry.subsets}};
    report["attribute_bytes"] = coded.attributes.size();
    report["total_bytes"] = bytes.size();
    report["bpv_connectivity"] = connectivity_bits / vertices;
    report["bpv_labels"] = stats.label_bits_per_vertex();
    report["bpv_geometry"] = geometry_bits / vertices;
    report["bpv_total"] = 8.0 * static_cast<double>(bytes.size()) / vertices;
    report["encode_seconds"] = seconds;
    report["components"] = stats.components;
    report["holes"] = stats.holes;
    report["handles"] = stats.handles;
    report["splits"] = stats.splits;
    report["merges"] = stats.merges;
    report["label_counts"] = stats.label_counts;
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    const std::string precision = options.lossless ? std::string("lossless") : std::to_string(options.bits) + " bits";
    std::printf("%s -> %s (%s): %llu vertices, %llu faces, connectivity %.3f bpv (labels %.3f), geometry %.3f bpv "
                "(%s, %.1f%% within), %zu bytes in all\n",
                options.input.c_str(), options.output.c_str(), std::string(connectivity_coder_name(coded.coder)).c_str(),
                static_cast<unsigned long long>(stats.vertices), static_cast<unsigned long long>(stats.faces),
                connectivity_bits / vertices, stats.label_bits_per_vertex(), geometry_bits / vertices,
                precision.c_str(), 100.0 * stats.geometry.within_share(), bytes.size());
  }
  return 0;
}

struct DecodeOptions {
  std::string input, output;
  ProgressOptions progress;
};

int decode(const DecodeOptions& options) {
  if (is_stream_coded_file(options.input)) return decode_streaming(options.input, options.output, options.progress);
  const InputBytes input = InputBytes::open_file(options.input);
  const auto* data = reinterpret_cast<const std::uint8_t*>(input.bytes().data());
  const CodedMesh coded = read_coded_mesh({data, input.bytes().size()}, options.input);
  const IndexedMesh mesh = decode_mesh(coded, options.input);
  if (const auto stream_format = stream_format_from_extension(options.output)) {
    const std::unique_ptr<StreamWriter> writer = open_stream_writer(options.output, *stream_format);
    stream_indexed_mesh(mesh, *writer);
    print_warnings(writer->warnings());
  } else {
    save_mesh(mesh, options.output);
  }
  std::printf("%s -> %s: %zu vertices, %zu faces\n", options.input.c_str(), options.output.c_str(),
              mesh.vertex_count(), mesh.face_count());
  return 0;
}

struct TraceOptions {
  std::string input, coder = "degree";
  bool json = false;
};

int trace(const TraceOptions& options) {
  const SourceMesh source = load_any_mesh(options.input);
  ConnectivityOptions coding;
  coding.coder = coder_named(options.coder);
  TraceRecorder recorder;
  encode_mesh(source.mesh, coding, &recorder);
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < recorder.step_count(); ++i) {
    const TraceStep step = recorder.step_at(i);
    const TraceState state = recorder.state_at(i + 1);
    if (!options.json) {
      std::printf("%s | boundary %zu, stack %zu\n", format_trace_step(i, step).c_str(), state.active.size(),
                  state.stacked.size());
      continue;
    }
    nlohmann::ordered_json entry;
    entry["step"] = i;
    entry["label"] = step.label;
    entry["values"] = std::vector<std::int64_t>(step.values.begin(), step.values.end());
    entry["gate"] = {step.gate_from == kNoTraceId ? nlohmann::ordered_json() : nlohmann::ordered_json(step.gate_from),
                     step.gate_to == kNoTraceId ? nlohmann::ordered_json() : nlohmann::ordered_json(step.gate_to)};
    entry["faces"] = std::vector<std::uint32_t>(step.faces.begin(), step.faces.end());
    entry["boundary_length"] = state.active.size();
    entry["stack_depth"] = state.stacked.size();
    entry["bits"] = step.bits;
    steps.push_back(std::move(entry));
  }
  if (options.json) std::printf("%s\n", steps.dump(1).c_str());
  return 0;
}

}  // namespace

void add_coding_commands(CLI::App& app, Action& action) {
  auto encode_options = std::make_shared<EncodeOptions>();
  CLI::App* encode_command = app.add_subcommand("encode", "compress a mesh: connectivity and predicted positions");
  encode_command->add_option("IN", encode_options->input, "mesh file")->required();
  encode_command->add_option("OUT", encode_options->output, "compressed file (.psc)")->required();
  encode_command->add_option("--coder", encode_options->coder, "degree, facefixer, facefixer-reverse, facefixer-grids, edgebreaker, stream")
      ->capture_default_str();
  CLI::Option* bits = encode_command
                          ->add_option("--bits", encode_options->bits, "quantization bits over the longest side")
                          ->check(CLI::Range(8u, 24u))
                          ->capture_default_str();
  encode_command->add_flag("--lossless", encode_options->lossless, "exact positions (float32 exact, float64 raw)")
      ->excludes(bits);
  encode_command->add_option("--convention", encode_options->convention, "quantization grid arithmetic: polystream, draco")
      ->capture_default_str();
  encode_command->add_flag("--keep-order", encode_options->keep_order, "also store the input's vertex and face order");
  encode_command->add_flag("--json", encode_options->json, "print one JSON object");
  add_progress_options(*encode_command, encode_options->progress);  // the streaming coder's passes
  encode_command->add_flag("--out-of-core", encode_options->out_of_core,
                           "--coder stream: the file's face order in bounded memory with temporary files");
  encode_command->add_option("--memory", encode_options->memory, "--out-of-core: memory for sorting (default 256M)");
  encode_command->add_option("--temp-dir", encode_options->temp_dir, "--out-of-core: where temporary files go");
  encode_command->add_flag("--block-positions", encode_options->block_positions,
                           "--coder stream: code each block's positions at its end, from all its faces' "
                           "parallelograms (smaller files, slower decoding)");
  encode_command->callback([encode_options, &action] { action = [encode_options] { return encode(*encode_options); }; });

  auto decode_options = std::make_shared<DecodeOptions>();
  CLI::App* decode_command = app.add_subcommand("decode", "decompress to any mesh format (by extension)");
  decode_command->add_option("IN", decode_options->input, "compressed file")->required();
  decode_command->add_option("OUT", decode_options->output, "mesh file")->required();
  add_progress_options(*decode_command, decode_options->progress);  // .pss input
  decode_command->callback([decode_options, &action] { action = [decode_options] { return decode(*decode_options); }; });

  auto trace_options = std::make_shared<TraceOptions>();
  CLI::App* trace_command = app.add_subcommand("trace", "print the coder's traversal, one step per line");
  trace_command->add_option("IN", trace_options->input, "mesh file")->required();
  trace_command->add_option("--coder", trace_options->coder, "connectivity coder")->capture_default_str();
  trace_command->add_flag("--json", trace_options->json, "print a JSON array of steps");
  trace_command->callback([trace_options, &action] { action = [trace_options] { return trace(*trace_options); }; });
}

}  // namespace ps::cli
