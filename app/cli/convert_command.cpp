// polystream convert IN OUT: any supported format to any other, chosen by extension.
// Indexed → indexed goes through memory (the formats need counts up front). Anything → SMA/SMB
// streams: stream files are copied event by event, indexed files interleaved in two reading
// passes (compact pre-order, face order kept, vertices renumbered by first use).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/mesh_source.h"
#include "app/cli/progress.h"
#include "core/common/error.h"
#include "core/io/io.h"

namespace ps::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  bool strict = false;
  ProgressOptions progress;
};

int convert_to_stream(const ConvertOptions& options, StreamFormat format) {
  const std::unique_ptr<StreamWriter> writer = open_stream_writer(options.output, format);
  StreamMetricsSink counts;
  StreamTee tee({writer.get(), &counts});
  Progress progress(options.progress);
  stream_any_mesh(options.input, tee, /*keep_positions=*/true, progress.enabled() ? &progress : nullptr);
  progress.finish();
  print_warnings(writer->warnings());
  std::printf("%s -> %s (%s): %llu vertices, %llu faces\n", options.input.c_str(), options.output.c_str(),
              std::string(stream_format_name(format)).c_str(),
              static_cast<unsigned long long>(counts.metrics().vertices),
              static_cast<unsigned long long>(counts.metrics().faces));
  return 0;
}

int convert(const ConvertOptions& options) {
  if (const auto stream_format = stream_format_from_extension(options.output))
    return convert_to_stream(options, *stream_format);
  const auto output_format = format_from_extension(options.output);
  if (!output_format)
    throw Error(options.output, Location::none(),
                "unknown output format: expected one of .obj .smf .off .ply .stl .sma .smb");
  Progress progress(options.progress);
  SourceMesh source = load_any_mesh(options.input, progress.enabled() ? &progress : nullptr);
  print_warnings(source.warnings);
  if (!options.strict) print_warnings(drop_unstorable(source.mesh, *output_format));
  {
    const std::unique_ptr<MeshSink> writer = open_mesh_writer(options.output, *output_format);
    MeshProgress writing(*writer, progress, "writing");
    emit_mesh(source.mesh, progress.enabled() ? static_cast<MeshSink&>(writing) : *writer, options.output);
  }
  progress.finish();
  std::printf("%s (%s) -> %s (%s): %zu vertices, %zu faces\n", options.input.c_str(), source.format.c_str(),
              options.output.c_str(), std::string(format_name(*output_format)).c_str(), source.mesh.vertex_count(),
              source.mesh.face_count());
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* command = app.add_subcommand("convert", "convert a mesh file to another format (by extension)");
  command->add_option("IN", options->input, "input mesh")->required();
  command->add_option("OUT", options->output, "output mesh (.obj .smf .off .ply .stl .sma .smb)")->required();
  command->add_flag("--strict", options->strict,
                    "fail instead of dropping (with a warning) what the output format cannot store");
  add_progress_options(*command, options->progress);
  command->callback([options, &action] { action = [options] { return convert(*options); }; });
}

}  // namespace ps::cli
