// The degree coder's traversal section of the connectivity stream (dissertation chapter 4):
// the header, then the symbols, coded in one pass after the encoder's traversal and decoded
// interleaved with the decoder's replay of it.

#include <algorithm>

#include "core/common/error.h"
#include "core/connectivity/degree_coder.h"

namespace ps::connectivity {
namespace {

using namespace degree;

// The face's cycle rotated so that it starts at the complex face's first corner: where that
// corner is in the decoded cycle.
std::uint32_t rotation_of(const SurfaceComplex& complex, std::uint32_t cell, std::span<const std::uint32_t> cycle) {
  const std::uint32_t first = complex.origin[complex.cell_start[cell]];
  const auto at = std::find(cycle.begin(), cycle.end(), first);
  return static_cast<std::uint32_t>(at - cycle.begin());
}

}  // namespace

EncodedTraversal encode_degree(RangeEncoder& encoder, const SurfaceComplex& complex, Focus focus,
                               std::uint64_t corners, bool trace, TraversalNumbering numbering, std::uint8_t revision,
                               bool seal_holes) {
  EncodedTraversal out;
  Encoded encoded =
      encode(complex, focus, trace ? &out.trace : nullptr, {numbering.vertices, numbering.faces}, seal_holes);
  const Header header = Header::of(encoded.symbols, focus, encoded.components, seal_holes);
  const double before = encoder.bits_spent();
  write_header(encoder, header, revision);
  const double after_header = encoder.bits_spent();
  SymbolCoder coder(header, corners, revision);
  out.step_bits.assign(encoded.step_labels.size(), 0.0);
  std::size_t step = 0;
  double sum = 0;
  for (const Symbol& symbol : encoded.symbols) {
    coder.encode(encoder, symbol);
    for (; step < symbol.step; ++step) out.step_bits[step] = sum;  // steps without symbols
    sum = encoder.bits_spent() - after_header;
    out.step_bits[symbol.step] = sum;
  }
  for (++step; step < out.step_bits.size(); ++step) out.step_bits[step] = sum;
  out.label_bits = encoder.bits_spent() - before;
  out.labels = std::move(encoded.step_labels);
  out.components = encoded.components;
  out.holes = encoded.holes;
  out.handles = encoded.merges;
  out.splits = encoded.splits;
  out.merges = encoded.merges;
  for (std::size_t f = 0; f < encoded.face_order.size(); ++f) {
    const std::span<const std::uint32_t> cycle(encoded.cycles.data() + encoded.offsets[f],
                                               encoded.offsets[f + 1] - encoded.offsets[f]);
    out.faces.add(cycle);
    out.cut_face.push_back(encoded.face_order[f]);
    out.rotation.push_back(rotation_of(complex, encoded.face_order[f], cycle));
  }
  return out;
}

DecodedTraversal decode_degree(RangeDecoder& decoder, const TraversalLimits& limits, const StreamPlace& place,
                               bool trace, std::uint8_t revision) {
  DecodedTraversal out;
  TraceRecorder raw;  // vertices in order of creation; renumbered below
  if (trace) {
    TraceHeader header;
    header.coder = "degree";
    header.direction = TraceHeader::Direction::decode;
    header.face_count = limits.faces;
    raw.begin(header);
  }
  const auto fail = [&](const std::string& message) {
    throw Error(place.source, Location::byte(place.offset + decoder.bytes_read()), "degree coder: " + message);
  };
  std::vector<double> bits;
  std::uint32_t vertices = 0;
  std::uint64_t faces = 0, corners = 0, hole_corners = 0, degree_sum = 0;
  const std::uint64_t max_degree_sum = 2 * limits.corners;
  try {
    const Header header = read_header(decoder, revision);
    if (header.components > limits.faces || std::uint64_t(header.components) * 3 > limits.corners)
      fail("more components than the mesh has faces");
    const double base = decoder.bits_spent();
    Machine machine(header.focus, trace ? &raw : nullptr);
    machine.set_seal_holes(header.seal_holes);
    SymbolCoder coder(header, limits.corners, revision);
    // The steps just taken end at this point of the stream (traces only: bits_spent() takes a
    // logarithm, a tenth of the decoding time if done at every step).
    const auto mark = [&] {
      if (trace) bits.resize(machine.trace_steps(), decoder.bits_spent() - base);
    };
    const auto new_vertex = [&](std::uint32_t degree) {
      if (vertices >= limits.corners) fail("more vertices than the mesh has corners");
      degree_sum += degree;
      if (degree > max_degree_sum || degree_sum > max_degree_sum) fail("vertex degrees beyond the mesh's corners");
      return vertices++;
    };
    const auto emit_face = [&] {
      out.faces.add(machine.face_cycle());
      ++faces;
    };
    const auto count_face = [&](std::uint32_t degree, bool hole) {
      if (hole) {
        hole_corners += degree;
        if (hole_corners > limits.corners) fail("holes larger than the mesh's corners");
      } else {
        corners += degree;
        if (faces >= limits.faces) fail("more faces than the mesh declares");
        if (corners > limits.corners) fail("more corners than the mesh declares");
      }
    };
    for (std::uint32_t component = 0; component < header.components; ++component) {
      const std::uint32_t du = coder.decode_vertex(decoder, kInitialVertexContext);
      const double after_u = trace ? decoder.bits_spent() - base : 0.0;
      const std::uint32_t dv = coder.decode_vertex(decoder, kInitialVertexContext);
      const std::uint32_t u = new_vertex(du), v = new_vertex(dv);
      machine.start_component(u, du, v, dv);
      mark();
      if (trace) bits[bits.size() - 2] = after_u;
      while (machine.has_active()) {
        if (decoder.overrun()) fail("the stream ends inside a component");
        if (machine.active_slots() == 0) {
          const bool hole = coder.decode_hole(decoder, machine.focus_sealed());
          count_face(machine.active_nodes(), hole);
          machine.close_boundary(hole, static_cast<std::uint32_t>(faces));
          mark();
          if (!hole) emit_face();
          continue;
        }
        const Chain chain = machine.widen();
        const bool hole = coder.decode_hole(decoder, machine.near_sealed(chain));
        if (hole && header.seal_holes && machine.seal(chain)) continue;
        const std::uint32_t degree = coder.decode_face(decoder, chain.context, chain.width, hole);
        count_face(degree, hole);
        machine.begin_face(chain, degree, hole, static_cast<std::uint32_t>(faces));
        mark();
        while (machine.remaining() > 0) {
          // Within the face too: a damaged degree can declare a face of millions of corners,
          // and adding its vertices past the stream's end cost 17 GB before this check (fuzz_pscm).
          if (decoder.overrun()) fail("the stream ends inside a face");
          switch (coder.decode_op(decoder, machine.stack_size())) {
            case 0: {
              const std::uint32_t d = coder.decode_vertex(decoder, machine.vertex_context_now());
              machine.add(new_vertex(d), d);
              break;
            }
            case 1: {
              const std::uint64_t skip = machine.slots(machine.gap_end());
              const std::uint64_t slots = machine.active_slots() - skip - machine.slots(machine.current());
              if (slots == 0 || slots > 0xFFFFFFFFu) fail("a split without slots to split at");
              const std::uint32_t offset = decoder.decode_uniform(static_cast<std::uint32_t>(slots - 1));
              machine.split(machine.locate_split(static_cast<std::uint32_t>(offset + skip)));
              break;
            }
            default: {
              const std::uint32_t stack = machine.stack_size();
              if (stack == 0) fail("a merge without a stacked boundary");
              const std::uint32_t position = decoder.decode_uniform(stack - 1);
              const std::uint64_t slots = machine.stacked_slots(position);
              if (slots == 0 || slots > 0xFFFFFFFFu) fail("a merge with a boundary without slots");
              const std::uint32_t offset = decoder.decode_uniform(static_cast<std::uint32_t>(slots - 1));
              machine.merge(machine.locate_merge(position, offset));
              break;
            }
          }
          mark();
        }
        machine.end_face();
        if (!hole) emit_face();
      }
    }
  } catch (const Inconsistent& inconsistent) {
    fail(inconsistent.what);
  }
  decoder.require_intact(place.source, place.offset, "degree coded connectivity");
  if (trace) raw.end();

  // Vertices by first reference along the faces, as the encoder's side numbers them.
  const std::vector<std::uint32_t> order = renumber_by_first_reference(out.faces, vertices);
  out.cut_vertex_count = static_cast<std::uint32_t>(order.size());
  out.step_bits = std::move(bits);
  if (trace) {
    std::vector<std::uint32_t> canonical(vertices, kNoTraceId);
    for (std::uint32_t c = 0; c < order.size(); ++c) canonical[order[c]] = c;
    TraceRecorder::Replay replay;
    replay.vertex_map = canonical;
    replay.bits = out.step_bits;
    raw.replay(out.trace, replay);
  }
  return out;
}

}  // namespace ps::connectivity
