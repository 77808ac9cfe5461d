// The streaming coder's active set against a plain vector: ranks in order of activation
// through many additions, removals and compactions.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/streamcode/active_set.h"

namespace ps::streamcode {
namespace {

TEST(StreamCodeActiveSet, RanksFollowTheOrderOfActivationThroughCompactions) {
  ActiveSet set;
  std::vector<std::uint32_t> reference;  // live values, oldest first
  std::vector<std::uint32_t> position_of(20000, 0xFFFFFFFFu);
  std::mt19937 random(3);
  std::uint32_t next = 0;
  for (int step = 0; step < 20000; ++step) {
    const bool add = reference.empty() || next < 2000 || random() % 100 < 50;
    if (add && next < position_of.size()) {
      position_of[next] = set.add(next, [&](std::uint32_t value, std::uint32_t at) { position_of[value] = at; });
      reference.push_back(next++);
    } else if (!reference.empty()) {
      const std::size_t r = random() % reference.size();
      set.remove(position_of[reference[r]]);
      reference.erase(reference.begin() + static_cast<std::ptrdiff_t>(r));
    }
    ASSERT_EQ(set.size(), reference.size());
    if (step % 97 == 0)
      for (std::uint32_t r = 0; r < reference.size(); ++r) {
        ASSERT_EQ(set.at_rank(r), reference[r]) << "step " << step;
        ASSERT_EQ(set.rank(position_of[reference[r]]), r) << "step " << step;
      }
  }
}

}  // namespace
}  // namespace ps::streamcode
