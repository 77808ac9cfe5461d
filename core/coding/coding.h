#pragma once
// Entropy coding for every Polystream connectivity and geometry coder (dissertation section
// 2.2 "Arithmetic Coding"; section 3.2 codes Face Fixer labels order-3; chapter 4 codes degrees
// in contexts with impossible entries disabled).
//
//   RangeEncoder / RangeDecoder   the 32-bit carry-propagating range coder (Said's FastAC
//                                 design), raw bits and uniform integers in [0, n]
//   SymbolModel                   adaptive multi-symbol model with disabling
//   BitModel                      adaptive binary model
//   FastBitModel                  adaptive binary model learning after every bit
//   ContextSymbolModel            order-k context modelling over SymbolModels
//   ContextMixingModel            binary decisions predicted from orders 1-24 of a symbol
//                                 history, mixed (context mixing)
//   EscapeIntegerModel            variable-size integers with escape coding
//   LazyModelTable                a table of models made on first use (wide contexts)
//
// Typical use:
//   RangeEncoder encoder;
//   ContextSymbolModel labels(8, 3);
//   for (auto label : sequence) labels.encode(encoder, label);
//   std::vector<std::uint8_t> bytes = encoder.finish();
//
//   RangeDecoder decoder(bytes);
//   ContextSymbolModel labels_in(8, 3);
//   for (std::size_t i = 0; i < count; ++i) out.push_back(labels_in.decode(decoder));
//   decoder.require_intact(file, stream_offset, "connectivity labels");
//
// Bits per step for traces: RangeEncoder::bits_spent() and RangeDecoder::bits_spent() give the
// same fractional reading at the same point of a stream; differences are the cost of a step.
// Hostile input: decoders never read outside their span and never return an out-of-range or
// disabled symbol; check require_intact() after decoding. Misuse by the caller (encoding a
// disabled symbol, a value above its range) throws std::logic_error.
// Every model's adaptation schedule is part of the bitstream format (tests freeze golden bytes).

#include "core/coding/bit_model.h"
#include "core/coding/fast_bit_model.h"
#include "core/coding/context_mixing.h"
#include "core/coding/context_model.h"
#include "core/coding/integer_model.h"
#include "core/coding/lazy_model_table.h"
#include "core/coding/range_coder.h"
#include "core/coding/symbol_model.h"
