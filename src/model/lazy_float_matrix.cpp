#include "model/lazy_float_matrix.h"

#include <atomic>
#include <cstring>
#include <mutex>
#include <utility>

#include "model/float16.h"
#include "model/huge_page_buffer.h"

namespace mnk::model {

namespace {

// What an empty matrix points at, so that "decoded" is a non-null pointer in every case.
alignas(EIGEN_MAX_ALIGN_BYTES > 0 ? EIGEN_MAX_ALIGN_BYTES : 16) const float kEmpty[1] = {0.0f};

const float* ready(const float* p) { return p ? p : kEmpty; }

}  // namespace

struct LazyFloatMatrix::State {
  Eigen::Index rows = 0, cols = 0;
  RowMatrixXf values;                   // when constructed from decoded values
  const std::uint16_t* halves = nullptr;  // when constructed from float16 data, until decoded
  std::shared_ptr<const void> owner;    // keeps `halves` valid until decoded
  HugePageBuffer decoded_values;        // the decoded float16 data
  std::mutex decode_mutex;               // held by the one decode
  std::atomic<const float*> data{nullptr};  // set when the values are ready
};

LazyFloatMatrix::LazyFloatMatrix() : LazyFloatMatrix(RowMatrixXf()) {}

LazyFloatMatrix::LazyFloatMatrix(RowMatrixXf values) : state_(std::make_shared<State>()) {
  state_->rows = values.rows();
  state_->cols = values.cols();
  state_->values = std::move(values);
  state_->data.store(ready(state_->values.data()), std::memory_order_release);
}

LazyFloatMatrix LazyFloatMatrix::from_float16(const std::uint16_t* halves, Eigen::Index rows, Eigen::Index cols,
                                              std::shared_ptr<const void> owner) {
  LazyFloatMatrix m;
  m.state_->rows = rows;
  m.state_->cols = cols;
  m.state_->halves = halves;
  m.state_->owner = std::move(owner);
  m.state_->data.store(nullptr, std::memory_order_relaxed);
  return m;
}

LazyFloatMatrix LazyFloatMatrix::copy_of(const float* values, Eigen::Index rows, Eigen::Index cols) {
  LazyFloatMatrix m;
  State& s = *m.state_;
  s.rows = rows;
  s.cols = cols;
  const auto n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  s.decoded_values = HugePageBuffer(n * sizeof(float));
  auto* out = static_cast<float*>(s.decoded_values.data());
  if (n) std::memcpy(out, values, n * sizeof(float));
  s.data.store(ready(out), std::memory_order_release);
  return m;
}

Eigen::Index LazyFloatMatrix::rows() const noexcept { return state_->rows; }
Eigen::Index LazyFloatMatrix::cols() const noexcept { return state_->cols; }

bool LazyFloatMatrix::decoded() const noexcept { return state_->data.load(std::memory_order_acquire) != nullptr; }

LazyFloatMatrix::ConstMap LazyFloatMatrix::matrix() const {
  State& s = *state_;
  const float* p = s.data.load(std::memory_order_acquire);
  if (!p) {
    // A mutex, not std::call_once: the decode may throw (std::bad_alloc under a memory limit),
    // and the next use must then try again; libstdc++'s call_once does not release its flag
    // on an exception under ThreadSanitizer (src/fit/body_fitter.cpp has the same rule).
    std::lock_guard<std::mutex> lock(s.decode_mutex);
    p = s.data.load(std::memory_order_acquire);
    if (!p) {
      const auto n = static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.cols);
      HugePageBuffer buffer(n * sizeof(float));
      auto* out = static_cast<float*>(buffer.data());
      decode_float16_array(s.halves, n, out);
      s.decoded_values = std::move(buffer);
      s.halves = nullptr;
      s.owner.reset();  // this matrix no longer needs the bytes (others may: a shape model keeps them)
      p = ready(out);
      s.data.store(p, std::memory_order_release);
    }
  }
  return ConstMap(p, s.rows, s.cols);
}

}  // namespace mnk::model
