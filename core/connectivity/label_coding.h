#pragma once
// Entropy coding of the coders' label sequences (internal header).
//
// Face Fixer, encoder order (section 3.2): an adaptive order-3 arithmetic coder over eight
// labels F3, F4, F5, Fc, R, L, S, E. A face of degree n > 5 is F5 followed by n - 5 labels
// Fc; a hole Hn is F4 L followed by n - 3, a handle M(i, k, l) is F4 E followed by i, k and
// l - 1, integers in variable-size (escape) coding. This works because F is never followed by
// L or E. The decoder decompresses every label first and then runs the reverse traversal.
//
// Face Fixer, decoder order (section 3.7, hindsight): the labels are compressed in the order
// the decoder consumes them, interleaved with the reverse traversal, so the decoder's state
// tells what is possible: symbols that cannot occur are disabled (only E without an active
// boundary; Fn only when the boundary has at least n edges; S only with a stacked boundary;
// no F or H right after undoing an L or E), and the integers of H and M are coded as uniform
// integers in the ranges the state allows (hole size in [3, boundary length]; handle stack
// position in [0, stack size], length l in [1, boundary length - 1], gate offset k in [0, l]).
// Ten symbols, order 3: F3, F4, F5, F6+ (then n - 6, escape-coded), R, L, S, E, H, M.
//
// Edgebreaker: order-3 over C, L, E, R, S, M; M's integers escape-coded.
//
// Every writer returns the cost of each label in bits (from RangeEncoder::bits_spent()), in
// encoder order, for traces; readers do the same from RangeDecoder::bits_spent().

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/coding/coding.h"
#include "core/connectivity/edgebreaker.h"
#include "core/connectivity/face_fixer.h"

namespace ps::connectivity {

class LabelModel;

// --- Face Fixer, encoder order -------------------------------------------------------------
// Component sizes, then the labels.
// revision: the connectivity revision (connectivity.h), which chooses the label models.
std::vector<double> write_face_fixer_labels(RangeEncoder& encoder, const face_fixer::Code& code, std::uint8_t revision);

struct FaceFixerLabels {
  std::vector<face_fixer::Label> labels;
  std::vector<std::uint32_t> component_sizes;
  std::vector<double> bits;  // per label, encoder order
};
// Reads at most max_labels labels in all; throws ps::Error(source, byte offset) on nonsense.
FaceFixerLabels read_face_fixer_labels(RangeDecoder& decoder, std::uint64_t max_labels, const std::string& source,
                                       std::uint64_t stream_offset, std::uint8_t revision);

// --- Face Fixer, decoder order ------------------------------------------------------------
std::vector<double> write_face_fixer_labels_decoder_order(RangeEncoder& encoder, const face_fixer::Code& code,
                                                         std::uint8_t revision);

// Component sizes (read by read_component_sizes first), then labels pulled by the decoder.
class DecoderOrderLabelSource final : public face_fixer::LabelSource {
 public:
  // component_sizes: as read_component_sizes returned them (they size revision 2's tables).
  DecoderOrderLabelSource(RangeDecoder& decoder, std::string source, std::uint64_t stream_offset, std::uint8_t revision,
                          const std::vector<std::uint32_t>& component_sizes);
  ~DecoderOrderLabelSource() override;
  face_fixer::Label next(const face_fixer::DecoderView& view) override;
  Location where() const override;
  const std::string& source() const override { return source_; }
  // Bits per label in the order they were read (decoder order).
  const std::vector<double>& bits() const { return bits_; }

 private:
  RangeDecoder& decoder_;
  std::string source_;
  std::uint64_t stream_offset_;
  std::unique_ptr<LabelModel> symbols_;
  EscapeIntegerModel large_faces_;
  std::vector<double> bits_;
};

// Component count and sizes (escape-coded), shared by all traversal sections.
void write_component_sizes(RangeEncoder& encoder, const std::vector<std::uint32_t>& sizes);
std::vector<std::uint32_t> read_component_sizes(RangeDecoder& decoder, std::uint64_t max_labels,
                                                const std::string& source, std::uint64_t stream_offset);

// --- Edgebreaker --------------------------------------------------------------------------
// revision: as for Face Fixer (revision 2 mixes contexts; 0 and 1 share one stream).
std::vector<double> write_edgebreaker_labels(RangeEncoder& encoder, const edgebreaker::Code& code, std::uint8_t revision);
struct EdgebreakerLabels {
  std::vector<edgebreaker::Label> labels;
  std::vector<std::uint32_t> component_sizes;
  std::vector<double> bits;
};
EdgebreakerLabels read_edgebreaker_labels(RangeDecoder& decoder, std::uint64_t max_labels, const std::string& source,
                                          std::uint64_t stream_offset, std::uint8_t revision);

}  // namespace ps::connectivity
