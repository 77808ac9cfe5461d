// ContextMixingModel (core/coding/context_mixing.h): exact round trips, what mixing long
// contexts buys on structured sequences, the cost on a memoryless source, misuse checks and
// table sizes bounded whatever the caller claims.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "core/coding/coding.h"
#include "tests/core/coding_test_support.h"

namespace ps {
namespace {

// Symbols coded as a chain: decision d asks "is it symbol d?" (the last two share one).
void encode_symbol(ContextMixingModel& model, RangeEncoder& encoder, std::uint32_t symbol, std::uint32_t symbols) {
  for (std::uint32_t d = 0; d + 1 < symbols; ++d) {
    const bool stop = symbol == d;
    model.encode(encoder, d, !stop);
    if (stop) break;
  }
  model.push(symbol);
}

std::uint32_t decode_symbol(ContextMixingModel& model, RangeDecoder& decoder, std::uint32_t symbols) {
  std::uint32_t symbol = 0;
  while (symbol + 1 < symbols && model.decode(decoder, symbol)) ++symbol;
  model.push(symbol);
  return symbol;
}

// Codes the sequence, checks the round trip, returns the coded bits.
double round_trip_bits(const std::vector<std::uint32_t>& sequence, std::uint32_t symbols) {
  RangeEncoder encoder;
  ContextMixingModel model(symbols, symbols - 1, sequence.size());
  for (const std::uint32_t s : sequence) encode_symbol(model, encoder, s, symbols);
  const std::vector<std::uint8_t> bytes = encoder.finish();
  RangeDecoder decoder(bytes);
  ContextMixingModel same(symbols, symbols - 1, sequence.size());
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const std::uint32_t s = decode_symbol(same, decoder, symbols);
    if (s != sequence[i]) {
      ADD_FAILURE() << "symbol " << i << ": " << s << " instead of " << sequence[i];
      return 0;
    }
  }
  EXPECT_TRUE(decoder.consumed_exactly());
  return 8.0 * double(bytes.size());
}

TEST(ContextMixingModel, RandomSequencesRoundTripAndCostCloseToTheirEntropy) {
  coding_test::Rng random(11);
  for (const std::uint32_t symbols : {2u, 5u, 8u, 16u}) {
    std::vector<double> weights;
    for (std::uint32_t s = 0; s < symbols; ++s) weights.push_back(1.0 / double(s + 1));
    coding_test::Sampler sampler(weights);
    std::vector<std::uint32_t> sequence(20000);
    for (std::uint32_t& s : sequence) s = sampler(random);
    const double bits = round_trip_bits(sequence, symbols);
    // A memoryless source gives the long orders nothing to find: they must not cost more
    // than a few percent over its order-0 entropy while the mixer learns to ignore them.
    const double entropy = coding_test::empirical_entropy_bits(sequence);
    EXPECT_LT(bits, 1.05 * entropy + 128) << symbols;
  }
}

TEST(ContextMixingModel, LongPeriodicStructureCostsAlmostNothing) {
  // A period of 20 symbols that every order up to 3 sees as ambiguous (each 3-symbol window
  // of the pattern is followed by different symbols elsewhere in it): an order-3 model keeps
  // paying, the orders 12 and 24 learn it after a few periods.
  const std::vector<std::uint32_t> period = {1, 0, 1, 0, 1, 0, 2, 1, 0, 1, 0, 1, 0, 1, 0, 3, 1, 0, 1, 0};
  std::vector<std::uint32_t> sequence;
  for (int repeat = 0; repeat < 500; ++repeat) sequence.insert(sequence.end(), period.begin(), period.end());
  const double mixed = round_trip_bits(sequence, 4);
  EXPECT_LT(mixed / double(sequence.size()), 0.05);

  RangeEncoder encoder;
  ContextSymbolModel order3(4, 3);
  for (const std::uint32_t s : sequence) order3.encode(encoder, s);
  const double order3_bits = 8.0 * double(encoder.finish().size());
  EXPECT_LT(mixed * 4, order3_bits);
}

TEST(ContextMixingModel, DecodingNoiseNeverLeavesTheAlphabet) {
  coding_test::Rng random(3);
  std::vector<std::uint8_t> noise(4096);
  for (std::uint8_t& b : noise) b = static_cast<std::uint8_t>(random.below(256));
  RangeDecoder decoder(noise);
  ContextMixingModel model(8, 7, 1u << 30);  // a hostile count: tables stay capped
  for (int i = 0; i < 20000; ++i) ASSERT_LT(decode_symbol(model, decoder, 8), 8u);
}

TEST(ContextMixingModel, RefusesSymbolAndDecisionCountsOutOfRange) {
  EXPECT_THROW(ContextMixingModel(1, 1, 10), std::logic_error);
  EXPECT_THROW(ContextMixingModel(17, 16, 10), std::logic_error);
  EXPECT_THROW(ContextMixingModel(8, 0, 10), std::logic_error);
  EXPECT_THROW(ContextMixingModel(8, 17, 10), std::logic_error);
  EXPECT_NO_THROW(ContextMixingModel(16, 16, 0));
}

}  // namespace
}  // namespace ps
