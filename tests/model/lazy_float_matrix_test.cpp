// The shape model's float32 matrices that a model file holds as float16 (decoded on first use)
// or copies into huge pages: the values are exactly the eager decode's, the first use decodes
// once even when several threads race to it, and the file's bytes are released after it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "model/float16.h"
#include "model/huge_page_buffer.h"
#include "model/lazy_float_matrix.h"
#include "model/model_file.h"
#include "model/model_sections.h"
#include "model/model_store.h"

namespace {

using namespace mnk::model;

// rows x cols float16 values of a pattern with normal, subnormal, negative and zero values.
std::vector<std::uint16_t> halves(Eigen::Index rows, Eigen::Index cols) {
  std::vector<float> f(static_cast<std::size_t>(rows * cols));
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] = (i % 7 == 0 ? 0.0f : 1e-6f * static_cast<float>(i % 1000)) * (i % 2 ? -1.0f : 1.0f) +
           static_cast<float>(i % 13);
  std::vector<std::uint16_t> h(f.size());
  encode_float16_array(f.data(), f.size(), h.data());
  return h;
}

RowMatrixXf eager(const std::vector<std::uint16_t>& h, Eigen::Index rows, Eigen::Index cols) {
  RowMatrixXf m(rows, cols);
  decode_float16_array(h.data(), h.size(), m.data());
  return m;
}

TEST(LazyFloatMatrix, DecodesOnFirstUseToTheEagerValuesAndReleasesTheBytes) {
  const Eigen::Index rows = 5, cols = 301;
  auto bytes = std::make_shared<std::vector<std::uint16_t>>(halves(rows, cols));
  const LazyFloatMatrix m = LazyFloatMatrix::from_float16(bytes->data(), rows, cols, bytes);
  EXPECT_EQ(m.rows(), rows);
  EXPECT_EQ(m.cols(), cols);
  EXPECT_FALSE(m.decoded());
  EXPECT_EQ(bytes.use_count(), 2);  // the matrix holds the bytes until it has decoded them
  const RowMatrixXf expected = eager(*bytes, rows, cols);
  const LazyFloatMatrix copy = m;  // copies share the values
  EXPECT_TRUE(copy.matrix() == expected);
  EXPECT_TRUE(m.decoded());
  EXPECT_EQ(m.matrix().data(), copy.matrix().data());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(m.matrix().data()) % HugePageBuffer::kHugePage, 0u);
  EXPECT_EQ(bytes.use_count(), 1);
}

TEST(LazyFloatMatrix, ConcurrentFirstUsesDecodeOnce) {
  const Eigen::Index rows = 64, cols = 4096;
  auto bytes = std::make_shared<std::vector<std::uint16_t>>(halves(rows, cols));
  const RowMatrixXf expected = eager(*bytes, rows, cols);
  for (int round = 0; round < 5; ++round) {
    const LazyFloatMatrix m = LazyFloatMatrix::from_float16(bytes->data(), rows, cols, bytes);
    std::vector<const float*> seen(4, nullptr);
    std::atomic<int> equal{0};
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < seen.size(); ++t)
      threads.emplace_back([&, t] {
        const auto values = m.matrix();
        seen[t] = values.data();
        equal += values == expected;
      });
    for (auto& t : threads) t.join();
    EXPECT_EQ(equal.load(), 4);
    for (const float* p : seen) EXPECT_EQ(p, seen[0]);
  }
}

TEST(LazyFloatMatrix, HeldValuesAndCopiesAreTheValues) {
  RowMatrixXf values(3, 4);
  values << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  const LazyFloatMatrix held(values);
  EXPECT_TRUE(held.decoded());
  EXPECT_TRUE(held.matrix() == values);
  const LazyFloatMatrix copied = LazyFloatMatrix::copy_of(values.data(), 3, 4);
  EXPECT_TRUE(copied.decoded());
  EXPECT_TRUE(copied.matrix() == values);
  const LazyFloatMatrix empty;
  EXPECT_EQ(empty.rows(), 0);
  EXPECT_EQ(empty.matrix().size(), 0);
  EXPECT_EQ(LazyFloatMatrix::from_float16(nullptr, 0, 7, nullptr).matrix().size(), 0);
}

TEST(HugePageBuffer, IsAlignedZeroedAndRoundedToHugePages) {
  HugePageBuffer b(3 << 20);
  ASSERT_NE(b.data(), nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.data()) % HugePageBuffer::kHugePage, 0u);
  EXPECT_EQ(b.size(), 2 * HugePageBuffer::kHugePage);
  const auto* p = static_cast<const unsigned char*>(b.data());
  for (std::size_t i = 0; i < b.size(); i += 4093) ASSERT_EQ(p[i], 0) << i;
  HugePageBuffer moved(std::move(b));
  EXPECT_EQ(b.data(), nullptr);  // NOLINT(bugprone-use-after-move): moved-from is empty
  EXPECT_NE(moved.data(), nullptr);
  EXPECT_EQ(HugePageBuffer(0).data(), nullptr);
}

// The committed default model: its sample basis stays float16 until first used, and then
// decodes to exactly what the eager read of the section gives; the coefficients are the file's.
TEST(LazyFloatMatrix, DefaultModelBasisDecodesLikeTheEagerRead) {
  const std::string path = std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
  const ModelFile file = ModelFile::open(path);
  const auto model = load_shape_model(file);
  EXPECT_FALSE(model->samples.basis.decoded());
  EXPECT_TRUE(model->samples.basis.matrix() == read_float_matrix(file, "samples.basis"));
  EXPECT_TRUE(model->samples.coefficients.matrix() == matrix_view<float>(file, "samples.coefficients"));
}

}  // namespace
