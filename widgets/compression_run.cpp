#include "widgets/compression_run.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <exception>

#include "core/analysis/analysis.h"
#include "widgets/traversal_controller.h"

namespace ps::gui {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Half a grid step plus a few units in the last place of the box's largest coordinate: the
// rounding of the decoded expression (core's geometry tests use the same bound).
double position_tolerance(const Quantization& grid) {
  double magnitude = 0;
  for (int k = 0; k < 3; ++k) magnitude = std::max({magnitude, std::fabs(grid.min[k]), std::fabs(grid.max[k])});
  const double unit = grid.convention == QuantizationConvention::draco ? FLT_EPSILON : DBL_EPSILON;
  return grid.step() / 2 + 4.0 * unit * magnitude;
}

}  // namespace

std::vector<CoderSetup> compression_coders() {
  std::vector<CoderSetup> setups;
  using Focus = ConnectivityOptions::Focus;
  for (const Focus focus : {Focus::zero_or_one_slot, Focus::zero_slot, Focus::current, Focus::breadth_first})
    setups.push_back({ConnectivityCoder::degree, focus,
                      QStringLiteral("degree (%1)").arg(QString::fromLatin1(focus_name(focus).data()))});
  for (const ConnectivityCoder coder : traversal_coders())
    if (coder != ConnectivityCoder::degree)
      setups.push_back({coder, Focus::zero_or_one_slot, QString::fromLatin1(connectivity_coder_name(coder).data())});
  return setups;
}

CoderResult run_coder(const IndexedMesh& mesh, const CoderSetup& setup, const GeometryOptions& geometry,
                      const std::string& source, const Decoder& decoder) {
  CoderResult result;
  result.setup = setup;
  ConnectivityOptions options;
  options.coder = setup.coder;
  options.focus = setup.focus;
  options.geometry = geometry;
  ConnectivityStats stats;
  const auto encode_start = std::chrono::steady_clock::now();
  const CodedMesh coded = encode_mesh(mesh, options, nullptr, &stats);
  auto bytes = std::make_shared<std::vector<std::uint8_t>>(write_coded_mesh(coded));
  result.encode_seconds = seconds_since(encode_start);

  // The numbers of `polystream encode --json`, computed the same way.
  const double vertices = double(std::max<std::uint64_t>(1, stats.vertices));
  result.vertices = stats.vertices;
  result.faces = stats.faces;
  result.connectivity_bits = 8.0 * double(coded.connectivity.size());
  result.label_bits = stats.label_bits;
  result.geometry_bits = stats.geometry.bits;
  result.attribute_bytes = coded.attributes.size();
  result.total_bytes = bytes->size();
  result.bpv_connectivity = result.connectivity_bits / vertices;
  result.bpv_geometry = result.geometry_bits / vertices;
  result.bpv_total = 8.0 * double(bytes->size()) / vertices;
  result.splits = stats.splits;
  result.merges = stats.merges;
  result.bytes = bytes;

  try {
    const auto decode_start = std::chrono::steady_clock::now();
    const CodedMesh read = read_coded_mesh(*bytes, source);
    const IndexedMesh decoded = decoder ? decoder(read, source) : decode_mesh(read, source);
    result.decode_seconds = seconds_since(decode_start);
    CompareOptions compare;
    compare.mode = CompareMode::up_to_order;
    if (read.geometry.mode == CodedGeometry::Mode::quantized)
      compare.tolerance = position_tolerance(read.geometry.quantization);
    const MeshComparison comparison = compare_meshes(mesh, decoded, compare);
    result.round_trip = comparison.equal;
    if (!comparison.equal)
      result.message = QStringLiteral("the decoded mesh differs: %1").arg(QString::fromStdString(comparison.first_difference));
  } catch (const std::bad_alloc&) {
    result.message = QStringLiteral("not enough memory to decode");
  } catch (const std::exception& error) {
    result.message = QString::fromStdString(error.what());
  }
  return result;
}

}  // namespace ps::gui
