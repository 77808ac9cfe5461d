// polystream reorder IN OUT --method M [--json]: reorders faces and vertices (chapter 9,
// core/reorder), writes OUT in any supported format (by extension, atomically) and prints the
// layout quality before and after: the stream metrics of `polystream metrics` plus
// meshoptimizer's ACMR/ATVR (FIFO of --cache-size entries) and vertex-fetch overfetch.
// --out-of-core: spatial methods and bfs on files larger than memory, written as a streaming mesh
// (SMA/SMB), or straight into the streaming coder when OUT is .pss (--bits B): the reordered
// stream's events go into core/streamcode's encoder, no intermediate file (docs/out-of-core.md).
#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/mesh_source.h"
#include "app/cli/metrics_json.h"
#include "app/cli/progress.h"
#include "app/cli/size_option.h"
#include "app/cli/stream_code.h"
#include "core/common/error.h"
#include "core/io/io.h"
#include "core/reorder/reorder.h"

namespace ps::cli {
namespace {

struct ReorderCommandOptions {
  std::string input;
  std::string output;
  std::string method;
  std::string axis = "longest";
  std::string vertices = "first-use";
  std::string face_key = "highest";
  std::string seed = "auto";
  std::uint64_t random_seed = 1;
  std::uint32_t cache_size = kDefaultCacheSize;
  bool json = false;
  bool strict = false;
  bool out_of_core = false;
  bool no_metrics = false;
  bool no_before = false;
  std::string memory = "256M";
  std::string temp_dir;
  std::optional<unsigned> bits;  // .pss output: the streaming coder's quantization
  ProgressOptions progress;
};

constexpr unsigned kDefaultStreamBits = 16;

// Whether OUT is the streaming coder's file; --bits belongs to it alone.
bool writes_stream_code(const ReorderCommandOptions& o) {
  const bool pss = has_stream_code_extension(o.output);
  if (o.bits && !pss)
    throw Error("--bits: only a .pss output (the streaming coder) is quantized; " + o.output +
                " is written with exact positions");
  return pss;
}

std::unique_ptr<StreamEncoder> open_encoder(const ReorderCommandOptions& o) {
  StreamCodeOptions options;
  options.bits = o.bits.value_or(kDefaultStreamBits);
  return open_stream_encoder(o.output, options);
}

std::string method_list() {
  std::string names;
  for (const ReorderMethod m : all_reorder_methods()) names += (names.empty() ? "" : ", ") + std::string(reorder_method_name(m));
  return names;
}

template <typename T>
T choice(const std::map<std::string, T>& choices, const std::string& value, const char* option) {
  const auto it = choices.find(value);
  if (it != choices.end()) return it->second;
  std::string names;
  for (const auto& [name, unused] : choices) names += (names.empty() ? "" : ", ") + name;
  throw Error(std::string(option) + ": '" + value + "' is not one of " + names);
}

ReorderOptions core_options(const ReorderCommandOptions& o) {
  ReorderOptions options;
  const auto method = reorder_method_from_name(o.method);
  if (!method) throw Error("--method: '" + o.method + "' is not one of " + method_list());
  options.method = *method;
  options.axis = choice<SortAxis>({{"longest", SortAxis::longest}, {"x", SortAxis::x}, {"y", SortAxis::y}, {"z", SortAxis::z}},
                                  o.axis, "--axis");
  options.spatial_vertices = choice<SpatialVertices>(
      {{"first-use", SpatialVertices::first_use}, {"position", SpatialVertices::position}}, o.vertices, "--vertices");
  options.face_key = choice<FaceKey>({{"highest", FaceKey::highest}, {"lowest", FaceKey::lowest}}, o.face_key, "--face-key");
  if (o.seed == "auto") {
    options.seed = TraversalSeed::automatic;
  } else if (o.seed == "first") {
    options.seed = TraversalSeed::lowest_face;
  } else {
    std::uint32_t face = 0;
    const auto [end, error] = std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), face);
    if (error != std::errc() || end != o.seed.data() + o.seed.size())
      throw Error("--seed: '" + o.seed + "' is not auto, first or a face number");
    options.seed_face = face;
  }
  options.random_seed = o.random_seed;
  return options;
}

// What was measured: out of core, overfetch and the stored spans are not; with --no-metrics,
// the stream metrics are not either. What was not measured is null (JSON) or "-" (text).
struct Measured {
  bool stored = true;
  bool stream = true;
};

nlohmann::ordered_json quality_json(const LayoutQuality& q, Measured measured) {
  nlohmann::ordered_json out = metrics_json(q.stream);
  if (!measured.stream)
    for (auto& [key, value] : out.items())
      if (key != "vertices" && key != "faces") value = nullptr;
  const bool out_of_core = !measured.stored;
  out["cache_size"] = q.cache_size;
  out["acmr"] = q.acmr;
  out["atvr"] = q.atvr;
  const nlohmann::ordered_json none;
  out["overfetch"] = out_of_core ? none : nlohmann::ordered_json(q.overfetch);
  out["stored_triangle_span_max"] = out_of_core ? none : nlohmann::ordered_json(q.stored_triangle_span_max);
  out["stored_triangle_span_avg"] = out_of_core ? none : nlohmann::ordered_json(q.stored_triangle_span_avg);
  out["stored_triangle_width"] = out_of_core ? none : nlohmann::ordered_json(q.stored_triangle_width);
  return out;
}

// Before and after, side by side.
std::string quality_text(const std::optional<LayoutQuality>& before, const LayoutQuality& after, Measured measured) {
  std::string text = "                         before        after\n";
  auto row = [&](const char* name, auto value_of, const char* format, bool known = true) {
    char cells[2][32] = {"-", "-"};
    if (before && known) std::snprintf(cells[0], sizeof cells[0], format, value_of(*before));
    if (known) std::snprintf(cells[1], sizeof cells[1], format, value_of(after));
    char line[128];
    std::snprintf(line, sizeof line, "%-22s %12s %12s\n", name, cells[0], cells[1]);
    text += line;
  };
  using Q = LayoutQuality;
  auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  row("width", [&](const Q& q) { return u(q.stream.width); }, "%llu", measured.stream);
  row("width average", [](const Q& q) { return q.stream.width_avg; }, "%.1f", measured.stream);
  row("front span", [&](const Q& q) { return u(q.stream.front_span); }, "%llu", measured.stream);
  row("vertex span max", [&](const Q& q) { return u(q.stream.vertex_span_max); }, "%llu", measured.stream);
  row("vertex span average", [](const Q& q) { return q.stream.vertex_span_avg; }, "%.1f", measured.stream);
  row("triangle span max", [&](const Q& q) { return u(q.stream.triangle_span_max); }, "%llu", measured.stream);
  row("triangle width", [&](const Q& q) { return u(q.stream.triangle_width); }, "%llu", measured.stream);
  row("skips", [&](const Q& q) { return u(q.stream.skips); }, "%llu", measured.stream);
  row("stored triangle span", [&](const Q& q) { return u(q.stored_triangle_span_max); }, "%llu", measured.stored);
  row("ACMR", [](const Q& q) { return q.acmr; }, "%.3f");
  row("ATVR", [](const Q& q) { return q.atvr; }, "%.3f");
  row("overfetch", [](const Q& q) { return q.overfetch; }, "%.3f", measured.stored);
  return text;
}

// What the streaming coder coded, for the report (nullopt for other outputs).
struct Coded {
  StreamCodeStats stats;
  double seconds = 0;
};

std::optional<Coded> write_result(IndexedMesh& mesh, const ReorderCommandOptions& o) {
  if (writes_stream_code(o)) {
    const std::vector<std::string> dropped = stream_unstorable(mesh, std::string(kStreamCoderName));
    if (o.strict && !dropped.empty()) throw Error(o.output, Location::none(), dropped.front());
    print_warnings(dropped);
    const auto start = std::chrono::steady_clock::now();
    const std::unique_ptr<StreamEncoder> encoder = open_encoder(o);
    stream_indexed_mesh(mesh, *encoder);
    return Coded{encoder->stats(), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  }
  if (const auto stream_format = stream_format_from_extension(o.output)) {
    const std::vector<std::string> dropped = stream_unstorable(mesh, *stream_format);
    if (o.strict && !dropped.empty()) throw Error(o.output, Location::none(), dropped.front());
    print_warnings(dropped);
    const std::unique_ptr<StreamWriter> writer = open_stream_writer(o.output, *stream_format);
    stream_indexed_mesh(mesh, *writer);
    print_warnings(writer->warnings());
    return std::nullopt;
  }
  const auto format = format_from_extension(o.output);
  if (!format)
    throw Error(o.output, Location::none(), "unknown output format: expected one of .obj .smf .off .ply .stl .sma .smb");
  if (!o.strict) print_warnings(drop_unstorable(mesh, *format));
  save_mesh(mesh, o.output, *format);
  return std::nullopt;
}

struct RunFacts {
  ReorderMethod method = ReorderMethod::hilbert;
  std::uint64_t vertices = 0, faces = 0;
  double seconds = 0;
  std::optional<Coded> coded;
  std::vector<OutOfCorePhase> phases;  // out of core
  std::uint64_t temp_bytes = 0;
};

void print_report(const ReorderCommandOptions& o, const RunFacts& run, const std::optional<LayoutQuality>& before,
                  const LayoutQuality& after) {
  const Measured measured{!o.out_of_core, !(o.out_of_core && o.no_metrics)};
  const ReorderMethod method = run.method;
  const std::uint64_t vertices = run.vertices, faces = run.faces;
  const double seconds = run.seconds;
  if (o.json) {
    nlohmann::ordered_json out;
    out["method"] = reorder_method_name(method);
    out["input"] = o.input;
    out["output"] = o.output;
    out["out_of_core"] = o.out_of_core;
    out["vertices"] = vertices;
    out["faces"] = faces;
    out["seconds"] = seconds;
    out["before"] = before ? quality_json(*before, measured) : nlohmann::ordered_json();
    out["after"] = quality_json(after, measured);
    out["coded"] = run.coded ? stream_code_json(run.coded->stats, o.bits.value_or(kDefaultStreamBits), run.coded->seconds)
                             : nlohmann::ordered_json();
    if (o.out_of_core) {
      nlohmann::ordered_json phases = nlohmann::ordered_json::array();
      for (const OutOfCorePhase& phase : run.phases) phases.push_back({{"phase", phase.name}, {"seconds", phase.seconds}});
      out["phases"] = std::move(phases);
      out["temp_bytes_written"] = run.temp_bytes;
    }
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("%s -> %s: %s, %llu vertices, %llu faces, %.3f s\n%s", o.input.c_str(), o.output.c_str(),
              std::string(reorder_method_name(method)).c_str(), static_cast<unsigned long long>(vertices),
              static_cast<unsigned long long>(faces), seconds, quality_text(before, after, measured).c_str());
  if (run.coded)
    std::printf("coded (stream): %s\n", stream_code_text(run.coded->stats, o.bits.value_or(kDefaultStreamBits)).c_str());
}

int reorder_out_of_core_command(const ReorderCommandOptions& o, const ReorderOptions& options) {
  OutOfCoreOptions ooc;
  ooc.method = options.method;
  ooc.axis = options.axis;
  ooc.seed = options.seed;
  ooc.seed_face = options.seed_face;
  ooc.memory_bytes = parse_memory_size(o.memory);
  ooc.temp_dir = o.temp_dir;
  ooc.cache_size = o.cache_size;
  ooc.stream_metrics = !o.no_metrics;
  ooc.measure_before = !o.no_before;
  Progress progress(o.progress);
  if (progress.enabled())
    ooc.progress = [&progress](const OutOfCoreProgress& p) { progress.update(p.phase, p.done, p.total); };
  const bool coded = writes_stream_code(o);
  if (!coded && !stream_format_from_extension(o.output))
    throw Error(o.output, Location::none(),
                "out-of-core reordering writes a streaming mesh: expected .smb or .sma, or .pss (the streaming coder)");
  RunFacts run;
  run.method = ooc.method;
  OutOfCoreReport report;
  if (coded) {
    const std::unique_ptr<StreamEncoder> encoder = open_encoder(o);
    report = reorder_out_of_core(o.input, *encoder, kStreamCoderName, ooc);
    double writing = 0;  // the encoder runs in the last phase, as its events arrive
    if (!report.phases.empty()) writing = report.phases.back().seconds;
    run.coded = Coded{encoder->stats(), writing};
  } else {
    report = reorder_out_of_core(o.input, o.output, ooc);
  }
  progress.finish();
  print_warnings(report.warnings);
  run.vertices = report.vertices;
  run.faces = report.faces;
  run.seconds = report.seconds;
  run.phases = report.phases;
  run.temp_bytes = report.temp_bytes_written;
  print_report(o, run, report.before, report.after);
  return 0;
}

int reorder(const ReorderCommandOptions& o) {
  const ReorderOptions options = core_options(o);
  if (o.cache_size < 3) throw Error("--cache-size: the vertex cache must hold at least 3 vertices");
  writes_stream_code(o);  // refuses --bits for other outputs before any work
  if (o.no_before && !o.out_of_core) throw Error("--no-before: only with --out-of-core");
  if (o.out_of_core) return reorder_out_of_core_command(o, options);
  SourceMesh source = load_any_mesh(o.input);
  print_warnings(source.warnings);
  const ReorderReport report = reorder_mesh(source.mesh, options, o.cache_size);
  RunFacts run;
  run.method = report.method;
  run.vertices = source.mesh.vertex_count();
  run.faces = source.mesh.face_count();
  run.seconds = report.seconds;
  run.coded = write_result(source.mesh, o);
  print_report(o, run, report.before, report.after);
  return 0;
}

}  // namespace

void add_reorder_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReorderCommandOptions>();
  CLI::App* command = app.add_subcommand("reorder", "reorder faces and vertices; print the layout quality before and after");
  command->add_option("IN", o->input, "input mesh")->required();
  command->add_option("OUT", o->output, "output mesh (.obj .smf .off .ply .stl .sma .smb), or .pss: the streaming coder")
      ->required();
  command->add_option("--method", o->method,
                      "one of " + method_list() +
                          " (degree, degree-current, degree-zero, degree-breadth, facefixer, edgebreaker: the order "
                          "a connectivity coder decodes in; degree = its default 0-or-1-slot focus)")
      ->required();
  command->add_flag("--json", o->json, "print one JSON object");
  command->add_option("--axis", o->axis, "axis: longest (default), x, y or z");
  command->add_option("--vertices", o->vertices,
                      "axis, morton, hilbert: order vertices by first-use (default) or by their own position");
  command->add_option("--face-key", o->face_key, "sort-faces, spectral: faces by their highest (default) or lowest vertex");
  command->add_option("--seed", o->seed, "bfs, dfs: auto (a far end, default), first (lowest face) or a face number");
  command->add_option("--random-seed", o->random_seed, "random: the seed (default 1)");
  command->add_option("--cache-size", o->cache_size, "vertex cache entries for ACMR/ATVR (default 16)");
  command->add_flag("--strict", o->strict, "fail instead of dropping what the output format cannot store");
  command->add_flag("--out-of-core", o->out_of_core,
                    "axis, morton, hilbert, bfs into .smb/.sma/.pss in bounded memory with temporary files");
  command->add_flag("--no-metrics", o->no_metrics,
                    "--out-of-core: only ACMR/ATVR (the stream metrics need memory ~ the front span)");
  command->add_option("--memory", o->memory, "--out-of-core: memory for sorting and caches (default 256M)");
  command->add_option("--temp-dir", o->temp_dir, "--out-of-core: where temporary files go (default: system temp)");
  command->add_flag("--no-before", o->no_before, "--out-of-core: do not measure the input's layout (a third less time)");
  command->add_option("--bits", o->bits, "OUT.pss: quantization bits over the longest side (8..24, default 16)")
      ->check(CLI::Range(8u, 24u));
  add_progress_options(*command, o->progress);
  command->callback([o, &action] { action = [o] { return reorder(*o); }; });
}

}  // namespace ps::cli
