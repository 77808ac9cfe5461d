#pragma once
// The compression view's measurements (issue #7): one mesh encoded with one coder at one
// precision, the numbers `polystream encode --json` reports for it, timed, and the round trip
// checked: the container read back and decoded, and the decoded mesh compared with the input
// by core/analysis compare_meshes (up to element order, since decoding renumbers; faces and
// vertex cycles exact, positions within half a grid step plus the rounding of the decoded
// expression, or bit-exact when lossless). Plain functions, run on a worker thread.

#include <QString>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/connectivity/connectivity.h"
#include "core/mesh/mesh.h"

namespace ps::gui {

struct CoderSetup {
  ConnectivityCoder coder = ConnectivityCoder::degree;
  ConnectivityOptions::Focus focus = ConnectivityOptions::Focus::zero_or_one_slot;  // degree only
  QString name;  // "degree (zero-or-one)", "facefixer", ...
};
// Every coder, the degree coder once per focus strategy (its default first).
std::vector<CoderSetup> compression_coders();

struct CoderResult {
  CoderSetup setup;
  std::uint64_t vertices = 0, faces = 0;
  double connectivity_bits = 0;  // 8 * connectivity stream bytes
  double label_bits = 0;
  double geometry_bits = 0;      // 8 * geometry section bytes
  std::uint64_t attribute_bytes = 0;  // the raw attribute section (`encode --json` attribute_bytes)
  std::uint64_t total_bytes = 0;  // the whole container
  double bpv_connectivity = 0, bpv_geometry = 0, bpv_total = 0;
  std::uint64_t splits = 0, merges = 0;
  double encode_seconds = 0;  // encode_mesh + write_coded_mesh (as `encode --json`)
  double decode_seconds = 0;  // read_coded_mesh + decode_mesh
  bool round_trip = false;
  QString message;  // why the round trip failed
  std::shared_ptr<const std::vector<std::uint8_t>> bytes;  // the container, for Save
};

// How the round trip decodes: decode_mesh, unless a test substitutes another.
using Decoder = std::function<IndexedMesh(const CodedMesh& coded, const std::string& source)>;

// `geometry` says the precision (bits or lossless). Throws ps::Error when encoding fails;
// a failed decode or comparison is a result with round_trip false and its message.
CoderResult run_coder(const IndexedMesh& mesh, const CoderSetup& setup, const GeometryOptions& geometry,
                      const std::string& source, const Decoder& decoder = {});

}  // namespace ps::gui
