// The bandwidth-floor kernel of `hairsketch bench` copies every element, including a count that is
// not a multiple of a workgroup's share, and nothing past the end.
#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "BandwidthPass.h"
#include "GpuTest.h"

namespace hs::test {
namespace {

class BenchBandwidth : public GpuTest {};

TEST_F(BenchBandwidth, CopyMovesEveryElementAndCountsItsBytes) {
  const std::uint64_t elements = 3 * 1024 + 17;
  compute::BandwidthPass copy(context(), elements * 16);
  ASSERT_EQ(copy.elementCount(), elements);
  EXPECT_EQ(copy.bytesMoved(), 2 * elements * 16);
  context().submitAndWait([&](VkCommandBuffer cmd) { copy.record(cmd); });
  const auto out = engine::readBufferAs<glm::vec4>(context(), copy.destination());
  ASSERT_EQ(out.size(), elements);
  for (std::size_t i = 0; i < out.size(); ++i) ASSERT_EQ(out[i], glm::vec4(1.0f)) << "element " << i;
}

TEST_F(BenchBandwidth, RefusesMoreThanOneBinding) {
  EXPECT_THROW(compute::BandwidthPass(context(), std::uint64_t{context().limits().maxStorageBufferRange} + 16),
               std::runtime_error);
}

} // namespace
} // namespace hs::test
