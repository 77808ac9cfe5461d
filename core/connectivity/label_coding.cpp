// Label sequences to bits and back: Face Fixer in encoder order (section 3.2) and in decoder
// order (section 3.7), Edgebreaker order-3 (section 2.5 / Table 3.3's "aac-3").

#include "core/connectivity/label_coding.h"

#include "core/connectivity/label_model.h"

#include <stdexcept>

namespace ps::connectivity {
namespace {

namespace ff = face_fixer;
namespace eb = edgebreaker;

// Encoder-order Face Fixer alphabet (section 3.2).
enum EncoderSymbol : std::uint32_t { kF3, kF4, kF5, kFc, kR, kL, kS, kE, kEncoderSymbols };
// Decoder-order alphabet (section 3.7).
enum DecoderSymbol : std::uint32_t { dF3, dF4, dF5, dF6, dR, dL, dS, dE, dH, dM, kDecoderSymbols };
// Edgebreaker alphabet, in the order of edgebreaker::Op.
constexpr std::uint32_t kEdgebreakerSymbols = 6;
constexpr unsigned kOrder = 3;

// How Face Fixer's label decisions learn in each connectivity revision (label_model.h):
// revision 1 after every bit, revision 2 by context mixing of orders 1 to 24.
LabelModel::Adaptation face_fixer_adaptation(std::uint8_t revision) {
  return revision >= 2 ? LabelModel::Adaptation::mixing
         : revision == 1 ? LabelModel::Adaptation::per_bit
                         : LabelModel::Adaptation::periodic;
}

// The binary trees (label_model.h), most frequent labels first. `labels`, the label count
// both sides know from the component sizes, sizes revision 2's tables.
LabelModel encoder_order_model(std::uint8_t revision, std::uint64_t labels) {
  return LabelModel(kEncoderSymbols, kOrder, LabelModel::chain({kR, kF4, kF3, kF5, kFc, kL, kE, kS}),
                    face_fixer_adaptation(revision), labels);
}
LabelModel decoder_order_model(std::uint8_t revision, std::uint64_t labels) {
  return LabelModel(kDecoderSymbols, kOrder, LabelModel::chain({dR, dF4, dF3, dF5, dF6, dL, dE, dS, dH, dM}),
                    face_fixer_adaptation(revision), labels);
}

std::uint64_t label_total(const std::vector<std::uint32_t>& component_sizes) {
  std::uint64_t total = 0;
  for (const std::uint32_t size : component_sizes) total += size;
  return total;
}
// Edgebreaker's stream is the same in revisions 0 and 1; revision 2 mixes contexts.
LabelModel edgebreaker_model(std::uint8_t revision, std::uint64_t labels) {
  using eb::Op;
  const auto s = [](Op op) { return static_cast<std::uint32_t>(op); };
  return LabelModel(kEdgebreakerSymbols, kOrder, LabelModel::chain({s(Op::C), s(Op::R), s(Op::L), s(Op::E), s(Op::S), s(Op::M)}),
                    revision >= 2 ? LabelModel::Adaptation::mixing : LabelModel::Adaptation::periodic, labels);
}

[[noreturn]] void corrupt(const std::string& source, std::uint64_t offset, const RangeDecoder& decoder,
                          const std::string& message) {
  throw Error(source, Location::byte(offset + decoder.bytes_read()), message);
}

}  // namespace

void write_component_sizes(RangeEncoder& encoder, const std::vector<std::uint32_t>& sizes) {
  EscapeIntegerModel model;
  model.encode(encoder, static_cast<std::uint32_t>(sizes.size()));
  for (const std::uint32_t size : sizes) model.encode(encoder, size - 1);
}

std::vector<std::uint32_t> read_component_sizes(RangeDecoder& decoder, std::uint64_t max_labels,
                                                const std::string& source, std::uint64_t stream_offset) {
  EscapeIntegerModel model;
  const std::uint32_t count = model.decode(decoder);
  decoder.require_intact(source, stream_offset, "connectivity component count");
  if (count > max_labels) corrupt(source, stream_offset, decoder, "more components than the mesh can have");
  std::vector<std::uint32_t> sizes;
  std::uint64_t total = 0;
  for (std::uint32_t c = 0; c < count; ++c) {
    const std::uint64_t size = std::uint64_t(model.decode(decoder)) + 1;
    total += size;
    if (total > max_labels) corrupt(source, stream_offset, decoder, "more labels than the mesh can have");
    sizes.push_back(static_cast<std::uint32_t>(size));
    decoder.require_intact(source, stream_offset, "connectivity component sizes");
  }
  return sizes;
}

// --- Face Fixer, encoder order -------------------------------------------------------------

std::vector<double> write_face_fixer_labels(RangeEncoder& encoder, const ff::Code& code, std::uint8_t revision) {
  write_component_sizes(encoder, code.component_sizes);
  LabelModel symbols = encoder_order_model(revision, label_total(code.component_sizes));
  EscapeIntegerModel holes, stack_positions, offsets, lengths, grid_right, grid_left, grid_height;
  std::vector<double> bits;
  bits.reserve(code.labels.size());
  for (std::size_t t = 0; t < code.labels.size(); ++t) {
    const ff::Label& label = code.labels[t];
    const double before = encoder.bits_spent();
    switch (label.op) {
      case ff::Op::F:
        if (label.n < 3) throw std::logic_error("face fixer: face of degree below 3");
        if (label.n == 4 && t + 1 < code.labels.size() &&
            (code.labels[t + 1].op == ff::Op::L || code.labels[t + 1].op == ff::Op::E))
          throw Error("face fixer: F4 followed by L or E cannot be coded (the mesh is not a manifold)");
        if (label.n == 3) {
          symbols.encode(encoder, kF3);
        } else if (label.n == 4) {
          symbols.encode(encoder, kF4);
        } else {
          symbols.encode(encoder, kF5);
          for (std::uint32_t extra = 5; extra < label.n; ++extra) symbols.encode(encoder, kFc);
        }
        break;
      case ff::Op::R: symbols.encode(encoder, kR); break;
      case ff::Op::L: symbols.encode(encoder, kL); break;
      case ff::Op::S: symbols.encode(encoder, kS); break;
      case ff::Op::E: symbols.encode(encoder, kE); break;
      case ff::Op::H:
        symbols.encode(encoder, kF4);
        symbols.encode(encoder, kL);
        holes.encode(encoder, label.n - 3);
        break;
      case ff::Op::M:
        symbols.encode(encoder, kF4);
        symbols.encode(encoder, kE);
        stack_positions.encode(encoder, label.i);
        offsets.encode(encoder, label.k);
        lengths.encode(encoder, label.l - 1);
        break;
      case ff::Op::Q:
        symbols.encode(encoder, kF3);
        symbols.encode(encoder, kE);
        grid_right.encode(encoder, label.i);
        grid_left.encode(encoder, label.k);
        grid_height.encode(encoder, label.n - 1);
        break;
    }
    bits.push_back(encoder.bits_spent() - before);
  }
  return bits;
}

FaceFixerLabels read_face_fixer_labels(RangeDecoder& decoder, std::uint64_t max_labels, const std::string& source,
                                       std::uint64_t stream_offset, std::uint8_t revision) {
  FaceFixerLabels out;
  out.component_sizes = read_component_sizes(decoder, max_labels, source, stream_offset);
  const std::uint64_t total = label_total(out.component_sizes);
  LabelModel symbols = encoder_order_model(revision, total);
  EscapeIntegerModel holes, stack_positions, offsets, lengths, grid_right, grid_left, grid_height;
  out.labels.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(total, 1u << 20)));
  // A symbol read ahead (after F4 or F5) that starts the next label, and the bit reading
  // before it, so each label is charged what the encoder charged it.
  bool pending = false;
  std::uint32_t pending_symbol = 0;
  double mark = decoder.bits_spent();
  const auto read_integer = [&](EscapeIntegerModel& model, std::uint32_t limit) {
    const std::uint32_t value = model.decode(decoder);
    if (value > limit) corrupt(source, stream_offset, decoder, "Face Fixer label integer out of range");
    return value;
  };
  for (std::uint64_t t = 0; t < total; ++t) {
    const double before = mark;
    std::uint32_t symbol;
    if (pending) {
      symbol = pending_symbol;
      pending = false;
    } else {
      symbol = symbols.decode(decoder);
    }
    ff::Label label;
    const bool last = t + 1 == total;
    // Reads the next symbol; when it starts the next label, keeps it pending.
    const auto peek = [&]() {
      const double at = decoder.bits_spent();
      pending_symbol = symbols.decode(decoder);
      pending = true;
      return at;
    };
    switch (symbol) {
      case kF3: {
        // F3 E is a quad grid (section 3.3); F3 L is reserved.
        label = {ff::Op::F, 3};
        if (last) break;
        const double at = peek();
        if (pending_symbol == kE) {
          pending = false;
          label.op = ff::Op::Q;
          label.i = read_integer(grid_right, 0xFFFF);
          label.k = read_integer(grid_left, 0xFFFF);
          label.n = read_integer(grid_height, 0xFFFF) + 1;
        } else if (pending_symbol == kL) {
          corrupt(source, stream_offset, decoder, "reserved Face Fixer label F3 L");
        } else {
          mark = at;
        }
        break;
      }
      case kF4: {
        if (last) {
          label = {ff::Op::F, 4};
          break;
        }
        const double at = peek();
        if (pending_symbol == kL) {
          pending = false;
          label = {ff::Op::H, read_integer(holes, 0xFFFFFFF0u) + 3};
        } else if (pending_symbol == kE) {
          pending = false;
          label.op = ff::Op::M;
          label.i = read_integer(stack_positions, 0xFFFFFFF0u);
          label.k = read_integer(offsets, 0xFFFFFFF0u);
          label.l = read_integer(lengths, 0xFFFFFFF0u) + 1;
        } else {
          label = {ff::Op::F, 4};
          mark = at;
        }
        break;
      }
      case kF5: {
        label = {ff::Op::F, 5};
        while (!last) {
          const double at = peek();
          if (pending_symbol != kFc) {
            mark = at;
            break;
          }
          pending = false;
          if (++label.n > max_labels) corrupt(source, stream_offset, decoder, "face larger than the mesh");
        }
        break;
      }
      case kFc: corrupt(source, stream_offset, decoder, "Face Fixer continuation label Fc outside a face");
      case kR: label.op = ff::Op::R; break;
      case kL: label.op = ff::Op::L; break;
      case kS: label.op = ff::Op::S; break;
      case kE: label.op = ff::Op::E; break;
      default: corrupt(source, stream_offset, decoder, "unknown Face Fixer label");
    }
    if (!pending) mark = decoder.bits_spent();
    out.labels.push_back(label);
    out.bits.push_back(mark - before);
    decoder.require_intact(source, stream_offset, "Face Fixer labels");
  }
  return out;
}

// --- Face Fixer, decoder order -------------------------------------------------------------

namespace {

// The symbols the decoder's state allows (bit s = symbol s).
std::uint64_t allowed_by_state(const ff::DecoderView& view) {
  if (view.active_size == 0) return 1ull << dE;
  std::uint64_t allowed = (1ull << kDecoderSymbols) - 1;
  const auto off = [&](std::uint32_t symbol) { allowed &= ~(1ull << symbol); };
  const std::uint32_t size = view.active_size;
  if (size < 3) off(dF3);
  if (size < 4) off(dF4);
  if (size < 5) off(dF5);
  if (size < 6) off(dF6);
  if (size < 3) off(dH);
  if (size < 2) off(dM);
  if (view.stack_size == 0) off(dS);
  if (view.has_after && (view.after == ff::Op::L || view.after == ff::Op::E)) {
    off(dF3);
    off(dF4);
    off(dF5);
    off(dF6);
    off(dH);
  }
  return allowed;
}

std::uint32_t decoder_symbol(const ff::Label& label) {
  switch (label.op) {
    case ff::Op::F: return label.n == 3 ? dF3 : label.n == 4 ? dF4 : label.n == 5 ? dF5 : dF6;
    case ff::Op::R: return dR;
    case ff::Op::L: return dL;
    case ff::Op::S: return dS;
    case ff::Op::E: return dE;
    case ff::Op::H: return dH;
    case ff::Op::M: return dM;
    case ff::Op::Q: break;
  }
  throw std::logic_error("face fixer: quad grids are not coded in decoder order");
}

}  // namespace

std::vector<double> write_face_fixer_labels_decoder_order(RangeEncoder& encoder, const ff::Code& code,
                                                         std::uint8_t revision) {
  write_component_sizes(encoder, code.component_sizes);
  LabelModel symbols = decoder_order_model(revision, label_total(code.component_sizes));
  EscapeIntegerModel large_faces;
  std::vector<double> bits(code.labels.size());
  for (std::size_t t = code.labels.size(); t-- > 0;) {
    const ff::Label& label = code.labels[t];
    const ff::DecoderView& view = code.views[t];
    const double before = encoder.bits_spent();
    symbols.encode(encoder, decoder_symbol(label), allowed_by_state(view));
    if (label.op == ff::Op::F && label.n >= 6) large_faces.encode(encoder, label.n - 6);
    if (label.op == ff::Op::H) encoder.encode_uniform(label.n - 3, view.active_size - 3);
    if (label.op == ff::Op::M) {
      encoder.encode_uniform(label.i, view.stack_size);
      encoder.encode_uniform(label.l - 1, view.active_size - 2);
      encoder.encode_uniform(label.k, label.l);
    }
    bits[t] = encoder.bits_spent() - before;
  }
  return bits;
}

DecoderOrderLabelSource::DecoderOrderLabelSource(RangeDecoder& decoder, std::string source, std::uint64_t stream_offset,
                                                 std::uint8_t revision, const std::vector<std::uint32_t>& component_sizes)
    : decoder_(decoder),
      source_(std::move(source)),
      stream_offset_(stream_offset),
      symbols_(std::make_unique<LabelModel>(decoder_order_model(revision, label_total(component_sizes)))) {}

DecoderOrderLabelSource::~DecoderOrderLabelSource() = default;

Location DecoderOrderLabelSource::where() const { return Location::byte(stream_offset_ + decoder_.bytes_read()); }

ff::Label DecoderOrderLabelSource::next(const ff::DecoderView& view) {
  const double before = decoder_.bits_spent();
  const std::uint32_t symbol = symbols_->decode(decoder_, allowed_by_state(view));
  ff::Label label;
  switch (symbol) {
    case dF3: label = {ff::Op::F, 3}; break;
    case dF4: label = {ff::Op::F, 4}; break;
    case dF5: label = {ff::Op::F, 5}; break;
    case dF6: {
      const std::uint32_t extra = large_faces_.decode(decoder_);
      if (extra > view.active_size - 6) corrupt(source_, stream_offset_, decoder_, "face longer than the boundary");
      label = {ff::Op::F, extra + 6};
      break;
    }
    case dR: label.op = ff::Op::R; break;
    case dL: label.op = ff::Op::L; break;
    case dS: label.op = ff::Op::S; break;
    case dE: label.op = ff::Op::E; break;
    case dH: label = {ff::Op::H, decoder_.decode_uniform(view.active_size - 3) + 3}; break;
    case dM:
      label.op = ff::Op::M;
      label.i = decoder_.decode_uniform(view.stack_size);
      label.l = decoder_.decode_uniform(view.active_size - 2) + 1;
      label.k = decoder_.decode_uniform(label.l);
      break;
    default: corrupt(source_, stream_offset_, decoder_, "unknown Face Fixer label");
  }
  decoder_.require_intact(source_, stream_offset_, "Face Fixer labels");
  bits_.push_back(decoder_.bits_spent() - before);
  return label;
}

// --- Edgebreaker -----------------------------------------------------------------------------

std::vector<double> write_edgebreaker_labels(RangeEncoder& encoder, const eb::Code& code, std::uint8_t revision) {
  write_component_sizes(encoder, code.component_sizes);
  LabelModel symbols = edgebreaker_model(revision, label_total(code.component_sizes));
  EscapeIntegerModel stack_positions, offsets, lengths;
  std::vector<double> bits;
  bits.reserve(code.labels.size());
  for (const eb::Label& label : code.labels) {
    const double before = encoder.bits_spent();
    symbols.encode(encoder, static_cast<std::uint32_t>(label.op));
    if (label.op == eb::Op::M) {
      stack_positions.encode(encoder, label.i);
      offsets.encode(encoder, label.k);
      lengths.encode(encoder, label.l - 1);
    }
    bits.push_back(encoder.bits_spent() - before);
  }
  return bits;
}

EdgebreakerLabels read_edgebreaker_labels(RangeDecoder& decoder, std::uint64_t max_labels, const std::string& source,
                                          std::uint64_t stream_offset, std::uint8_t revision) {
  EdgebreakerLabels out;
  out.component_sizes = read_component_sizes(decoder, max_labels, source, stream_offset);
  const std::uint64_t total = label_total(out.component_sizes);
  LabelModel symbols = edgebreaker_model(revision, total);
  EscapeIntegerModel stack_positions, offsets, lengths;
  out.labels.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(total, 1u << 20)));
  for (std::uint64_t t = 0; t < total; ++t) {
    const double before = decoder.bits_spent();
    eb::Label label;
    label.op = static_cast<eb::Op>(symbols.decode(decoder));
    if (label.op == eb::Op::M) {
      label.i = stack_positions.decode(decoder);
      label.k = offsets.decode(decoder);
      label.l = lengths.decode(decoder);
      if (label.l >= 0xFFFFFFF0u) corrupt(source, stream_offset, decoder, "Edgebreaker handle length out of range");
      label.l += 1;
    }
    decoder.require_intact(source, stream_offset, "Edgebreaker labels");
    out.labels.push_back(label);
    out.bits.push_back(decoder.bits_spent() - before);
  }
  return out;
}

}  // namespace ps::connectivity
