// Round trips of every entropy-coding model kind, alone and mixed; disabling; uniform integers;
// escape-coded integers; the bit-cost estimate.
#include "core/coding/coding.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tests/core/coding_test_support.h"

namespace ps {
namespace {

using coding_test::Rng;
using coding_test::Sampler;

// Skewed weights: symbol i has weight 1 / (i + 1)^skew.
std::vector<double> zipf(std::uint32_t n, double skew) {
  std::vector<double> w(n);
  for (std::uint32_t i = 0; i < n; ++i) w[i] = 1.0 / std::pow(i + 1.0, skew);
  return w;
}

TEST(RangeCoder, EmptyStreamIsTwoBytesAndDecodesCleanly) {
  RangeEncoder encoder;
  EXPECT_DOUBLE_EQ(encoder.bits_spent(), 32.0 - std::log2(4294967295.0));
  const std::vector<std::uint8_t> bytes = encoder.finish();
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0, 0}));
  RangeDecoder decoder(bytes);
  EXPECT_TRUE(decoder.intact());
  EXPECT_TRUE(decoder.consumed_exactly());
}

TEST(RangeCoder, AppendsAfterAPrefixAndDecodesFromIt) {
  RangeEncoder encoder(std::vector<std::uint8_t>{'P', 'S'});
  for (std::uint32_t i = 0; i < 1000; ++i) encoder.encode_bits(0xFFFFFFFFu - i, 32);  // carries
  const std::vector<std::uint8_t> bytes = encoder.finish();
  ASSERT_GE(bytes.size(), 4002u);
  EXPECT_EQ(bytes[0], 'P');
  EXPECT_EQ(bytes[1], 'S');
  RangeDecoder decoder{std::span<const std::uint8_t>(bytes).subspan(2)};
  for (std::uint32_t i = 0; i < 1000; ++i) ASSERT_EQ(decoder.decode_bits(32), 0xFFFFFFFFu - i);
  EXPECT_TRUE(decoder.consumed_exactly());
}

TEST(RangeCoder, RawBitsRoundTripForEveryWidth) {
  Rng rng(1);
  std::vector<std::pair<std::uint32_t, unsigned>> values;
  for (int i = 0; i < 20000; ++i) {
    const unsigned bits = rng.below(33);
    const std::uint32_t value = bits == 0 ? 0 : static_cast<std::uint32_t>(rng.next() >> (64 - bits));
    values.emplace_back(value, bits);
  }
  RangeEncoder encoder;
  double total_bits = 0;
  for (auto [value, bits] : values) {
    encoder.encode_bits(value, bits);
    total_bits += bits;
  }
  const std::vector<std::uint8_t> bytes = encoder.finish();
  EXPECT_LE(bytes.size() * 8.0, total_bits * 1.001 + 32);
  RangeDecoder decoder(bytes);
  for (auto [value, bits] : values) ASSERT_EQ(decoder.decode_bits(bits), value);
  EXPECT_TRUE(decoder.consumed_exactly());
}

TEST(RangeCoder, UniformIntegersRoundTripAcrossRangesAndCostLog2) {
  const std::uint32_t maxima[] = {0,           1,
                                  2,           3,
                                  4,           5,
                                  7,           100,
                                  255,         256,
                                  1000,        65534,
                                  65535,       65536,
                                  65537,       100000,
                                  1u << 24,    (1u << 31) - 1,
                                  1u << 31,    (1u << 31) + 1,
                                  3000000000u, 0xFFFFFFFEu,
                                  0xFFFFFFFFu};
  for (std::uint32_t max : maxima) {
    Rng rng(max);
    std::vector<std::uint32_t> values = {0, max, max / 2};
    for (int i = 0; i < 3000; ++i)
      values.push_back(static_cast<std::uint32_t>(rng.next() % (std::uint64_t{max} + 1)));
    RangeEncoder encoder;
    for (std::uint32_t v : values) encoder.encode_uniform(v, max);
    const double ideal = static_cast<double>(values.size()) * std::log2(static_cast<double>(max) + 1.0);
    const double spent = encoder.bits_spent();
    const std::vector<std::uint8_t> bytes = encoder.finish();
    EXPECT_NEAR(spent, ideal, ideal * 0.0005 + 0.5) << "max " << max;
    RangeDecoder decoder(bytes);
    for (std::uint32_t v : values) ASSERT_EQ(decoder.decode_uniform(max), v) << "max " << max;
    EXPECT_TRUE(decoder.consumed_exactly()) << "max " << max;
  }
}

TEST(RangeCoder, BitsSpentTracksEachSymbolsInformation) {
  SymbolModel model(5);
  RangeEncoder encoder;
  Rng rng(7);
  Sampler sample(zipf(5, 1.5));
  double previous = encoder.bits_spent();
  double sum = 0;
  for (int i = 0; i < 5000; ++i) {
    const std::uint32_t s = sample(rng);
    const double expected = -std::log2(model.probability(s));
    model.encode(encoder, s);
    const double now = encoder.bits_spent();
    // The coder scales by length >> 16, so a symbol costs up to -log2(1 - 2^-8) = 0.0056 bits
    // more than -log2 of its 16-bit probability; the last symbol also gets the rounding
    // remainder (up to 2^-8 of the range) and may cost less.
    if (s != 4)
      ASSERT_NEAR(now - previous, expected, 0.0057) << "symbol " << i;
    else
      ASSERT_TRUE(now - previous <= expected + 0.0057 && now - previous >= expected - 0.1) << "symbol " << i;
    sum += now - previous;
    previous = now;
  }
  const std::vector<std::uint8_t> bytes = encoder.finish();
  EXPECT_GE(bytes.size() * 8.0, sum);
  EXPECT_LE(bytes.size() * 8.0, sum + 16.0);

  // The decoder reports the same readings, step by step.
  RangeEncoder again;
  SymbolModel encoding(5);
  SymbolModel decoding(5);
  Rng replay(7);
  std::vector<double> readings;
  for (int i = 0; i < 5000; ++i) {
    encoding.encode(again, sample(replay));
    readings.push_back(again.bits_spent());
  }
  RangeDecoder decoder(bytes);
  for (int i = 0; i < 5000; ++i) {
    decoding.decode(decoder);
    ASSERT_EQ(decoder.bits_spent(), readings[i]) << "symbol " << i;
  }
}

TEST(SymbolModel, RoundTripsRandomAndSkewedSequencesForManyAlphabets) {
  for (std::uint32_t n : {1u, 2u, 3u, 7u, 8u, 16u, 17u, 100u, 1000u, 4096u}) {
    for (double skew : {0.0, 1.0, 3.0}) {
      Rng rng(n * 31 + static_cast<std::uint64_t>(skew));
      Sampler sample(zipf(n, skew));
      std::vector<std::uint32_t> symbols;
      for (int i = 0; i < 30000; ++i) symbols.push_back(sample(rng));
      SymbolModel model(n);
      RangeEncoder encoder;
      for (std::uint32_t s : symbols) model.encode(encoder, s);
      const std::vector<std::uint8_t> bytes = encoder.finish();
      SymbolModel decoding(n);
      RangeDecoder decoder(bytes);
      for (std::size_t i = 0; i < symbols.size(); ++i)
        ASSERT_EQ(decoding.decode(decoder), symbols[i]) << "n " << n << " skew " << skew << " at " << i;
      EXPECT_TRUE(decoder.consumed_exactly());
    }
  }
}

TEST(SymbolModel, StructuredSequencesRoundTrip) {
  // Runs, a sawtooth and a sudden change of statistics: the halving schedule must follow.
  std::vector<std::uint32_t> symbols;
  for (int i = 0; i < 50000; ++i) symbols.push_back(0);
  for (int i = 0; i < 20000; ++i) symbols.push_back(static_cast<std::uint32_t>(i % 300));
  for (int i = 0; i < 50000; ++i) symbols.push_back(299);
  for (int i = 0; i < 20000; ++i) symbols.push_back(static_cast<std::uint32_t>((i / 7) % 2 ? 150 : 3));
  SymbolModel model(300);
  RangeEncoder encoder;
  for (std::uint32_t s : symbols) model.encode(encoder, s);
  const std::vector<std::uint8_t> bytes = encoder.finish();
  SymbolModel decoding(300);
  RangeDecoder decoder(bytes);
  for (std::size_t i = 0; i < symbols.size(); ++i) ASSERT_EQ(decoding.decode(decoder), symbols[i]) << i;
  EXPECT_TRUE(decoder.consumed_exactly());
}

TEST(SymbolModel, DisabledSymbolsHaveZeroProbabilityAndRoundTrip) {
  for (std::uint32_t n : {4u, 16u, 40u, 1000u}) {
    Rng rng(n);
    SymbolModel model(n);
    SymbolModel decoding(n);
    RangeEncoder encoder;
    // The same disable/enable calls on both sides, changing every few symbols; the encoded
    // symbol is always one of the enabled ones.
    std::vector<std::vector<std::uint32_t>> disabled_sets;
    std::vector<std::uint32_t> symbols;
    for (int step = 0; step < 4000; ++step) {
      std::vector<std::uint32_t> disabled;
      for (std::uint32_t s = 0; s < n; ++s)
        if (rng.below(3) == 0) disabled.push_back(s);
      if (disabled.size() == n) disabled.pop_back();
      for (std::uint32_t s : disabled) model.disable(s);
      for (std::uint32_t s : disabled) EXPECT_EQ(model.probability(s), 0.0);
      std::uint32_t s;
      do s = rng.below(n);
      while (!model.enabled(s));
      model.encode(encoder, s);
      model.enable_all();
      disabled_sets.push_back(disabled);
      symbols.push_back(s);
    }
    const std::vector<std::uint8_t> bytes = encoder.finish();
    RangeDecoder decoder(bytes);
    for (std::size_t i = 0; i < symbols.size(); ++i) {
      for (std::uint32_t s : disabled_sets[i]) decoding.disable(s);
      ASSERT_EQ(decoding.decode(decoder), symbols[i]) << "n " << n << " at " << i;
      for (std::uint32_t s : disabled_sets[i]) decoding.enable(s);
    }
    EXPECT_TRUE(decoder.consumed_exactly());
  }
}

TEST(SymbolModel, SingleEnabledSymbolCostsNothingAndReenablingRestoresCounts) {
  SymbolModel model(6);
  RangeEncoder encoder;
  for (int i = 0; i < 500; ++i) model.encode(encoder, static_cast<std::uint32_t>(i % 3));
  const double p2 = model.probability(2);
  const double p5 = model.probability(5);
  for (std::uint32_t s : {0u, 1u, 3u, 4u, 5u}) model.disable(s);
  EXPECT_EQ(model.enabled_count(), 1u);
  EXPECT_DOUBLE_EQ(model.probability(2), 1.0);
  const double before = encoder.bits_spent();
  model.encode(encoder, 2);
  EXPECT_DOUBLE_EQ(encoder.bits_spent(), before);
  model.enable_all();
  // One more 2 was counted while the others were off; re-enabled symbols get back their counts.
  EXPECT_GT(model.probability(2), p2 * 0.95);
  EXPECT_NEAR(model.probability(5), p5, p5 * 0.1);
  EXPECT_GT(model.probability(5), 0.0);
}

TEST(SymbolModel, CostWithDisabledSymbolsIsLog2OfTheEnabledCount) {
  // 64 symbols, only 4 enabled, uniform among those: about 2 bits each, not 6.
  SymbolModel model(64);
  for (std::uint32_t s = 0; s < 64; ++s)
    if (s % 16 != 5) model.disable(s);
  RangeEncoder encoder;
  Rng rng(3);
  const int count = 20000;
  for (int i = 0; i < count; ++i) model.encode(encoder, 5 + 16 * rng.below(4));
  EXPECT_NEAR(encoder.bits_spent() / count, 2.0, 0.01);
}

TEST(BitModel, RoundTripsAndAdapts) {
  for (double p_one : {0.5, 0.1, 0.01, 0.999}) {
    Rng rng(static_cast<std::uint64_t>(p_one * 1000));
    std::vector<bool> bits;
    for (int i = 0; i < 100000; ++i) bits.push_back(rng.unit() < p_one);
    BitModel model;
    RangeEncoder encoder;
    for (bool b : bits) model.encode(encoder, b);
    const std::vector<std::uint8_t> bytes = encoder.finish();
    EXPECT_NEAR(model.probability_of_zero(), 1.0 - p_one, 0.02);
    BitModel decoding;
    RangeDecoder decoder(bytes);
    for (std::size_t i = 0; i < bits.size(); ++i) ASSERT_EQ(decoding.decode(decoder), bits[i]) << i;
    EXPECT_TRUE(decoder.consumed_exactly());
  }
}

TEST(ContextSymbolModel, RoundTripsForOrdersAndHashing) {
  struct Case {
    std::uint32_t n;
    unsigned order;
    std::uint32_t max_contexts;
    bool hashed;
    std::uint32_t contexts;
  };
  const Case cases[] = {{8, 0, 1u << 16, false, 1},   {8, 1, 1u << 16, false, 8},
                        {8, 3, 1u << 16, false, 512}, {5, 3, 1u << 16, false, 125},
                        {8, 3, 64, true, 64},         {300, 2, 1u << 12, true, 4096},
                        {2, 8, 1u << 16, false, 256}, {3, 8, 1u << 10, true, 1024}};
  for (const Case& c : cases) {
    ContextSymbolModel model(c.n, c.order, c.max_contexts);
    EXPECT_EQ(model.hashed(), c.hashed);
    EXPECT_EQ(model.context_count(), c.contexts);
    Rng rng(c.n * 10 + c.order);
    std::vector<std::uint32_t> symbols;
    std::uint32_t previous = 0;
    for (int i = 0; i < 20000; ++i) {
      // Mostly a function of the previous symbol, so contexts matter.
      previous = rng.below(4) ? (previous * 3 + 1) % c.n : rng.below(c.n);
      symbols.push_back(previous);
    }
    RangeEncoder encoder;
    for (std::uint32_t s : symbols) model.encode(encoder, s);
    const std::vector<std::uint8_t> bytes = encoder.finish();
    ContextSymbolModel decoding(c.n, c.order, c.max_contexts);
    RangeDecoder decoder(bytes);
    for (std::size_t i = 0; i < symbols.size(); ++i)
      ASSERT_EQ(decoding.decode(decoder), symbols[i]) << "n " << c.n << " order " << c.order << " at " << i;
    EXPECT_TRUE(decoder.consumed_exactly());
  }
}

TEST(ContextSymbolModel, ContextIsThePreviousSymbolsInMixedRadix) {
  ContextSymbolModel model(8, 3);
  RangeEncoder encoder;
  EXPECT_EQ(model.context(), 0u);
  model.encode(encoder, 5);
  EXPECT_EQ(model.context(), 5u);
  model.encode(encoder, 2);
  EXPECT_EQ(model.context(), 5u * 8 + 2);
  model.encode(encoder, 7);
  EXPECT_EQ(model.context(), (5u * 8 + 2) * 8 + 7);
  model.encode(encoder, 1);
  EXPECT_EQ(model.context(), (2u * 8 + 7) * 8 + 1);
  model.reset_history();
  EXPECT_EQ(model.context(), 0u);
}

TEST(ContextSymbolModel, DisablingInTheCurrentContextRoundTrips) {
  // Face Fixer style: after label 0 ("F") labels 2 and 4 ("L", "E") never follow, so they are
  // disabled in every context whose last symbol is 0.
  Rng rng(11);
  std::vector<std::uint32_t> symbols;
  std::uint32_t previous = 0;
  for (int i = 0; i < 30000; ++i) {
    std::uint32_t s;
    do s = rng.below(3) ? rng.below(2) : rng.below(8);
    while (previous == 0 && (s == 2 || s == 4));
    symbols.push_back(s);
    previous = s;
  }
  auto code = [&](ContextSymbolModel& model, auto&& step) {
    for (std::size_t i = 0; i < symbols.size(); ++i) {
      const bool after_f = i == 0 || symbols[i - 1] == 0;
      if (after_f) {
        model.current_model().disable(2);
        model.current_model().disable(4);
      }
      SymbolModel& used = model.current_model();
      step(i);
      if (after_f) {
        used.enable(2);
        used.enable(4);
      }
    }
  };
  ContextSymbolModel model(8, 3);
  RangeEncoder encoder;
  code(model, [&](std::size_t i) { model.encode(encoder, symbols[i]); });
  const std::vector<std::uint8_t> bytes = encoder.finish();
  ContextSymbolModel decoding(8, 3);
  RangeDecoder decoder(bytes);
  code(decoding, [&](std::size_t i) { ASSERT_EQ(decoding.decode(decoder), symbols[i]) << i; });
  EXPECT_TRUE(decoder.consumed_exactly());
}

TEST(EscapeIntegerModel, RoundTripsSmallLargeAndExtremeValues) {
  struct Case {
    std::uint32_t direct;
    std::uint32_t max;
  };
  for (const Case c : {Case{16, 0xFFFFFFFFu}, Case{0, 0xFFFFFFFFu}, Case{1, 0xFFFFFFFFu}, Case{64, 1000},
                       Case{16, 16}, Case{16, 17}, Case{16, 5}, Case{4095, 0xFFFFFFFFu}, Case{3, 0}}) {
    Rng rng(c.direct * 7 + c.max);
    std::vector<std::uint32_t> values = {0, c.max, c.max / 2};
    if (c.max >= c.direct) values.push_back(c.direct);
    if (c.max > c.direct) values.push_back(c.direct + 1);
    for (int i = 0; i < 20000; ++i) {
      // Mostly small, sometimes of any width.
      std::uint64_t v = rng.below(4) ? rng.below(c.direct + 1) : rng.next() >> rng.below(64);
      values.push_back(static_cast<std::uint32_t>(v % (std::uint64_t{c.max} + 1)));
    }
    EscapeIntegerModel model(c.direct, c.max);
    RangeEncoder encoder;
    for (std::uint32_t v : values) model.encode(encoder, v);
    const std::vector<std::uint8_t> bytes = encoder.finish();
    EscapeIntegerModel decoding(c.direct, c.max);
    RangeDecoder decoder(bytes);
    for (std::size_t i = 0; i < values.size(); ++i)
      ASSERT_EQ(decoding.decode(decoder), values[i])
          << "direct " << c.direct << " max " << c.max << " at " << i;
    EXPECT_TRUE(decoder.consumed_exactly());
  }
}

TEST(EscapeIntegerModel, SmallValuesAdaptAndLargeOnesCostAboutTheirWidth) {
  EscapeIntegerModel model(16);
  RangeEncoder encoder;
  for (int i = 0; i < 10000; ++i) model.encode(encoder, 3);
  EXPECT_LT(encoder.bits_spent(), 10000 * 0.05);
  // A 30-bit value after the model learnt that escapes are rare: 29 bits below the leading one,
  // the escape (at most log2(10017) = 13.3 bits: the distribution is rebuilt periodically, so
  // it may date from fewer counts) and a first-time width class (log2(34)).
  const double before = encoder.bits_spent();
  model.encode(encoder, 16 + (1u << 29) + 12345);
  const double cost = encoder.bits_spent() - before;
  EXPECT_GT(cost, 29.0 + 12.0 + std::log2(34.0) - 0.01);  // rebuilt at most a few thousand symbols ago
  EXPECT_LT(cost, 29.0 + std::log2(10017.0) + std::log2(34.0) + 0.01);
}

TEST(LazyModelTable, ASlotMadeLateCodesLikeAFreshModelAndSlotsAreIndependent) {
  // The streaming coder's format rests on this: a model made on first use, after others have
  // adapted, behaves like one made at the start.
  LazyModelTable<SymbolModel> table(3, SymbolModel(5));
  SymbolModel fresh(5);
  RangeEncoder lazy_encoder, eager_encoder;
  for (std::uint32_t i = 0; i < 200; ++i) table[0].encode(lazy_encoder, i % 2);  // slot 0 adapts
  for (std::uint32_t i = 0; i < 50; ++i) {
    table[2].encode(lazy_encoder, (i * 7) % 5);
    fresh.encode(eager_encoder, (i * 7) % 5);
  }
  for (std::uint32_t symbol = 0; symbol < 5; ++symbol)
    EXPECT_DOUBLE_EQ(table[2].probability(symbol), fresh.probability(symbol)) << symbol;
  EXPECT_GT(table[0].probability(0), fresh.probability(0));  // slot 0 learned its own symbols
  EXPECT_DOUBLE_EQ(table[1].probability(0), SymbolModel(5).probability(0));  // slot 1: never used
  EXPECT_EQ(table.size(), 3u);
  EXPECT_THROW(table[3], std::out_of_range);
}

TEST(Coding, MisuseThrowsLogicErrorInEveryBuild) {
  RangeEncoder encoder;
  SymbolModel model(4);
  model.disable(3);
  EXPECT_THROW(model.encode(encoder, 3), std::logic_error);  // disabled
  EXPECT_THROW(model.encode(encoder, 4), std::logic_error);  // outside the alphabet
  EXPECT_THROW(model.disable(9), std::logic_error);
  model.disable(0);
  model.disable(1);
  EXPECT_THROW(model.disable(2), std::logic_error);  // the last enabled one
  EXPECT_THROW(SymbolModel(0), std::logic_error);
  EXPECT_THROW(SymbolModel(4097), std::logic_error);
  EXPECT_THROW(encoder.encode_uniform(8, 7), std::logic_error);
  EXPECT_THROW(encoder.encode_bits(8, 3), std::logic_error);
  EXPECT_THROW(encoder.encode_bits(0, 33), std::logic_error);
  EXPECT_THROW(EscapeIntegerModel(4096), std::logic_error);
  EscapeIntegerModel bounded(4, 100);
  EXPECT_THROW(bounded.encode(encoder, 101), std::logic_error);
  EXPECT_THROW(ContextSymbolModel(8, 9), std::logic_error);
  EXPECT_THROW(ContextSymbolModel(8, 3, 1000), std::logic_error);
  try {
    model.encode(encoder, 3);
  } catch (const std::logic_error& error) {
    EXPECT_STREQ(error.what(), "entropy coding: encoding a symbol outside the alphabet or disabled");
  }
  // Nothing was coded by the failed calls: the stream is still the empty one.
  EXPECT_EQ(encoder.finish(), (std::vector<std::uint8_t>{0, 0}));
}

TEST(Zigzag, MapsSignedToUnsignedAndBack) {
  EXPECT_EQ(zigzag_encode(0), 0u);
  EXPECT_EQ(zigzag_encode(-1), 1u);
  EXPECT_EQ(zigzag_encode(1), 2u);
  EXPECT_EQ(zigzag_encode(-2), 3u);
  EXPECT_EQ(zigzag_encode(std::numeric_limits<std::int32_t>::max()), 0xFFFFFFFEu);
  EXPECT_EQ(zigzag_encode(std::numeric_limits<std::int32_t>::min()), 0xFFFFFFFFu);
  for (std::int32_t v : {0, 1, -1, 77, -77, std::numeric_limits<std::int32_t>::max(),
                         std::numeric_limits<std::int32_t>::min()})
    EXPECT_EQ(zigzag_decode(zigzag_encode(v)), v);
}

TEST(Coding, MixtureOfAllModelKindsRoundTrips) {
  // One stream interleaving every kind, as a mesh coder does.
  enum Kind : std::uint32_t { symbol, bit, context, integer, uniform, raw };
  struct Item {
    Kind kind;
    std::uint32_t value;
    std::uint32_t parameter;  // uniform maximum or raw bit count
  };
  Rng rng(2024);
  std::vector<Item> items;
  for (int i = 0; i < 60000; ++i) {
    const Kind kind = static_cast<Kind>(rng.below(6));
    switch (kind) {
      case symbol:
        items.push_back({kind, rng.below(3) ? rng.below(4) : rng.below(50), 0});
        break;
      case bit:
        items.push_back({kind, rng.below(10) == 0, 0});
        break;
      case context:
        items.push_back({kind, rng.below(2) ? 0 : rng.below(8), 0});
        break;
      case integer:
        items.push_back({kind, rng.below(2) ? rng.below(10) : static_cast<std::uint32_t>(rng.next()), 0});
        break;
      case uniform: {
        const std::uint32_t max = static_cast<std::uint32_t>(rng.next() >> rng.below(64));
        items.push_back({kind, static_cast<std::uint32_t>(rng.next() % (std::uint64_t{max} + 1)), max});
        break;
      }
      case raw: {
        const std::uint32_t bits = rng.below(33);
        items.push_back({kind, bits ? static_cast<std::uint32_t>(rng.next() >> (64 - bits)) : 0, bits});
        break;
      }
    }
  }
  SymbolModel symbols(50);
  BitModel bits;
  ContextSymbolModel labels(8, 3);
  EscapeIntegerModel integers(12);
  RangeEncoder encoder;
  for (const Item& item : items) {
    switch (item.kind) {
      case symbol:
        symbols.encode(encoder, item.value);
        break;
      case bit:
        bits.encode(encoder, item.value != 0);
        break;
      case context:
        labels.encode(encoder, item.value);
        break;
      case integer:
        integers.encode(encoder, item.value);
        break;
      case uniform:
        encoder.encode_uniform(item.value, item.parameter);
        break;
      case raw:
        encoder.encode_bits(item.value, item.parameter);
        break;
    }
  }
  const std::vector<std::uint8_t> bytes = encoder.finish();
  SymbolModel symbols_in(50);
  BitModel bits_in;
  ContextSymbolModel labels_in(8, 3);
  EscapeIntegerModel integers_in(12);
  RangeDecoder decoder(bytes);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    std::uint32_t value = 0;
    switch (item.kind) {
      case symbol:
        value = symbols_in.decode(decoder);
        break;
      case bit:
        value = bits_in.decode(decoder);
        break;
      case context:
        value = labels_in.decode(decoder);
        break;
      case integer:
        value = integers_in.decode(decoder);
        break;
      case uniform:
        value = decoder.decode_uniform(item.parameter);
        break;
      case raw:
        value = decoder.decode_bits(item.parameter);
        break;
    }
    ASSERT_EQ(value, item.value) << "item " << i << " kind " << item.kind;
  }
  EXPECT_TRUE(decoder.consumed_exactly());
}

}  // namespace
}  // namespace ps
