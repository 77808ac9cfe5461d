// FastBitModel (core/coding/fast_bit_model.h): exact round trips, learning after every bit,
// forgetting past its limit, and its misuse checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/coding/coding.h"

namespace ps {
namespace {

TEST(FastBitModel, RandomAndSkewedSequencesRoundTripExactly) {
  std::mt19937 random(7);
  for (const double p_one : {0.5, 0.1, 0.01}) {
    std::bernoulli_distribution bit(p_one);
    std::vector<bool> bits(20000);
    for (std::size_t i = 0; i < bits.size(); ++i) bits[i] = bit(random);
    RangeEncoder encoder;
    FastBitModel model(4, 1024);
    for (const bool b : bits) model.encode(encoder, b);
    const std::vector<std::uint8_t> bytes = encoder.finish();
    RangeDecoder decoder(bytes);
    FastBitModel same(4, 1024);
    for (std::size_t i = 0; i < bits.size(); ++i) ASSERT_EQ(same.decode(decoder), bits[i]) << i;
    EXPECT_TRUE(decoder.consumed_exactly());
    // Within 3 % (plus a few bytes) of the source's entropy: the window of about 256 bits
    // costs a little against a static model.
    const double entropy = -(p_one * std::log2(p_one) + (1 - p_one) * std::log2(1 - p_one)) * double(bits.size());
    EXPECT_LT(8.0 * double(bytes.size()), 1.03 * entropy + 64) << p_one;
  }
}

TEST(FastBitModel, LearnsAfterEveryBitAndForgetsPastItsLimit) {
  RangeEncoder encoder;
  FastBitModel model(4, 64);
  EXPECT_DOUBLE_EQ(model.probability_of_zero(), 0.5);
  model.encode(encoder, false);  // counts 1 + 4 of 2 + 4
  EXPECT_NEAR(model.probability_of_zero(), 5.0 / 6.0, 1e-4);
  model.encode(encoder, true);  // 5 of 10
  EXPECT_NEAR(model.probability_of_zero(), 0.5, 1e-4);
  // A long run of ones: with the limit of 64 the zeros fade to the floor's neighbourhood.
  for (int i = 0; i < 100; ++i) model.encode(encoder, true);
  EXPECT_LT(model.probability_of_zero(), 0.05);
  EXPECT_GT(model.probability_of_zero(), 0.0);
  // And it turns back quickly: a few zeros move it far.
  for (int i = 0; i < 8; ++i) model.encode(encoder, false);
  EXPECT_GT(model.probability_of_zero(), 0.3);
}

TEST(FastBitModel, RefusesIncrementsAndLimitsOutOfRange) {
  EXPECT_THROW(FastBitModel(0, 256), std::logic_error);
  EXPECT_THROW(FastBitModel(65, 1024), std::logic_error);
  EXPECT_THROW(FastBitModel(4, 15), std::logic_error);
  EXPECT_THROW(FastBitModel(4, (1u << 15) + 1), std::logic_error);
  EXPECT_NO_THROW(FastBitModel(64, 1u << 15));
}

}  // namespace
}  // namespace ps
